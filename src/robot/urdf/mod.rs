//! Reading URDF files into [`Model`]s: the files ROS (urdfdom) and PyBullet load, with
//! every repair reported as a warning ([`Model::warnings`]).
//!
//! The XML is read with roxmltree (see `xml.rs` for what is tolerated and what stays an
//! error). urdf-rs, which spatula used before, refuses files these tools load (a `<limit>`
//! without `velocity`, an XML declaration after a comment, `lower > upper`), and its
//! errors carry no line numbers; reading the elements ourselves gives both.
//!
//! **Mass.** A link without `<inertial>`, or with mass 0, is a massless frame (a tool
//! frame, a sensor mount): it carries no mass of its own, as in KDL. A link with mass whose
//! principal inertias are zero, negative or missing gets the inertia of its collision
//! geometry (else its visual geometry) filled with that mass, about its inertial frame,
//! with a warning. A model whose joints are all fixed and whose links weigh something is an
//! object physics moves; one whose root has mass 0 is static (PyBullet's convention).
//!
//! **Meshes.** `package://pkg/rel` is looked up as `dir/pkg/rel` in each directory of the
//! package path (in order: [`UrdfOptions::package_path`], then `$SPATULA_PACKAGE_PATH`,
//! then `$ROS_PACKAGE_PATH`, both colon-separated), then in the URDF's own folder and every
//! folder above it, as PyBullet does (so `package://meshes/...` next to the file works). A
//! relative path is relative to the URDF's folder; `file://` is absolute. A missing
//! collision mesh is an error that names the file and every place tried; a missing visual
//! mesh is a warning, and that part is not drawn.
//!
//! **Collision meshes** of links that can move (a movable joint lies between them and the
//! root: arms, drawers) and of objects physics moves become one convex hull per part of the
//! mesh file (an OBJ file's `o` objects), solid and fast for contact; links fixed to the
//! root (counters, walls, the robot base) keep their exact triangles. [`CollisionMode`]
//! overrides this. Visual meshes are kept as triangles for rendering.

mod check;
mod inertia;
mod meshes;
mod xml;

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use super::error::{close_names, RobotError};
use super::model::{Inertial, Joint, Link, Mimic, Model, Visual};
use crate::geometry::{Geometry, MeshMode, Shape};
pub use check::{check_urdfs, urdf_files, Outcome, UrdfCheck};
use meshes::cached_mesh;
pub use meshes::resolve_mesh;

/// How collision meshes become shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CollisionMode {
    /// Convex hulls for links that can move and for objects physics moves, triangles for
    /// links fixed to the root.
    Auto,
    /// Convex hulls everywhere.
    Convex,
    /// Exact triangles everywhere.
    Triangles,
}

/// Options for reading a URDF.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct UrdfOptions {
    /// Directories searched for `package://` meshes before the environment variables.
    pub package_path: Vec<PathBuf>,
    /// How collision meshes become shapes.
    pub collision: CollisionMode,
    /// Reuse models and meshes read before (default true); false reads everything again (for
    /// measuring load times).
    pub cache: bool,
    /// When set, meshes are read only from under these directories (a sandboxed session's,
    /// resolved), and the environment's package paths are not searched (default `None`:
    /// anywhere).
    pub readable: Option<Vec<PathBuf>>,
}

impl Default for UrdfOptions {
    fn default() -> Self {
        UrdfOptions {
            package_path: Vec::new(),
            collision: CollisionMode::Auto,
            cache: true,
            readable: None,
        }
    }
}

/// `$SPATULA_PACKAGE_PATH` then `$ROS_PACKAGE_PATH`, split at colons.
pub fn environment_package_path() -> Vec<PathBuf> {
    ["SPATULA_PACKAGE_PATH", "ROS_PACKAGE_PATH"]
        .iter()
        .filter_map(std::env::var_os)
        .flat_map(|v| std::env::split_paths(&v).collect::<Vec<_>>())
        .filter(|p| !p.as_os_str().is_empty())
        .collect()
}

type ModelCache =
    Mutex<HashMap<(PathBuf, UrdfOptions, Vec<PathBuf>), (std::time::SystemTime, Arc<Model>)>>;

