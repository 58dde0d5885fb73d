//! Reading URDF XML into plain descriptions of links and joints, tolerating what ROS
//! (urdfdom) and PyBullet users rely on and noting each repair as a warning.
//!
//! What is read: `<link>` (`<inertial>`, `<visual>`, `<collision>`, PyBullet's `<contact>`
//! friction), `<joint>`, top-level `<material>`. What is repaired, with a warning:
//!
//! - an XML declaration after a comment or blank lines (ignored), a namespace prefix used but
//!   never declared (declared for it), xacro's `$(optenv NAME default)` (its value);
//! - numbers with extra whitespace (silently), vectors with more numbers than needed (the
//!   first ones count), a one-number mesh scale (uniform);
//! - `<limit>` without `velocity` or `effort` (0, unused by spatula), without `lower` or
//!   `upper` (0, as in urdfdom), `lower > upper` or no `<limit>` on a revolute or prismatic
//!   joint (unlimited, as in PyBullet);
//! - a repeated single element of a joint (the first counts, as in urdfdom);
//! - zero-size primitives (dropped), `<plane>` (a slab under the plane);
//! - floating, planar and spherical joints (held at their origin);
//! - elements spatula does not know (ignored; `<gazebo>`, `<transmission>`,
//!   `<ros2_control>`, `<sensor>` and the like silently).
//!
//! What stays an error, with its line: XML that is not well-formed, a root that is not
//! `<robot>`, a number that is not one, a joint without a name, type, parent or child, a
//! collision without geometry, a negative or non-finite mass, unknown joint types.

use std::collections::{BTreeMap, HashMap, HashSet};

mod geometry;
mod prepare;
#[cfg(test)]
mod tests;
mod values;

use roxmltree::{Document, Node};

use super::super::model::{JointKind, Limits};
use crate::geometry::Pose;

/// A URDF's content, before meshes are read and the tree is built.
#[derive(Debug)]
pub struct Robot {
    pub name: String,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
}

#[derive(Debug)]
pub struct Link {
    pub name: String,
    pub line: u32,
    pub inertial: Option<Inertial>,
    pub visual: Vec<Part>,
    pub collision: Vec<Part>,
    /// PyBullet's `<contact><lateral_friction value=.../></contact>`.
    pub friction: Option<f64>,
}

#[derive(Debug)]
pub struct Inertial {
    pub line: u32,
    /// Kilograms, >= 0.
    pub mass: f64,
    pub origin: Pose,
    /// `[ixx, ixy, ixz, iyy, iyz, izz]`, kg m².
    pub inertia: [f64; 6],
}

#[derive(Debug)]
pub struct Part {
    pub line: u32,
    pub origin: Pose,
    pub geometry: Geometry,
    pub rgba: Option<[f64; 4]>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    Box([f64; 3]),
    Cylinder { radius: f64, length: f64 },
    Capsule { radius: f64, length: f64 },
    Sphere(f64),
    Mesh { filename: String, scale: [f64; 3] },
}

#[derive(Debug)]
pub struct Joint {
    pub name: String,
    pub line: u32,
    pub kind: JointKind,
    pub parent: String,
    pub child: String,
    pub origin: Pose,
    pub axis: [f64; 3],
    pub limits: Option<Limits>,
    /// (master joint, multiplier, offset).
    pub mimic: Option<(String, f64, f64)>,
}

/// Side of the square slab that stands for a `<plane>`, metres (PyBullet's planes are
/// infinite; a kitchen is a few metres across).
const PLANE_SIZE: f64 = 200.0;
/// Thickness of that slab, metres: its top is the plane.
const PLANE_THICKNESS: f64 = 1.0;

/// Elements that may appear in a URDF and mean nothing to spatula: ignored without a word.
const QUIET: &[&str] = &[
    "gazebo",
    "transmission",
    "ros2_control",
    "sensor",
    "plugin",
    "klampt",
    "drake",
];

/// The shapes a `<geometry>` may hold (`capsule` and `plane` are PyBullet's).
const GEOMETRIES: &[&str] = &["box", "cylinder", "sphere", "capsule", "mesh", "plane"];

