//! Contract: malformed mesh and URDF files give an error naming the file and what is
//! wrong, or a documented repair, never a panic: truncated files, degenerate and zero-area
//! triangles, flat hulls, non-finite and huge coordinates, missing materials, bad indices.

use std::path::PathBuf;

use spatula::robot::{load_urdf, UrdfOptions};
use spatula::world::{mesh_shape, read_mesh, MeshMode};

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("spatula-malformed-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir().join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// A binary STL of `tris`, its header claiming `claim` triangles.
fn stl(tris: &[[[f32; 3]; 3]], claim: u32) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend(claim.to_le_bytes());
    for t in tris {
        for c in [0f32, 0.0, 1.0] {
            b.extend(c.to_le_bytes());
        }
        for v in t {
            for c in v {
                b.extend(c.to_le_bytes());
            }
        }
        b.extend([0, 0]);
    }
    b
}

const TET: [[[f32; 3]; 3]; 4] = [
    [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.1, 0.0]],
    [[0.0, 0.0, 0.0], [0.0, 0.0, 0.1], [0.1, 0.0, 0.0]],
    [[0.0, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
    [[0.1, 0.0, 0.0], [0.0, 0.0, 0.1], [0.0, 0.1, 0.0]],
];

fn mesh_error(name: &str, bytes: &[u8], mode: MeshMode) -> String {
    let p = write(name, bytes);
    let e = mesh_shape(&p, mode, [1.0; 3])
        .err()
        .unwrap_or_else(|| panic!("{name} ({mode:?}) loaded"));
    let msg = e.to_string();
    assert!(msg.contains(name), "{msg} does not name {name}");
    msg
}

#[test]
fn a_good_binary_stl_loads_and_a_truncated_one_is_refused() {
    let p = write("tet.stl", &stl(&TET, 4));
    assert_eq!(read_mesh(&p, [1.0; 3]).unwrap().triangles.len(), 4);
    for mode in [MeshMode::Convex, MeshMode::Triangles] {
        let e = mesh_error("truncated.stl", &stl(&TET, 100), mode);
        assert!(
            e.contains("truncated: a binary STL of 100 triangles"),
            "{e}"
        );
        let e = mesh_error("cut.stl", &stl(&TET, 4)[..150], mode);
        assert!(e.contains("truncated") || e.contains("malformed"), "{e}");
    }
}

#[test]
fn non_finite_and_huge_coordinates_are_refused() {
    let mut nan = TET;
    nan[0][1][0] = f32::NAN;
    let e = mesh_error("nan.stl", &stl(&nan, 4), MeshMode::Convex);
    assert!(e.contains("is not finite"), "{e}");
    let mut inf = TET;
    inf[2][2][2] = f32::INFINITY;
    let e = mesh_error("inf.stl", &stl(&inf, 4), MeshMode::Triangles);
    assert!(e.contains("is not finite"), "{e}");
    let huge: Vec<_> = TET.iter().map(|t| t.map(|v| v.map(|c| c * 1e28))).collect();
    for mode in [MeshMode::Convex, MeshMode::Triangles] {
        let e = mesh_error("huge.stl", &stl(&huge, 4), mode);
        assert!(e.contains("lies more than 10000 m from the origin"), "{e}");
    }
    // A millimetre mesh is fine once scaled.
    let mm: Vec<_> = TET.iter().map(|t| t.map(|v| v.map(|c| c * 1e3))).collect();
    let p = write("mm.stl", &stl(&mm, 4));
    let d = read_mesh(&p, [1e-3; 3]).unwrap();
    assert!(d
        .vertices
        .iter()
        .all(|v| v.iter().all(|c| c.abs() <= 0.1 + 1e-9)));
}

#[test]
fn zero_area_triangles_are_dropped_and_a_mesh_of_nothing_else_is_refused() {
    let obj = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nv 0.2 0 0\n\
               f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\nf 1 2 5\nf 2 2 3\n";
    let p = write("zero-area.obj", obj.as_bytes());
    let d = read_mesh(&p, [1.0; 3]).unwrap();
    assert_eq!(d.triangles.len(), 4, "the two without area are dropped");
    for mode in [MeshMode::Convex, MeshMode::Triangles] {
        let e = mesh_error(
            "degenerate.obj",
            b"v 0 0 0\nv 0 0 0\nv 1 1 1\nf 1 2 3\n",
            mode,
        );
        assert!(e.contains("holds no triangles (none with an area)"), "{e}");
    }
}

#[test]
fn a_flat_mesh_is_a_triangle_mesh_but_not_a_hull() {
    let flat = b"v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 3\nf 2 4 3\n";
    let p = write("flat.obj", flat);
    assert!(mesh_shape(&p, MeshMode::Triangles, [1.0; 3]).is_ok());
    let e = mesh_error("flat.obj", flat, MeshMode::Convex);
    assert!(e.contains("is degenerate (flat or a single point)"), "{e}");
}

#[test]
fn missing_materials_are_ignored_and_bad_indices_and_garbage_refused() {
    let tet = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    let p = write(
        "no-mtl.obj",
        format!("mtllib nowhere.mtl\nusemtl red\n{tet}").as_bytes(),
    );
    assert_eq!(read_mesh(&p, [1.0; 3]).unwrap().triangles.len(), 4);
    let e = mesh_error(
        "bad-index.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
        MeshMode::Convex,
    );
    assert!(e.contains("out of bounds") || e.contains("past the"), "{e}");
    let e = mesh_error(
        "garbage.stl",
        b"solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n",
        MeshMode::Triangles,
    );
    assert!(e.contains("garbage.stl"), "{e}");
    let e = mesh_error(
        "cut.dae",
        b"<?xml version=\"1.0\"?><COLLADA><library_geometries><geometry id=\"g\"><mesh>",
        MeshMode::Convex,
    );
    assert!(
        e.contains("never closed") || e.contains("no triangles"),
        "{e}"
    );
}

#[test]
fn malformed_urdfs_are_errors_naming_the_problem() {
    let arm = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/arm.urdf"))
        .unwrap();
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/wedge.obj"),
        dir().join("wedge.obj"),
    )
    .unwrap();
    let cases = [
        (
            "truncated",
            arm[..arm.len() / 2].to_string(),
            "not well-formed XML",
        ),
        ("empty", String::new(), "not well-formed XML"),
        (
            "nan-origin",
            arm.replace("<origin xyz=\"0 0 0.1\"/>", "<origin xyz=\"nan 0 0.1\"/>"),
            "is not finite",
        ),
        (
            "huge-origin",
            arm.replace("<origin xyz=\"0 0 0.1\"/>", "<origin xyz=\"1e30 0 0.1\"/>"),
            "lies more than 10000 m away",
        ),
        (
            "nan-limit",
            arm.replace("lower=\"0\" upper=\"0.5\"", "lower=\"nan\" upper=\"0.5\""),
            "lower=\"nan\">: NaN is not finite",
        ),
        (
            "zero-axis",
            arm.replace("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>"),
            "needs a non-zero axis",
        ),
        (
            "unknown-parent",
            arm.replace("<parent link=\"base\"/>", "<parent link=\"bse\"/>"),
            "names link `bse`, which does not exist",
        ),
    ];
    for (name, text, want) in cases {
        let p = write(&format!("{name}.urdf"), text.as_bytes());
        let e = load_urdf(&p, &UrdfOptions::default())
            .err()
            .unwrap_or_else(|| panic!("{name}.urdf loaded"));
        let msg = e.to_string();
        assert!(msg.contains(want) && msg.contains(name), "{name}: {msg}");
    }
}

