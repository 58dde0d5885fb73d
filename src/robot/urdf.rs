//! Reading URDF files into [`Model`]s.
//!
//! **Meshes.** `package://pkg/rel` is looked up as `dir/pkg/rel` in each directory of the
//! package path (in order: [`UrdfOptions::package_path`], then `$SPATULA_PACKAGE_PATH`,
//! then `$ROS_PACKAGE_PATH`, both colon-separated), then in every folder above the URDF's
//! own (so a URDF inside a package tree finds its siblings with no set-up). A relative
//! path is relative to the URDF's folder; `file://` is absolute. A missing mesh is an error
//! that names the file and every place tried.
//!
//! **Collision meshes** of links that can move (a movable joint lies between them and the
//! root: arms, drawers) become one convex hull per part of the mesh file (an OBJ file's `o`
//! objects), solid and fast for contact; links fixed to the root (counters, walls, the
//! robot base) keep their exact triangles. [`CollisionMode`] overrides this. Visual meshes
//! are kept as triangles for rendering.
//!
//! **Checks** beyond urdf-rs: well-formed XML (line and column in the message), every
//! `<visual>`/`<collision>` has a geometry, every `<inertial>` has a positive mass and
//! positive principal inertias, the joints form a tree.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use super::error::RobotError;
use super::model::{Inertial, Joint, JointKind, Limits, Link, Mimic, Model, Visual};
use crate::geometry::{mesh_shapes, Geometry, MeshMode, Pose, Shape};

/// How collision meshes become shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CollisionMode {
    /// Convex hulls for links that can move, triangles for links fixed to the root.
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
}