/// Elements a joint may hold once; ROS's parser reads the first.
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

/// Warnings gathered while reading, some grouped into one line per kind.
#[derive(Default)]
pub struct Warnings {
    lines: Vec<String>,
    groups: BTreeMap<&'static str, Vec<String>>,
}

impl Warnings {
    pub fn push(&mut self, text: String) {
        if !self.lines.contains(&text) {
            self.lines.push(text);
        }
    }

    /// Adds `item` to the group headed `head` (one warning lists them all).
    pub fn group(&mut self, head: &'static str, item: String) {
        self.groups.entry(head).or_default().push(item);
    }

    /// One string per warning, the grouped ones last.
    pub fn finish(mut self) -> Vec<String> {
        for (head, items) in std::mem::take(&mut self.groups) {
            self.lines.push(format!("{head}: {}", items.join(", ")));
        }
        self.lines
    }
}

type Fail = String;

/// Reads URDF text. Errors are messages with the line where known; the caller adds the
/// file's name. `environment`: whether `$(optenv NAME default)` may read the variable (not
/// in a sandboxed session: it takes its default).
pub fn read(text: &str, warnings: &mut Warnings, environment: bool) -> Result<Robot, Fail> {
    let text = prepare::prepare(text, warnings)?;
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = match Document::parse_with_options(&text, options) {
        Ok(d) => d,
        Err(e) => return Err(format!("not well-formed XML: {e}")),
    };
    Reader {
        doc: &doc,
        environment,
    }
    .robot(warnings)
}

struct Reader<'a, 'input> {
    doc: &'a Document<'input>,
    environment: bool,
}

impl<'a, 'input> Reader<'a, 'input> {
    fn line(&self, n: Node) -> u32 {
        self.doc.text_pos_at(n.range().start).row
    }

