//! Tests of the URDF XML reader.

use super::*;

fn read_ok(text: &str) -> (Robot, Vec<String>) {
    let mut w = Warnings::default();
    let r = read(text, &mut w, true).unwrap();
    (r, w.finish())
}

#[test]
fn a_declaration_after_a_comment_is_ignored_with_a_warning() {
    let (r, w) = read_ok("<!-- made by hand -->\n<?xml version=\"1.0\" ?>\n<robot name=\"r\"><link name=\"a\"/></robot>");
    assert_eq!(r.name, "r");
    assert_eq!(w.len(), 1);
    assert!(w[0].starts_with("line 2: the XML declaration"), "{w:?}");
}

#[test]
fn undeclared_prefixes_are_declared_and_their_elements_ignored() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><xacro:property name=\"x\" value=\"1\"/><link name=\"a\"/></robot>",
    );
    assert_eq!(r.links.len(), 1);
    assert!(w[0].contains("`xacro` is used but never declared"), "{w:?}");
}

#[test]
fn numbers_tolerate_whitespace_and_vectors_extra_numbers() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><link name=\"a\"><visual><origin xyz=\" 1  2 3 \" rpy=\"0 0 0 0\"/><geometry><sphere radius=\" 0.5 \"/></geometry></visual></link></robot>",
    );
    assert_eq!(r.links[0].visual[0].origin.xyz(), [1.0, 2.0, 3.0]);
    assert_eq!(r.links[0].visual[0].geometry, Geometry::Sphere(0.5));
    assert_eq!(w.len(), 1);
    assert!(w[0].contains("has 4 numbers; the first 3 count"), "{w:?}");
}

#[test]
fn too_few_numbers_and_words_are_errors_with_the_line() {
    let mut w = Warnings::default();
    let e = read("<robot name=\"r\">\n<link name=\"a\"><visual><origin xyz=\"1\"/><geometry><sphere radius=\"1\"/></geometry></visual></link></robot>", &mut w, true).unwrap_err();
    assert!(
        e.starts_with("line 2: <origin xyz=\"1\"> has 1 number; it needs 3"),
        "{e}"
    );
    let e = read("<robot name=\"r\"><link name=\"a\"><visual><geometry><sphere radius=\"big\"/></geometry></visual></link></robot>", &mut w, true).unwrap_err();
    assert!(e.contains("`big` is not a number"), "{e}");
}

#[test]
fn pybullet_number_habits_are_read_with_warnings() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"0.07, 0, -0.69\"/><limit lower=\"-1.57.\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>\r\n\0",
    );
    assert_eq!(r.joints[0].origin.xyz(), [0.07, 0.0, -0.69]);
    assert_eq!(
        r.joints[0].limits,
        Some(Limits {
            lower: -1.57,
            upper: 1.0
        })
    );
    assert_eq!(w.len(), 3, "{w:?}");
    assert!(w[0].contains("NUL bytes"), "{w:?}");
    assert!(
        w.iter().any(|x| x.contains("`-1.57.` read as -1.57")),
        "{w:?}"
    );
    assert!(w.iter().any(|x| x.contains("with commas")), "{w:?}");
}

#[test]
fn inline_materials_are_reused_by_name_and_stray_geometry_children_ignored() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><link name=\"a\"><visual><geometry><sphere radius=\"1\"/></geometry><material name=\"m\"><color rgba=\"1 0 0 1\"/></material></visual></link>\n<link name=\"b\"><visual><geometry><mesh filename=\"x.obj\"/><material name=\"grey\"/></geometry><material name=\"m\"/></visual></link></robot>",
    );
    assert_eq!(r.links[1].visual[0].rgba, Some([1.0, 0.0, 0.0, 1.0]));
    assert_eq!(w, vec!["elements inside <geometry> besides its shape, ignored: <material> in link `b` (line 2)".to_string()]);
}

#[test]
fn optenv_leftovers_take_their_default() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"$(optenv SPATULA_TEST_UNSET_XYZ 0.19 0 0.149)\"/></joint></robot>",
    );
    assert_eq!(r.joints[0].origin.xyz(), [0.19, 0.0, 0.149]);
    assert!(w[0].contains("xacro leftover"), "{w:?}");
    let mut w = Warnings::default();
    let e = read("<robot name=\"r\"><link name=\"a\"><visual><geometry><sphere radius=\"${r}\"/></geometry></visual></link></robot>", &mut w, true).unwrap_err();
    assert!(e.contains("run xacro"), "{e}");
}

#[test]
fn limits_follow_pybullet() {
    let joint = |limit: &str| {
        format!("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>{limit}</joint></robot>")
    };
    let (r, w) = read_ok(&joint(
        "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>",
    ));
    assert_eq!(r.joints[0].limits, None);
    assert!(w[0].contains("lower > upper, unlimited"), "{w:?}");
    let (r, w) = read_ok(&joint("<limit lower=\"-1\" upper=\"1\"/>"));
    assert_eq!(
        r.joints[0].limits,
        Some(Limits {
            lower: -1.0,
            upper: 1.0
        })
    );
    assert!(w[0].contains("without velocity or effort"), "{w:?}");
    let (r, w) = read_ok(&joint(""));
    assert_eq!(r.joints[0].limits, None);
    assert!(w[0].contains("without <limit>"), "{w:?}");
}

#[test]
fn zero_size_shapes_are_dropped_and_planes_are_slabs() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><link name=\"a\"><collision><geometry><sphere radius=\"0\"/></geometry></collision><collision><geometry><plane normal=\"0 0 1\"/></geometry></collision></link></robot>",
    );
    assert_eq!(r.links[0].collision.len(), 1);
    assert_eq!(
        r.links[0].collision[0].geometry,
        Geometry::Box([200.0, 200.0, 1.0])
    );
    assert!((r.links[0].collision[0].origin.xyz()[2] + 0.5).abs() < 1e-12);
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(
        w.iter().any(
            |x| x.starts_with("zero-size shapes dropped: link `a` <collision> sphere radius 0")
        ),
        "{w:?}"
    );
}

#[test]
fn unknown_elements_are_named_and_known_extensions_are_quiet() {
    let (r, w) = read_ok(
        "<robot name=\"r\"><gazebo/><transmission/><wiggle/><link name=\"a\"><contact><lateral_friction value=\"0.8\"/></contact></link></robot>",
    );
    assert_eq!(r.links[0].friction, Some(0.8));
    assert_eq!(
        w,
        vec!["ignored elements spatula does not know: <wiggle> (line 1)".to_string()]
    );
}

#[test]
fn optenv_reads_no_environment_where_it_may_not() {
    // PATH is set in any test run, and is no number: read, it fails; not read, the default.
    let text = "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"$(optenv PATH 0.1 0 0)\"/></joint></robot>";
    let mut w = Warnings::default();
    assert!(read(text, &mut w, true).is_err());
    let mut w = Warnings::default();
    let r = read(text, &mut w, false).unwrap();
    assert_eq!(r.joints.len(), 1);
    assert!(w.finish().iter().any(|m| m.contains("its default")));
}