/// Reads a URDF file. Models are cached per file, options and modification time, so loading
/// the same robot twice parses it once.
pub fn load_urdf(path: &Path, options: &UrdfOptions) -> Result<Arc<Model>, RobotError> {
    static CACHE: OnceLock<ModelCache> = OnceLock::new();
    let io = |e: std::io::Error| RobotError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    let canonical = path.canonicalize().map_err(io)?;
    let modified = std::fs::metadata(&canonical)
        .and_then(|m| m.modified())
        .map_err(io)?;
    let key = (
        canonical.clone(),
        options.clone(),
        environment_package_path(),
    );
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if options.cache {
        if let Some((t, m)) = cache.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
            if *t == modified {
                return Ok(m.clone());
            }
        }
    }
    let bytes = std::fs::read(&canonical).map_err(io)?;
    let text = String::from_utf8(bytes).map_err(|e| RobotError::Format {
        source_name: path.display().to_string(),
        reason: format!(
            "the file is not UTF-8 text (byte {} is not); a URDF is XML text",
            e.utf8_error().valid_up_to()
        ),
    })?;
    let model = Arc::new(parse_urdf(
        &text,
        Some(&canonical),
        &path.display().to_string(),
        options,
    )?);
    cache
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(key, (modified, model.clone()));
    Ok(model)
}

/// Parses URDF text. `file` (if any) anchors relative and `package://` mesh paths;
/// `source_name` names the text in errors.
pub fn parse_urdf(
    text: &str,
    file: Option<&Path>,
    source_name: &str,
    options: &UrdfOptions,
) -> Result<Model, RobotError> {
    let format = |reason: String| RobotError::Format {
        source_name: source_name.to_string(),
        reason,
    };
    let structure = |reason: String| RobotError::Structure {
        source_name: source_name.to_string(),
        reason,
    };
    let mut warnings = xml::Warnings::default();
    let robot = xml::read(text, &mut warnings, options.readable.is_none()).map_err(format)?;
    let (index, joint_names) = check_tree(&robot).map_err(structure)?;
    let joints = joints_of(&robot, &index, &joint_names).map_err(format)?;
    let bodies = Bodies::of(&robot, &joints, &mut warnings);
    let base_dir = file.and_then(|f| f.parent()).map(Path::to_path_buf);
    let modes: Vec<MeshMode> = (0..robot.links.len())
        .map(|i| match options.collision {
            CollisionMode::Convex => MeshMode::Convex,
            CollisionMode::Triangles => MeshMode::Triangles,
            CollisionMode::Auto if bodies.dynamic_object || bodies.moves[i] => MeshMode::Convex,
            CollisionMode::Auto => MeshMode::Triangles,
        })
        .collect();
    let meshes = Meshes::read(&robot, &modes, base_dir.as_deref(), options);
    let mut links = Vec::with_capacity(robot.links.len());
    for (i, l) in robot.links.iter().enumerate() {
        let at = (l.name.as_str(), base_dir.as_deref(), options);
        let mut collision = Vec::new();
        for c in &l.collision {
            collision.extend(meshes.shapes_of(c, modes[i], at)?);
        }
        let mut visual = Vec::new();
        for v in &l.visual {
            match meshes.shapes_of(v, MeshMode::Triangles, at) {
                Ok(shapes) => visual.extend(shapes.into_iter().map(|shape| Visual {
                    shape,
                    rgba: v.rgba,
                })),
                Err(RobotError::MissingMesh { filename, .. }) => warnings.group(
                    "visual meshes not found (those parts are not drawn)",
                    format!("`{filename}` of link `{}` (line {})", l.name, v.line),
                ),
                Err(e) => return Err(e),
            }
        }
        let inertial = inertial_of(l, i == bodies.root, &collision, &visual, &mut warnings);
        links.push(Link {
            name: l.name.clone(),
            parent_joint: None,
            collision,
            visual,
            inertial,
            friction: l.friction,
        });
    }
    let mut model = Model::new(
        &robot.name,
        links,
        joints,
        file.map(Path::to_path_buf),
        source_name,
    )?;
    model.set_warnings(warnings.finish());
    model.set_moves_as_object(bodies.dynamic_object);
    Ok(model)
}