    /// The URDF elements among `n`'s children (those in the root's namespace), by name.
    fn children(
        &self,
        n: Node<'a, 'input>,
        name: &'a str,
    ) -> impl Iterator<Item = Node<'a, 'input>> + 'a {
        let ns = self.doc.root_element().tag_name().namespace();
        n.children().filter(move |c| {
            c.is_element() && c.tag_name().namespace() == ns && c.tag_name().name() == name
        })
    }

    fn child(&self, n: Node<'a, 'input>, name: &'a str) -> Option<Node<'a, 'input>> {
        self.children(n, name).next()
    }

    fn robot(&self, warnings: &mut Warnings) -> Result<Robot, Fail> {
        let root = self.doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(format!(
                "line {}: the root element is <{}>; a URDF's root is <robot>",
                self.line(root),
                root.tag_name().name()
            ));
        }
        let ns = root.tag_name().namespace();
        let mut materials = self.materials(root, warnings)?;
        let mut links = Vec::new();
        let mut joints = Vec::new();
        let mut unknown = Vec::new();
        for n in root.children().filter(|n| n.is_element()) {
            let tag = n.tag_name();
            if tag.namespace() != ns {
                continue;
            }
            match tag.name() {
                "link" => links.push(self.link(n, &mut materials, warnings)?),
                "joint" => joints.push(self.joint(n, warnings)?),
                "material" => {}
                t if QUIET.contains(&t) => {}
                t => unknown.push(format!("<{t}> (line {})", self.line(n))),
            }
        }
        if !unknown.is_empty() {
            warnings.push(format!(
                "ignored elements spatula does not know: {}",
                unknown.join(", ")
            ));
        }
        Ok(Robot {
            name: root.attribute("name").unwrap_or("robot").to_string(),
            links,
            joints,
        })
    }

    fn materials(
        &self,
        root: Node<'a, 'input>,
        warnings: &mut Warnings,
    ) -> Result<HashMap<String, [f64; 4]>, Fail> {
        let mut out = HashMap::new();
        for m in self.children(root, "material") {
            if let (Some(name), Some(c)) = (m.attribute("name"), self.color(m, warnings)?) {
                out.entry(name.to_string()).or_insert(c);
            }
        }
        Ok(out)
    }

    fn color(
        &self,
        material: Node<'a, 'input>,
        warnings: &mut Warnings,
    ) -> Result<Option<[f64; 4]>, Fail> {
        match self.child(material, "color") {
            Some(c) => Ok(self.vector::<4>(c, "rgba", warnings)?),
            None => Ok(None),
        }
    }

    fn link(
        &self,
        n: Node<'a, 'input>,
        materials: &mut HashMap<String, [f64; 4]>,
        warnings: &mut Warnings,
    ) -> Result<Link, Fail> {
        let line = self.line(n);
        let name = n
            .attribute("name")
            .ok_or_else(|| format!("line {line}: a <link> without a name"))?
            .to_string();
        let inertial = match self.child(n, "inertial") {
            Some(i) => self.inertial(i, &name, warnings)?,
            None => None,
        };
        let mut visual = Vec::new();
        for v in self.children(n, "visual") {
            // A material defined inline may be used by name in later links (urdfdom reads
            // them in document order).
            let rgba = match self.child(v, "material") {
                Some(m) => match self.color(m, warnings)? {
                    Some(c) => {
                        if let Some(name) = m.attribute("name") {
                            materials.entry(name.to_string()).or_insert(c);
                        }
                        Some(c)
                    }
                    None => m.attribute("name").and_then(|k| materials.get(k)).copied(),
                },
                None => None,
            };
            match self.part(v, &name, warnings)? {
                Some(mut p) => {
                    p.rgba = rgba;
                    visual.push(p);
                }
                None => continue,
            }
        }
        let mut collision = Vec::new();
        for c in self.children(n, "collision") {
            if let Some(p) = self.part(c, &name, warnings)? {
                collision.push(p);
            }
        }
        let friction = match self
            .child(n, "contact")
            .and_then(|c| self.child(c, "lateral_friction"))
        {
            Some(f) => {
                let v = self.number(f, "value", warnings)?;
                match v {
                    Some(v) if v >= 0.0 => Some(v),
                    Some(v) => {
                        return Err(format!(
                            "line {}: link `{name}`: lateral friction {v}; a friction coefficient is >= 0",
                            self.line(f)
                        ))
                    }
                    None => None,
                }
            }
            None => None,
        };
        Ok(Link {
            name,
            line,
            inertial,
            visual,
            collision,
            friction,
        })
    }

    fn inertial(
        &self,
        n: Node<'a, 'input>,
        link: &str,
        warnings: &mut Warnings,
    ) -> Result<Option<Inertial>, Fail> {
        let line = self.line(n);
        let mass = match self.child(n, "mass") {
            Some(m) => self.number(m, "value", warnings)?,
            None => None,
        };
        let mass = match mass {
            Some(m) if m < 0.0 => {
                return Err(format!(
                    "line {line}: link `{link}`: mass {m}; a mass is a number of kilograms >= 0"
                ))
            }
            Some(m) => m,
            None => {
                warnings.push(format!(
                    "line {line}: link `{link}`: the inertial has no <mass value=...>; a massless frame"
                ));
                0.0
            }
        };
        let mut inertia = [0.0; 6];
        if let Some(i) = self.child(n, "inertia") {
            for (k, attr) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
                .iter()
                .enumerate()
            {
                inertia[k] = self.number(i, attr, warnings)?.unwrap_or(0.0);
            }
        }
        Ok(Some(Inertial {
            line,
            mass,
            origin: self.origin(n, warnings)?,
            inertia,
        }))
    }

    fn joint(&self, n: Node<'a, 'input>, warnings: &mut Warnings) -> Result<Joint, Fail> {
        let line = self.line(n);
        let name = n
            .attribute("name")
            .ok_or_else(|| format!("line {line}: a <joint> without a name"))?
            .to_string();
        let mut seen = HashSet::new();
        for c in n.children().filter(|c| c.is_element()) {
            let tag = c.tag_name().name();
            if SINGLE_IN_JOINT.contains(&tag) && !seen.insert(tag) {
                warnings.push(format!(
                    "line {}: joint `{name}`: a second <{tag}> is ignored (the first one counts, as in ROS)",
                    self.line(c)
                ));
            }
        }
        let kind_name = n
            .attribute("type")
            .ok_or_else(|| format!("line {line}: joint `{name}` has no type"))?;
        let kind = match kind_name {
            "fixed" => JointKind::Fixed,
            "revolute" => JointKind::Revolute,
            "continuous" => JointKind::Continuous,
            "prismatic" => JointKind::Prismatic,
            "floating" | "planar" | "spherical" => {
                warnings.group(
                    "joints spatula holds at their origin (floating, planar and spherical joints have no single value)",
                    format!("`{name}` ({kind_name}, line {line})"),
                );
                JointKind::Unsupported
            }
            other => {
                return Err(format!(
                    "line {line}: joint `{name}` has type `{other}`; known: fixed, revolute, continuous, prismatic, floating, planar, spherical"
                ))
            }
        };
        let link_of = |tag: &str| -> Result<String, Fail> {
            self.child(n, if tag == "parent" { "parent" } else { "child" })
                .and_then(|p| p.attribute("link"))
                .map(str::to_string)
                .ok_or_else(|| format!("line {line}: joint `{name}` has no <{tag} link=\"...\"/>"))
        };
        let parent = link_of("parent")?;
        let child = link_of("child")?;
        let axis = match self.child(n, "axis") {
            Some(a) => self
                .vector::<3>(a, "xyz", warnings)?
                .unwrap_or([1.0, 0.0, 0.0]),
            None => [1.0, 0.0, 0.0],
        };
        let norm = axis.iter().map(|v| v * v).sum::<f64>().sqrt();
        if kind.is_movable() && !(norm.is_finite() && norm > 1e-9) {
            return Err(format!(
                "line {line}: joint `{name}` has axis {axis:?}; a moving joint needs a non-zero axis"
            ));
        }
        let axis = if norm > 1e-9 {
            axis.map(|v| v / norm)
        } else {
            [1.0, 0.0, 0.0]
        };
        let limits = match kind {
            JointKind::Revolute | JointKind::Prismatic => self.limits(n, &name, line, warnings)?,
            _ => None,
        };
        let mimic = match self.child(n, "mimic") {
            Some(m) => Some((
                m.attribute("joint")
                    .ok_or_else(|| {
                        format!(
                            "line {}: joint `{name}`: <mimic> needs joint=\"...\"",
                            self.line(m)
                        )
                    })?
                    .to_string(),
                self.number(m, "multiplier", warnings)?.unwrap_or(1.0),
                self.number(m, "offset", warnings)?.unwrap_or(0.0),
            )),
            None => None,
        };
        Ok(Joint {
            name,
            line,
            kind,
            parent,
            child,
            origin: self.origin(n, warnings)?,
            axis,
            limits,
            mimic,
        })
    }

    fn limits(
        &self,
        joint: Node<'a, 'input>,
        name: &str,
        line: u32,
        warnings: &mut Warnings,
    ) -> Result<Option<Limits>, Fail> {
        let Some(l) = self.child(joint, "limit") else {
            warnings.group(
                "revolute and prismatic joints without <limit>, unlimited (as in PyBullet)",
                format!("`{name}` (line {line})"),
            );
            return Ok(None);
        };
        for attr in ["velocity", "effort"] {
            if l.attribute(attr).is_none() {
                warnings.group(
                    "<limit> without velocity or effort (taken as 0; spatula does not use them)",
                    format!("`{name}` (line {})", self.line(l)),
                );
            }
            self.number(l, attr, warnings)?;
        }
        let lower = self.number(l, "lower", warnings)?;
        let upper = self.number(l, "upper", warnings)?;
        if lower.is_none() && upper.is_none() {
            warnings.group(
                "<limit> without lower and upper, unlimited (as in PyBullet; urdfdom would fix the joint at 0)",
                format!("`{name}` (line {})", self.line(l)),
            );
            return Ok(None);
        }
        let (lower, upper) = (lower.unwrap_or(0.0), upper.unwrap_or(0.0));
        if lower > upper {
            warnings.group(
                "joints with lower > upper, unlimited (as in PyBullet)",
                format!("`{name}` [{lower}, {upper}] (line {})", self.line(l)),
            );
            return Ok(None);
        }
        Ok(Some(Limits { lower, upper }))
    }
}
