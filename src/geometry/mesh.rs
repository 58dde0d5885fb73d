//! Reading collision meshes from STL, OBJ and Collada files (through `mesh-loader`).

use std::path::Path;
use std::sync::Arc;

use super::{Geometry, GeometryError, Shape};

/// How a mesh file becomes collision geometry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeshMode {
    /// The convex hull of all vertices: right for dynamic objects (solid, fast, stable).
    Convex,
    /// The exact triangles: right for static objects (counters, shelves, sinks).
    Triangles,
}

/// A triangle soup read from a file: vertices (metres, after scaling) and triangles.
#[derive(Clone, Debug)]
pub struct MeshData {
    /// Vertices, metres.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

/// Coordinates (after scaling) farther than this from the origin are refused, metres: a
/// kitchen is metres across, and a mesh in micrometres or a corrupt file is not.
pub const MAX_COORDINATE: f64 = 1e4;

/// Reads every mesh in `path` into one triangle soup, multiplying coordinates by `scale`.
///
/// Fails with a message naming the file when it is missing, unreadable, of an unknown
/// format (accepted: `.stl`, `.obj`, `.dae`), truncated (a binary STL shorter than its
/// header says), has a vertex that is not finite or lies beyond [`MAX_COORDINATE`], or
/// holds no triangles. Repairs, silently: triangles of zero area (a repeated vertex, three
/// points on a line) are dropped, and materials the file names but does not ship are
/// ignored (collision geometry has none).
pub fn read_mesh(path: &Path, scale: [f64; 3]) -> Result<MeshData, GeometryError> {
    let parts = read_mesh_parts(path, scale)?;
    let mut data = MeshData {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for p in parts {
        let base = data.vertices.len() as u32;
        data.vertices.extend(p.vertices);
        data.triangles.extend(
            p.triangles
                .iter()
                .map(|f| [f[0] + base, f[1] + base, f[2] + base]),
        );
    }
    Ok(data)
}

/// Reads the meshes of `path` one by one (an OBJ file's `o` objects, a Collada file's
/// geometries), dropping empty ones; fails like [`read_mesh`].
pub fn read_mesh_parts(path: &Path, scale: [f64; 3]) -> Result<Vec<MeshData>, GeometryError> {
    let err = |reason: String| GeometryError::MeshFile {
        path: path.display().to_string(),
        reason,
    };
    for s in scale {
        if !(s.is_finite() && s != 0.0) {
            return Err(err(format!(
                "scale component {s} must be a finite non-zero number"
            )));
        }
    }
    if !path.exists() {
        return Err(err(
            "no such file (a relative path is read from the current directory)".into(),
        ));
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    if !matches!(ext.as_str(), "stl" | "obj" | "dae") {
        return Err(err(format!(
            "unknown mesh format `.{ext}`; accepted: .stl, .obj, .dae"
        )));
    }
    if ext == "stl" {
        check_binary_stl_length(path).map_err(err)?;
    }
    let loader = mesh_loader::Loader::default();
    // mesh-loader can panic on malformed input; a bad file must be an error, not a crash.
    let loaded = crate::panics::catch(|| loader.load(path))
        .map_err(|p| {
            err(format!(
                "the mesh reader failed on this file (malformed?): {}",
                crate::panics::text(&p)
            ))
        })?
        .map(|scene| {
            // The reader repeats a vertex for every face that uses it: widen each distinct
            // coordinate once.
            let mut wide = std::collections::HashMap::<u32, f64, BitsHash>::default();
            let mut text = String::new();
            let mut widen_once = |x: f32| {
                *wide
                    .entry(x.to_bits())
                    .or_insert_with(|| widen_with(x, &mut text))
            };
            scene
                .meshes
                .iter()
                .map(|m| {
                    let v = m.vertices.iter().map(|v| v.map(&mut widen_once)).collect();
                    (v, m.faces.clone())
                })
                .collect::<Vec<_>>()
        });
    // mesh-loader refuses OBJ faces that name texture or normal indices a file does not
    // have; the geometry is still there, and PyBullet reads it.
    let meshes = match loaded {
        Ok(m) => m,
        Err(e) if ext == "obj" => obj_geometry(path).map_err(|_| err(e.to_string()))?,
        Err(e) => return Err(err(e.to_string())),
    };
    let mut parts = Vec::new();
    for (raw, faces) in &meshes {
        if faces.is_empty() || raw.is_empty() {
            continue;
        }
        let vertices: Vec<[f64; 3]> = raw
            .iter()
            .map(|v| [v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]])
            .collect();
        if let Some(v) = vertices.iter().find(|v| v.iter().any(|c| !c.is_finite())) {
            return Err(err(format!("vertex {v:?} is not finite")));
        }
        if let Some(v) = vertices
            .iter()
            .find(|v| v.iter().any(|c| c.abs() > MAX_COORDINATE))
        {
            return Err(err(format!(
                "vertex {v:?} lies more than {MAX_COORDINATE} m from the origin; is the mesh in another unit? give a scale"
            )));
        }
        let n = vertices.len() as u32;
        if let Some(f) = faces.iter().find(|f| f.iter().any(|&i| i >= n)) {
            return Err(err(format!(
                "face {f:?} names a vertex past the {n} vertices"
            )));
        }
        let triangles: Vec<[u32; 3]> = faces
            .iter()
            .copied()
            .filter(|f| has_area(&vertices, f))
            .collect();
        if triangles.is_empty() {
            continue;
        }
        parts.push(MeshData {
            vertices,
            triangles,
        });
    }
    if parts.is_empty() {
        return Err(err("the file holds no triangles (none with an area)".into()));
    }
    Ok(parts)
}

/// The vertices and faces of an OBJ file, one part per `o` object: `v` lines and the vertex
/// indices of `f` lines (1-based or negative, `v/vt/vn` forms), polygons split into fans.
/// Everything else (texture coordinates, normals, materials, groups) is ignored.
type Part = (Vec<[f64; 3]>, Vec<[u32; 3]>);

fn obj_geometry(path: &Path) -> Result<Vec<Part>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let mut all: Vec<[f64; 3]> = Vec::new();
    let mut parts: Vec<Vec<[usize; 3]>> = vec![Vec::new()];
    for (n, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let c: Vec<f64> = words
                    .take(3)
                    .map(|w| w.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| format!("line {}: a vertex that is not three numbers", n + 1))?;
                if c.len() != 3 {
                    return Err(format!(
                        "line {}: a vertex that is not three numbers",
                        n + 1
                    ));
                }
                all.push([c[0], c[1], c[2]]);
            }
            Some("f") => {
                let mut ids = Vec::new();
                for w in words {
                    let i: i64 = w
                        .split('/')
                        .next()
                        .and_then(|x| x.parse().ok())
                        .ok_or_else(|| format!("line {}: face index `{w}`", n + 1))?;
                    let k = if i < 0 { all.len() as i64 + i } else { i - 1 };
                    if k < 0 || k >= all.len() as i64 {
                        return Err(format!("line {}: face index {i} past the vertices", n + 1));
                    }
                    ids.push(k as usize);
                }
                let part = parts.last_mut().expect("one part at least");
                for t in 1..ids.len().saturating_sub(1) {
                    part.push([ids[0], ids[t], ids[t + 1]]);
                }
            }
            Some("o") if parts.last().is_some_and(|p| !p.is_empty()) => parts.push(Vec::new()),
            _ => {}
        }
    }
    // Each part keeps the vertices its faces use, renumbered.
    Ok(parts
        .into_iter()
        .filter(|p| !p.is_empty())
        .map(|faces| {
            let mut index = std::collections::HashMap::new();
            let mut vertices = Vec::new();
            let mut id = |k: usize| {
                *index.entry(k).or_insert_with(|| {
                    vertices.push(all[k]);
                    (vertices.len() - 1) as u32
                })
            };
            let triangles = faces.iter().map(|f| f.map(&mut id)).collect();
            (vertices, triangles)
        })
        .collect())
}