/// The joints, their links and mimicked joints by index.
fn joints_of(
    robot: &xml::Robot,
    index: &HashMap<&str, usize>,
    joint_names: &HashMap<&str, usize>,
) -> Result<Vec<Joint>, String> {
    let mut joints = Vec::with_capacity(robot.joints.len());
    for j in &robot.joints {
        let mimic = match &j.mimic {
            Some((master, multiplier, offset)) => Some(Mimic {
                joint: *joint_names.get(master.as_str()).ok_or_else(|| {
                    format!(
                        "line {}: joint `{}` mimics `{master}`, which does not exist",
                        j.line, j.name
                    )
                })?,
                multiplier: *multiplier,
                offset: *offset,
            }),
            None => None,
        };
        joints.push(Joint {
            name: j.name.clone(),
            kind: j.kind,
            parent: index[j.parent.as_str()],
            child: index[j.child.as_str()],
            origin: j.origin,
            axis: j.axis,
            limits: j.limits,
            mimic,
        });
    }
    Ok(joints)
}

/// What moves: the links below a movable joint, and whether the whole file is one object
/// physics moves (no movable joint, some mass, a root not of mass 0).
struct Bodies {
    moves: Vec<bool>,
    root: usize,
    dynamic_object: bool,
}

impl Bodies {
    fn of(robot: &xml::Robot, joints: &[Joint], warnings: &mut xml::Warnings) -> Bodies {
        let mut parent_joint: HashMap<usize, usize> = HashMap::new();
        for (k, j) in joints.iter().enumerate() {
            parent_joint.insert(j.child, k);
        }
        let moves = |mut link: usize| {
            while let Some(&k) = parent_joint.get(&link) {
                if joints[k].kind.is_movable() {
                    return true;
                }
                link = joints[k].parent;
            }
            false
        };
        let rigid = !joints.iter().any(|j| j.kind.is_movable());
        let weighs = robot
            .links
            .iter()
            .any(|l| l.inertial.as_ref().is_some_and(|i| i.mass > 0.0));
        let root = (0..robot.links.len())
            .find(|i| !parent_joint.contains_key(i))
            .unwrap_or(0);
        let root_inertial = robot.links[root].inertial.as_ref();
        if rigid {
            if let Some(i) = root_inertial.filter(|i| i.mass == 0.0) {
                warnings.push(format!(
                    "line {}: the root link `{}` has mass 0: a static body (PyBullet's convention)",
                    i.line, robot.links[root].name
                ));
            }
        }
        Bodies {
            moves: (0..robot.links.len()).map(moves).collect(),
            root,
            dynamic_object: rigid && weighs && root_inertial.is_none_or(|i| i.mass > 0.0),
        }
    }
}

/// A link's mass properties: `None` for a massless frame (mass 0, noted unless it is the
/// root); inertias that are not positive computed from its geometry, with a warning.
fn inertial_of(
    l: &xml::Link,
    is_root: bool,
    collision: &[Shape],
    visual: &[Visual],
    warnings: &mut xml::Warnings,
) -> Option<Inertial> {
    let x = l.inertial.as_ref()?;
    if x.mass <= 0.0 {
        if !is_root {
            warnings.group(
                "links with mass 0, massless frames (as in KDL)",
                format!("`{}` (line {})", l.name, x.line),
            );
        }
        return None;
    }
    let mut inertia = x.inertia;
    if !inertia::is_physical(&inertia) {
        let shapes: Vec<&Shape> = if collision.is_empty() {
            visual.iter().map(|v| &v.shape).collect()
        } else {
            collision.iter().collect()
        };
        inertia = inertia::from_shapes(&shapes, x.mass, &x.origin);
        warnings.group(
            "inertias that are not positive, computed from the link's geometry and mass",
            format!("`{}` (line {})", l.name, x.line),
        );
    }
    Some(Inertial {
        mass: x.mass,
        origin: x.origin,
        inertia,
    })
}