impl Default for UrdfOptions {
    fn default() -> Self {
        UrdfOptions {
            package_path: Vec::new(),
            collision: CollisionMode::Auto,
            cache: true,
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
    let text = std::fs::read_to_string(&canonical).map_err(io)?;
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
    let (cleaned, notes) = precheck(text, source_name)?;
    let text = cleaned.as_str();
    // urdf-rs can panic on input it does not expect; that is a format error, not a crash.
    let robot = crate::panics::catch(|| urdf_rs::read_from_string(text))
        .map_err(|p| {
            format(format!(
                "the URDF reader failed on this text: {}",
                crate::panics::text(&p)
            ))
        })?
        .map_err(|e| format(e.to_string()))?;

    let index: HashMap<&str, usize> = robot
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.as_str(), i))
        .collect();
    let link_of = |name: &str, joint: &str| {
        index
            .get(name)
            .copied()
            .ok_or_else(|| RobotError::Structure {
                source_name: source_name.to_string(),
                reason: format!("joint `{joint}` names link `{name}`, which does not exist"),
            })
    };
    let joint_names: HashMap<&str, usize> = robot
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| (j.name.as_str(), k))
        .collect();

    let mut joints = Vec::with_capacity(robot.joints.len());
    for j in &robot.joints {
        let kind = match j.joint_type {
            urdf_rs::JointType::Fixed => JointKind::Fixed,
            urdf_rs::JointType::Revolute => JointKind::Revolute,
            urdf_rs::JointType::Continuous => JointKind::Continuous,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            _ => JointKind::Unsupported,
        };
        let axis = j.axis.xyz.0;
        let norm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        if kind.is_movable() && !(norm.is_finite() && norm > 1e-9) {
            return Err(format(format!(
                "joint `{}` has axis {:?}; a moving joint needs a non-zero axis",
                j.name, axis
            )));
        }
        let axis = if norm > 1e-9 {
            [axis[0] / norm, axis[1] / norm, axis[2] / norm]
        } else {
            [1.0, 0.0, 0.0]
        };
        let limits = match kind {
            JointKind::Revolute | JointKind::Prismatic => {
                let (lower, upper) = (j.limit.lower, j.limit.upper);
                if !(lower.is_finite() && upper.is_finite() && lower <= upper) {
                    return Err(format(format!(
                        "joint `{}` has limits [{lower}, {upper}]; lower must not exceed upper",
                        j.name
                    )));
                }
                Some(Limits { lower, upper })
            }
            _ => None,
        };
        let mimic = match &j.mimic {
            Some(m) => Some(Mimic {
                joint: *joint_names.get(m.joint.as_str()).ok_or_else(|| {
                    format(format!(
                        "joint `{}` mimics `{}`, which does not exist",
                        j.name, m.joint
                    ))
                })?,
                multiplier: m.multiplier.unwrap_or(1.0),
                offset: m.offset.unwrap_or(0.0),
            }),
            None => None,
        };
        joints.push(Joint {
            name: j.name.clone(),
            kind,
            parent: link_of(&j.parent.link, &j.name)?,
            child: link_of(&j.child.link, &j.name)?,
            origin: urdf_pose(&j.origin).map_err(|e| format(format!("joint `{}`: {e}", j.name)))?,
            axis,
            limits,
            mimic,
        });
    }

    // Which links can move: a movable joint on their path to the root.
    let mut parent_joint: HashMap<usize, usize> = HashMap::new();
    for (k, j) in joints.iter().enumerate() {
        parent_joint.insert(j.child, k);
    }
    let moves = |mut link: usize| {
        let mut seen = HashSet::new();
        while let Some(&k) = parent_joint.get(&link) {
            if !seen.insert(k) {
                return false;
            }
            if joints[k].kind.is_movable() {
                return true;
            }
            link = joints[k].parent;
        }
        false
    };

    let base_dir = file.and_then(|f| f.parent()).map(Path::to_path_buf);
    let mut links = Vec::with_capacity(robot.links.len());
    for (i, l) in robot.links.iter().enumerate() {
        let mode = match options.collision {
            CollisionMode::Convex => MeshMode::Convex,
            CollisionMode::Triangles => MeshMode::Triangles,
            CollisionMode::Auto if moves(i) => MeshMode::Convex,
            CollisionMode::Auto => MeshMode::Triangles,
        };
        let mut collision = Vec::new();
        for c in &l.collision {
            collision.extend(shapes_of(
                &c.geometry,
                &c.origin,
                mode,
                &l.name,
                base_dir.as_deref(),
                options,
            )?);
        }
        let mut visual = Vec::new();
        for v in &l.visual {
            let rgba = v
                .material
                .as_ref()
                .and_then(|m| m.color.as_ref())
                .map(|c| c.rgba.0)
                .or_else(|| {
                    let name = v.material.as_ref()?.name.as_str();
                    robot
                        .materials
                        .iter()
                        .find(|m| m.name == name)
                        .and_then(|m| m.color.as_ref())
                        .map(|c| c.rgba.0)
                });
            for shape in shapes_of(
                &v.geometry,
                &v.origin,
                MeshMode::Triangles,
                &l.name,
                base_dir.as_deref(),
                options,
            )? {
                visual.push(Visual { shape, rgba });
            }
        }
        let inertial = (l.inertial.mass.value > 0.0).then(|| Inertial {
            mass: l.inertial.mass.value,
            origin: urdf_pose(&l.inertial.origin).unwrap_or_default(),
            inertia: {
                let t = &l.inertial.inertia;
                [t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz]
            },
        });
        links.push(Link {
            name: l.name.clone(),
            parent_joint: None,
            collision,
            visual,
            inertial,
        });
    }
    let mut model = Model::new(
        &robot.name,
        links,
        joints,
        file.map(Path::to_path_buf),
        source_name,
    )?;
    model.set_notes(notes);
    Ok(model)
}

fn urdf_pose(p: &urdf_rs::Pose) -> Result<Pose, String> {
    let [x, y, z] = p.xyz.0;
    let [roll, pitch, yaw] = p.rpy.0;
    if ![x, y, z, roll, pitch, yaw].iter().all(|v| v.is_finite()) {
        return Err(format!(
            "origin xyz {:?} rpy {:?} is not finite",
            p.xyz.0, p.rpy.0
        ));
    }
    let far = crate::geometry::MAX_COORDINATE;
    if [x, y, z].iter().any(|v| v.abs() > far) {
        return Err(format!(
            "origin xyz {:?} lies more than {far} m away; is the file in another unit?",
            p.xyz.0
        ));
    }
    Ok(Pose::from_isometry(nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(x, y, z),
        nalgebra::UnitQuaternion::from_euler_angles(roll, pitch, yaw),
    )))
}