/// Whether the triangle `f` of `v` has an area (not a repeated vertex or a line).
fn has_area(v: &[[f64; 3]], f: &[u32; 3]) -> bool {
    let [a, b, c] = f.map(|i| v[i as usize]);
    let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    let area2 = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let scale = (e1.iter().chain(&e2).map(|x| x * x).sum::<f64>()).max(1e-300);
    area2 > 1e-12 * scale
}

/// A binary STL is 84 bytes and 50 per triangle its header counts; shorter is truncated.
/// (An ASCII STL starts with `solid` and does not match that length.)
fn check_binary_stl_length(path: &Path) -> Result<(), String> {
    use std::io::Read;
    let mut head = [0u8; 84];
    let len = std::fs::metadata(path)
        .map_err(|e| format!("cannot read it: {e}"))?
        .len();
    let mut f = std::fs::File::open(path).map_err(|e| format!("cannot read it: {e}"))?;
    if len < 84 || f.read_exact(&mut head).is_err() {
        // Too short to be binary: the reader decides whether it is ASCII.
        return Ok(());
    }
    let count = u64::from(u32::from_le_bytes([head[80], head[81], head[82], head[83]]));
    let expected = 84 + 50 * count;
    let ascii = head.starts_with(b"solid") && len != expected;
    if !ascii && len < expected {
        return Err(format!(
            "truncated: a binary STL of {count} triangles (as its header says) has {expected} bytes, this file {len}"
        ));
    }
    Ok(())
}