/// Name → index of links and joints, once the joints are checked to form a tree: every
/// link named once, every joint naming links that exist, one parent per link, one root, no
/// loop. Messages give the line.
#[allow(clippy::type_complexity)]
fn check_tree(robot: &xml::Robot) -> Result<(HashMap<&str, usize>, HashMap<&str, usize>), String> {
    let mut index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if let Some(&first) = index.get(l.name.as_str()) {
            return Err(format!(
                "line {}: a second link named `{}` (the first is at line {})",
                l.line, l.name, robot.links[first].line
            ));
        }
        index.insert(&l.name, i);
    }
    if robot.links.is_empty() {
        return Err("there are no links; a URDF needs at least one <link>".into());
    }
    let mut joint_names: HashMap<&str, usize> = HashMap::new();
    let mut parent_of: Vec<Option<usize>> = vec![None; robot.links.len()];
    for (k, j) in robot.joints.iter().enumerate() {
        if let Some(&first) = joint_names.get(j.name.as_str()) {
            return Err(format!(
                "line {}: a second joint named `{}` (the first is at line {})",
                j.line, j.name, robot.joints[first].line
            ));
        }
        joint_names.insert(&j.name, k);
        for name in [&j.parent, &j.child] {
            if !index.contains_key(name.as_str()) {
                let close = close_names(name, robot.links.iter().map(|l| l.name.as_str()));
                return Err(format!(
                    "line {}: joint `{}` names link `{name}`, which does not exist{}",
                    j.line,
                    j.name,
                    if close.is_empty() {
                        String::new()
                    } else {
                        format!("; did you mean {}?", close.join(", "))
                    }
                ));
            }
        }
        let (p, c) = (index[j.parent.as_str()], index[j.child.as_str()]);
        if p == c {
            return Err(format!(
                "line {}: joint `{}` connects link `{}` to itself",
                j.line, j.name, j.parent
            ));
        }
        if let Some(other) = parent_of[c] {
            return Err(format!(
                "line {}: link `{}` is the child of two joints, `{}` (line {}) and `{}` (a loop)",
                j.line, j.child, robot.joints[other].name, robot.joints[other].line, j.name
            ));
        }
        parent_of[c] = Some(k);
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&i| parent_of[i].is_none())
        .collect();
    if roots.len() > 1 {
        let names: Vec<String> = roots.iter().map(|&i| robot.links[i].name.clone()).collect();
        let lines: Vec<String> = roots
            .iter()
            .map(|&i| robot.links[i].line.to_string())
            .collect();
        return Err(format!(
            "{} roots ({}, at lines {}); a model needs exactly one link without a parent joint: connect the others with joints",
            roots.len(),
            names.join(", "),
            lines.join(", ")
        ));
    }
    // One root and one parent each: a loop is a set of links that never reaches it.
    for start in 0..robot.links.len() {
        let mut seen = HashSet::new();
        let mut at = start;
        while let Some(k) = parent_of[at] {
            if !seen.insert(at) {
                let j = &robot.joints[k];
                return Err(format!(
                    "line {}: the joints form a loop through link `{}` (joint `{}`)",
                    j.line, robot.links[at].name, j.name
                ));
            }
            at = index[robot.joints[k].parent.as_str()];
        }
    }
    Ok((index, joint_names))
}

/// The mesh files a URDF names, read side by side (on rayon's pool) before the links are
/// built: the Panda's 18 files take half the time on two cores.
struct Meshes(HashMap<MeshKey, Result<Arc<Vec<Shape>>, crate::geometry::GeometryError>>);

type MeshKey = (PathBuf, MeshMode, [u64; 3]);