fn shapes_of(
    geometry: &urdf_rs::Geometry,
    origin: &urdf_rs::Pose,
    mode: MeshMode,
    link: &str,
    base_dir: Option<&Path>,
    options: &UrdfOptions,
) -> Result<Vec<Shape>, RobotError> {
    let geo = |source| RobotError::Geometry {
        link: link.to_string(),
        source,
    };
    let local =
        urdf_pose(origin).map_err(|reason| geo(crate::geometry::GeometryError::BadPose(reason)))?;
    let primitive = match geometry {
        urdf_rs::Geometry::Box { size } => Geometry::Box { size: size.0 },
        urdf_rs::Geometry::Cylinder { radius, length } => Geometry::Cylinder {
            radius: *radius,
            height: *length,
        },
        urdf_rs::Geometry::Capsule { radius, length } => Geometry::Capsule {
            radius: *radius,
            length: *length,
        },
        urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere { radius: *radius },
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let path = resolve_mesh(filename, link, base_dir, options)?;
            let scale = scale.as_ref().map(|s| s.0).unwrap_or([1.0; 3]);
            return cached_mesh(&path, mode, scale, options.cache)
                .map(|shapes| shapes.iter().map(|s| s.placed(local)).collect())
                .map_err(geo);
        }
    };
    Ok(vec![Shape::at(primitive, local).map_err(geo)?])
}

type MeshCache = Mutex<HashMap<(PathBuf, MeshMode, [u64; 3]), Arc<Vec<Shape>>>>;

/// Mesh shapes, read once per file, mode and scale for the whole process.
fn cached_mesh(
    path: &Path,
    mode: MeshMode,
    scale: [f64; 3],
    use_cache: bool,
) -> Result<Arc<Vec<Shape>>, crate::geometry::GeometryError> {
    if !use_cache {
        return Ok(Arc::new(mesh_shapes(path, mode, scale)?));
    }
    static CACHE: OnceLock<MeshCache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = (path.to_path_buf(), mode, scale.map(f64::to_bits));
    if let Some(s) = cache.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
        return Ok(s.clone());
    }
    let shapes = Arc::new(mesh_shapes(path, mode, scale)?);
    cache
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(key, shapes.clone());
    Ok(shapes)
}

/// Where a mesh named in a URDF lives; see the module docs for the search order.
pub fn resolve_mesh(
    filename: &str,
    link: &str,
    base_dir: Option<&Path>,
    options: &UrdfOptions,
) -> Result<PathBuf, RobotError> {
    let mut tried = Vec::new();
    let found = |p: PathBuf, tried: &mut Vec<String>| {
        if p.is_file() {
            Some(p)
        } else {
            tried.push(p.display().to_string());
            None
        }
    };
    if let Some(rest) = filename.strip_prefix("package://") {
        let mut dirs: Vec<PathBuf> = options.package_path.clone();
        dirs.extend(environment_package_path());
        if let Some(mut d) = base_dir.map(Path::to_path_buf) {
            loop {
                dirs.push(d.clone());
                if !d.pop() {
                    break;
                }
            }
        }
        for d in dirs {
            if let Some(p) = found(d.join(rest), &mut tried) {
                return Ok(p);
            }
        }
    } else if let Some(abs) = filename.strip_prefix("file://") {
        if let Some(p) = found(PathBuf::from(abs), &mut tried) {
            return Ok(p);
        }
    } else {
        let p = match base_dir {
            Some(d) => d.join(filename),
            None => PathBuf::from(filename),
        };
        if let Some(p) = found(p, &mut tried) {
            return Ok(p);
        }
    }
    Err(RobotError::MissingMesh {
        filename: filename.to_string(),
        link: link.to_string(),
        searched: tried,
    })
}

/// Elements a joint may hold once; URDFs in the wild sometimes repeat one (the IAI
/// kitchen has a drawer joint with two `<limit>`s). ROS's parser reads the first, and so do
/// we, with a note.
const SINGLE_IN_JOINT: &[&str] = &[
    "origin",
    "parent",
    "child",
    "axis",
    "limit",
    "calibration",
    "dynamics",
    "mimic",
    "safety_controller",
];