#[test]
fn the_collada_file_that_panicked_mesh_loader_is_an_error() {
    // Found by `cargo fuzz run mesh` (FUZZING.md): mesh-loader 0.1.13 panics ("no entry
    // found for key") on this file; spatula catches it and says so.
    let p = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fuzz/collada-missing-key.dae"
    );
    for mode in [MeshMode::Convex, MeshMode::Triangles] {
        let e = mesh_shape(std::path::Path::new(p), mode, [1.0; 3]).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains(
                "the mesh reader failed on this file (malformed?): no entry found for key"
            ),
            "{msg}"
        );
    }
}

#[test]
fn the_garbled_urdf_that_panicked_urdf_rs_is_an_error() {
    // Found by `cargo fuzz run urdf` (FUZZING.md): urdf-rs 0.10 (RustyXML) panicked with "No
    // namespace prefix bound" on this file. spatula now reads URDFs itself; the file is
    // still not XML, and the error says where.
    let p = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fuzz/urdf-unbound-namespace.urdf"
    );
    let text = std::fs::read_to_string(p).unwrap();
    let e = spatula::robot::parse_urdf(
        &text,
        None,
        "urdf-unbound-namespace.urdf",
        &spatula::robot::UrdfOptions::default(),
    )
    .unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("urdf-unbound-namespace.urdf"), "{msg}");
    assert!(
        msg.contains("not well-formed XML") && msg.contains(":"),
        "{msg}"
    );
}