impl Meshes {
    fn read(
        robot: &xml::Robot,
        modes: &[MeshMode],
        base_dir: Option<&Path>,
        options: &UrdfOptions,
    ) -> Meshes {
        use rayon::prelude::*;
        let mut wanted: Vec<(PathBuf, MeshMode, [f64; 3])> = Vec::new();
        for (l, &mode) in robot.links.iter().zip(modes) {
            let parts = l
                .collision
                .iter()
                .map(|p| (p, mode))
                .chain(l.visual.iter().map(|p| (p, MeshMode::Triangles)));
            for (p, m) in parts {
                if let xml::Geometry::Mesh { filename, scale } = &p.geometry {
                    // Unresolved files are reported where the part is built.
                    if let Ok(path) = resolve_mesh(filename, &l.name, base_dir, options) {
                        if !wanted
                            .iter()
                            .any(|(q, n, s)| *q == path && *n == m && s == scale)
                        {
                            wanted.push((path, m, *scale));
                        }
                    }
                }
            }
        }
        Meshes(
            wanted
                .into_par_iter()
                .map(|(path, mode, scale)| {
                    let shapes = cached_mesh(&path, mode, scale, options.cache);
                    ((path, mode, scale.map(f64::to_bits)), shapes)
                })
                .collect(),
        )
    }

    /// The shapes of one `<visual>` or `<collision>` of link `link`.
    fn shapes_of(
        &self,
        part: &xml::Part,
        mode: MeshMode,
        (link, base_dir, options): (&str, Option<&Path>, &UrdfOptions),
    ) -> Result<Vec<Shape>, RobotError> {
        let geo = |source| RobotError::Geometry {
            link: link.to_string(),
            source,
        };
        let local = part.origin;
        let primitive = match &part.geometry {
            xml::Geometry::Box(size) => Geometry::Box { size: *size },
            xml::Geometry::Cylinder { radius, length } => Geometry::Cylinder {
                radius: *radius,
                height: *length,
            },
            xml::Geometry::Capsule { radius, length } => Geometry::Capsule {
                radius: *radius,
                length: *length,
            },
            xml::Geometry::Sphere(radius) => Geometry::Sphere { radius: *radius },
            xml::Geometry::Mesh { filename, scale } => {
                let path = resolve_mesh(filename, link, base_dir, options)?;
                let key = (path, mode, scale.map(f64::to_bits));
                let shapes = match self.0.get(&key) {
                    Some(read) => read.clone(),
                    None => cached_mesh(&key.0, mode, *scale, options.cache),
                };
                return shapes
                    .map(|shapes| shapes.iter().map(|s| s.placed(local)).collect())
                    .map_err(geo);
            }
        };
        Ok(vec![Shape::at(primitive, local).map_err(geo)?])
    }
}

#[cfg(test)]
mod test {
    use super::*;

    const ARM: &str = r#"<robot name="arm">
      <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
      <link name="upper">
        <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
        <collision><origin xyz="0.25 0 0"/><geometry><cylinder radius="0.03" length="0.5"/></geometry></collision>
      </link>
      <link name="tool"/>
      <joint name="shoulder" type="revolute">
        <parent link="base"/><child link="upper"/>
        <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
      </joint>
      <joint name="wrist" type="fixed">
        <parent link="upper"/><child link="tool"/><origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>
      </joint>
    </robot>"#;

    #[test]
    fn reads_a_small_arm() {
        let m = parse_urdf(ARM, None, "arm", &UrdfOptions::default()).unwrap();
        assert_eq!(m.links().len(), 3);
        assert!(m.warnings().is_empty(), "{:?}", m.warnings());
        let k = m.joint("shoulder").unwrap();
        let mut s = m.zero_state();
        s[k] = std::f64::consts::FRAC_PI_2;
        let p = m.link_poses(&s);
        let tool = m.link("tool").unwrap();
        let [x, y, z] = p[tool].xyz();
        assert!((x).abs() < 1e-12 && (y - 0.5).abs() < 1e-12 && (z - 0.1).abs() < 1e-12);
        assert!((p[tool].yaw() - std::f64::consts::PI).abs() < 1e-9);
        assert_eq!(
            m.links()[m.link("upper").unwrap()].inertial.unwrap().mass,
            1.0
        );
    }