/// Checks urdf-rs does not make: XML well-formed, geometry present, inertials physical.
/// Returns the text with repeated single elements removed, and notes on what was removed.
fn precheck(text: &str, source_name: &str) -> Result<(String, Vec<String>), RobotError> {
    let doc = roxmltree::Document::parse(text).map_err(|e| RobotError::Format {
        source_name: source_name.to_string(),
        reason: format!("not well-formed XML: {e}"),
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(RobotError::Format {
            source_name: source_name.to_string(),
            reason: format!(
                "the root element is <{}>; a URDF's root is <robot>",
                root.tag_name().name()
            ),
        });
    }
    let line = |n: roxmltree::Node| doc.text_pos_at(n.range().start).row;
    for link in root.children().filter(|n| n.has_tag_name("link")) {
        let name = link.attribute("name").unwrap_or("?");
        for part in link
            .children()
            .filter(|n| n.has_tag_name("visual") || n.has_tag_name("collision"))
        {
            let has_geometry = part
                .children()
                .find(|n| n.has_tag_name("geometry"))
                .is_some_and(|g| g.children().any(|c| c.is_element()));
            if !has_geometry {
                return Err(RobotError::Geometry {
                    link: name.to_string(),
                    source: crate::geometry::GeometryError::BadShape(format!(
                        "<{}> at line {} has no geometry; give <box>, <cylinder>, <sphere> or <mesh> inside <geometry>",
                        part.tag_name().name(),
                        line(part)
                    )),
                });
            }
        }
        if let Some(inertial) = link.children().find(|n| n.has_tag_name("inertial")) {
            let bad = |reason: String| RobotError::BadInertial {
                link: name.to_string(),
                reason: format!("{reason} (line {})", line(inertial)),
            };
            let value = |tag: &str, attr: &str| -> Option<f64> {
                inertial
                    .children()
                    .find(|n| n.has_tag_name(tag))?
                    .attribute(attr)?
                    .trim()
                    .parse()
                    .ok()
            };
            match value("mass", "value") {
                Some(m) if m.is_finite() && m > 0.0 => {}
                Some(m) => {
                    return Err(bad(format!(
                        "mass {m}; an inertial needs a positive mass in kilograms"
                    )))
                }
                None => return Err(bad("the inertial has no <mass value=...>".into())),
            }
            for attr in ["ixx", "iyy", "izz"] {
                match value("inertia", attr) {
                    Some(v) if v.is_finite() && v > 0.0 => {}
                    Some(v) => {
                        return Err(bad(format!(
                            "inertia {attr} = {v}; principal inertias must be positive (kg m^2)"
                        )))
                    }
                    None => {
                        return Err(bad(format!("the inertia has no {attr}")));
                    }
                }
            }
        }
    }
    let mut cuts: Vec<std::ops::Range<usize>> = Vec::new();
    let mut notes = Vec::new();
    for joint in root.children().filter(|n| n.has_tag_name("joint")) {
        let name = joint.attribute("name").unwrap_or("?");
        let mut seen = HashSet::new();
        for child in joint.children().filter(|n| n.is_element()) {
            let tag = child.tag_name().name();
            if SINGLE_IN_JOINT.contains(&tag) && !seen.insert(tag) {
                notes.push(format!(
                    "joint `{name}`: a second <{tag}> at line {} is ignored (the first one counts, as in ROS)",
                    line(child)
                ));
                cuts.push(child.range());
            }
        }
    }
    let mut cleaned = String::with_capacity(text.len());
    let mut at = 0;
    for r in cuts {
        cleaned.push_str(&text[at..r.start]);
        at = r.end;
    }
    cleaned.push_str(&text[at..]);
    Ok((cleaned, notes))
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
    fn bad_urdfs_are_clear_errors() {
        let o = UrdfOptions::default();
        let e = parse_urdf("<robot><link name=", None, "x.urdf", &o).unwrap_err();
        assert!(e.to_string().contains("not well-formed XML"), "{e}");
        let e = parse_urdf(&ARM.replace("value=\"1\"", "value=\"0\""), None, "x", &o).unwrap_err();
        assert!(e.to_string().contains("link `upper`: mass 0"), "{e}");
        let e = parse_urdf(&ARM.replace("ixx=\"0.01\"", "ixx=\"-1\""), None, "x", &o).unwrap_err();
        assert!(e.to_string().contains("ixx = -1"), "{e}");
        let e = parse_urdf(
            &ARM.replace("<cylinder radius=\"0.03\" length=\"0.5\"/>", ""),
            None,
            "x",
            &o,
        )
        .unwrap_err();
        assert!(e.to_string().contains("has no geometry"), "{e}");
        let two_roots = ARM.replace(
            "<link name=\"tool\"/>",
            "<link name=\"tool\"/><link name=\"stray\"/>",
        );
        let e = parse_urdf(&two_roots, None, "x", &o).unwrap_err();
        assert!(e.to_string().contains("2 roots (base, stray)"), "{e}");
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
}