/// mesh-loader reads coordinates as `f32`; `0.2` in a file becomes 0.200000003. Widening
/// through the shortest decimal that round-trips gives back the number as written (the
/// decimal is written into `text`, reused: no allocation per number).
fn widen_with(x: f32, text: &mut String) -> f64 {
    use std::fmt::Write;
    text.clear();
    let _ = write!(text, "{x}");
    text.parse::<f64>().unwrap_or(x as f64)
}

/// Hashing of `f32` bit patterns for the widening memo: one multiplication (the bits are
/// already well spread; SipHash would cost more than the lookup saves).
#[derive(Default, Clone, Copy)]
struct BitsHash;

impl std::hash::BuildHasher for BitsHash {
    type Hasher = BitsHasher;
    fn build_hasher(&self) -> BitsHasher {
        BitsHasher(0)
    }
}

struct BitsHasher(u64);

impl std::hash::Hasher for BitsHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 = (self.0 ^ u64::from(*b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    fn write_u32(&mut self, x: u32) {
        self.0 = u64::from(x).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

/// Collision shapes read from a mesh file: one convex hull per part of the file (an OBJ
/// file's `o` objects: a convex decomposition by part), or one triangle mesh of all of it.
pub fn mesh_shapes(
    path: &Path,
    mode: MeshMode,
    scale: [f64; 3],
) -> Result<Vec<Shape>, GeometryError> {
    match mode {
        MeshMode::Triangles => Ok(vec![mesh_shape(path, mode, scale)?]),
        MeshMode::Convex => read_mesh_parts(path, scale)?
            .into_iter()
            .map(|p| {
                Shape::new(Geometry::ConvexHull {
                    points: Arc::from(p.vertices),
                    source: Some(path.to_path_buf()),
                })
                .map_err(|e| GeometryError::MeshFile {
                    path: path.display().to_string(),
                    reason: e.to_string(),
                })
            })
            .collect(),
    }
}

/// A collision shape read from a mesh file: the convex hull of all of it or its exact
/// triangles.
pub fn mesh_shape(path: &Path, mode: MeshMode, scale: [f64; 3]) -> Result<Shape, GeometryError> {
    let data = read_mesh(path, scale)?;
    let source = Some(path.to_path_buf());
    let geometry = match mode {
        MeshMode::Convex => Geometry::ConvexHull {
            points: Arc::from(data.vertices),
            source,
        },
        MeshMode::Triangles => Geometry::TriMesh {
            vertices: Arc::from(data.vertices),
            triangles: Arc::from(data.triangles),
            source,
        },
    };
    Shape::new(geometry).map_err(|e| GeometryError::MeshFile {
        path: path.display().to_string(),
        reason: e.to_string(),
    })
}

#[cfg(test)]
mod test {
    use super::*;

    fn write(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("spatula-mesh-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn reads_an_obj_tetrahedron() {
        let p = write(
            "tet.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
        );
        let d = read_mesh(&p, [2.0, 2.0, 2.0]).unwrap();
        assert_eq!(d.triangles.len(), 4);
        assert!(d.vertices.iter().any(|v| v[2] == 2.0));
        let s = mesh_shape(&p, MeshMode::Convex, [1.0; 3]).unwrap();
        assert!((s.volume() - 1.0 / 6.0).abs() < 1e-4);
    }

    #[test]
    fn missing_empty_and_unknown_files_are_errors() {
        let e = read_mesh(Path::new("/no/such/mug.stl"), [1.0; 3]).unwrap_err();
        assert!(e.to_string().contains("no such file"), "{e}");
        let p = write("empty.obj", "");
        let e = read_mesh(&p, [1.0; 3]).unwrap_err();
        assert!(e.to_string().contains("no triangles"), "{e}");
        let p = write("mesh.ply", "ply");
        let e = read_mesh(&p, [1.0; 3]).unwrap_err();
        assert!(e.to_string().contains(".stl"), "{e}");
    }
}