    #[test]
    fn tolerated_oddities_are_warnings() {
        let o = UrdfOptions::default();
        let m = parse_urdf(&ARM.replace("value=\"1\"", "value=\"0\""), None, "x", &o).unwrap();
        assert_eq!(m.links()[m.link("upper").unwrap()].inertial, None);
        assert_eq!(
            m.warnings(),
            ["links with mass 0, massless frames (as in KDL): `upper` (line 4)"]
        );
        let m = parse_urdf(&ARM.replace("ixx=\"0.01\"", "ixx=\"-1\""), None, "x", &o).unwrap();
        let i = m.links()[m.link("upper").unwrap()].inertial.unwrap();
        // A 0.5 m cylinder of 1 kg along z, 0.25 m out along x: across its axis m (3 r² +
        // L²) / 12 about its centre, plus m d² about y (the parallel axis); m r² / 2 along it
        // plus m d².
        let across = (3.0 * 0.0009 + 0.25) / 12.0;
        assert!((i.inertia[0] - across).abs() < 1e-4, "{:?}", i.inertia);
        assert!(
            (i.inertia[3] - (across + 0.0625)).abs() < 1e-4,
            "{:?}",
            i.inertia
        );
        assert!(
            (i.inertia[5] - (0.0009 / 2.0 + 0.0625)).abs() < 1e-4,
            "{:?}",
            i.inertia
        );
        assert!(m.warnings()[0].starts_with("inertias that are not positive"));
        let m = parse_urdf(
            &ARM.replace("lower=\"-1.5\" upper=\"1.5\"", "lower=\"1\" upper=\"-1\""),
            None,
            "x",
            &o,
        )
        .unwrap();
        assert_eq!(m.joints()[m.joint("shoulder").unwrap()].limits, None);
    }

    #[test]
    fn bad_urdfs_are_clear_errors_with_their_line() {
        let o = UrdfOptions::default();
        let e = parse_urdf("<robot><link name=", None, "x.urdf", &o).unwrap_err();
        assert!(e.to_string().contains("not well-formed XML"), "{e}");
        let e = parse_urdf(
            &ARM.replace("<cylinder radius=\"0.03\" length=\"0.5\"/>", ""),
            None,
            "x",
            &o,
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .contains("line 5: link `upper`: <collision> has no geometry"),
            "{e}"
        );
        let two_roots = ARM.replace(
            "<link name=\"tool\"/>",
            "<link name=\"tool\"/><link name=\"stray\"/>",
        );
        let e = parse_urdf(&two_roots, None, "x", &o).unwrap_err();
        assert!(
            e.to_string()
                .contains("2 roots (base, stray, at lines 2, 7)"),
            "{e}"
        );
        let e = parse_urdf(
            &ARM.replace("<child link=\"tool\"/>", "<child link=\"tol\"/>"),
            None,
            "x",
            &o,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains(
                "line 13: joint `wrist` names link `tol`, which does not exist; did you mean tool?"
            ),
            "{e}"
        );
        let cycle = ARM.replace("<parent link=\"base\"/>", "<parent link=\"tool\"/>");
        let e = parse_urdf(&cycle, None, "x", &o).unwrap_err();
        assert!(
            e.to_string().contains("roots") || e.to_string().contains("loop"),
            "{e}"
        );
        let missing = ARM.replace(
            "<box size=\"0.2 0.2 0.1\"/>",
            "<mesh filename=\"package://nowhere/base.stl\"/>",
        );
        let e = parse_urdf(&missing, None, "x", &o).unwrap_err();
        assert!(
            e.to_string()
                .contains("mesh `package://nowhere/base.stl` of link `base` not found"),
            "{e}"
        );
    }

    #[test]
    fn a_loop_without_a_root_is_named() {
        let text = r#"<robot name="r"><link name="a"/><link name="b"/>
          <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
          <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#;
        let e = parse_urdf(text, None, "x", &UrdfOptions::default()).unwrap_err();
        assert!(e.to_string().contains("loop through link"), "{e}");
    }

    #[test]
    fn a_missing_visual_mesh_is_a_warning() {
        let text = ARM.replace(
            "<link name=\"tool\"/>",
            "<link name=\"tool\"><visual><geometry><mesh filename=\"gone.stl\"/></geometry></visual></link>",
        );
        let m = parse_urdf(&text, None, "x", &UrdfOptions::default()).unwrap();
        assert!(m.links()[m.link("tool").unwrap()].visual.is_empty());
        assert_eq!(
            m.warnings(),
            ["visual meshes not found (those parts are not drawn): `gone.stl` of link `tool` (line 7)"]
        );
    }
}
