//! A kinematic model: links with geometry, joints with limits, as a tree.
//!
//! Links are stored in topological order (the root first, every parent before its
//! children), so forward kinematics is one pass. Joint values are kept per joint index;
//! fixed joints have none that matters, mimic joints follow their master.

use std::collections::HashMap;
use std::path::PathBuf;

use super::error::{close_names, RobotError};
use crate::geometry::{Pose, Shape};

/// The kind of a joint (URDF `type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// No motion.
    Fixed,
    /// Rotation about the axis within limits (radians).
    Revolute,
    /// Rotation about the axis without limits (radians).
    Continuous,
    /// Translation along the axis within limits (metres).
    Prismatic,
    /// URDF floating and planar joints: held fixed at their origin (no value).
    Unsupported,
}

impl JointKind {
    /// True for joints that have a value.
    pub fn is_movable(&self) -> bool {
        matches!(
            self,
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
        )
    }
}

/// Position limits of a joint, radians or metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lowest value.
    pub lower: f64,
    /// Highest value.
    pub upper: f64,
}

/// A joint that copies another: value = multiplier × master + offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic {
    /// Index of the joint it follows.
    pub joint: usize,
    /// Multiplier (default 1).
    pub multiplier: f64,
    /// Offset, radians or metres (default 0).
    pub offset: f64,
}

/// A joint between a parent and a child link.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name, unique in the model.
    pub name: String,
    /// Kind.
    pub kind: JointKind,
    /// Parent link index.
    pub parent: usize,
    /// Child link index.
    pub child: usize,
    /// Pose of the joint frame in the parent link's frame.
    pub origin: Pose,
    /// Unit axis in the joint frame.
    pub axis: [f64; 3],
    /// Limits of revolute and prismatic joints (`None` for continuous and fixed ones).
    pub limits: Option<Limits>,
    /// The joint this one follows, if any.
    pub mimic: Option<Mimic>,
}

/// Mass properties of a link.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass, kilograms (> 0).
    pub mass: f64,
    /// Pose of the centre of mass in the link frame.
    pub origin: Pose,
    /// Inertia `[ixx, ixy, ixz, iyy, iyz, izz]` about the centre of mass, kg·m².
    pub inertia: [f64; 6],
}

/// A visual shape and its colour.
#[derive(Clone, Debug, PartialEq)]
pub struct Visual {
    /// Geometry at its origin in the link frame.
    pub shape: Shape,
    /// RGBA colour if the URDF gives one.
    pub rgba: Option<[f64; 4]>,
}

/// A link: a rigid body of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Name, unique in the model.
    pub name: String,
    /// The joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
    /// Collision shapes in the link frame.
    pub collision: Vec<Shape>,
    /// Visual shapes in the link frame.
    pub visual: Vec<Visual>,
    /// Mass properties; `None` for a massless frame (no `<inertial>`, or mass 0).
    pub inertial: Option<Inertial>,
    /// Friction coefficient of its surfaces, when the file gives one (PyBullet's
    /// `<contact><lateral_friction>`).
    pub friction: Option<f64>,
}

/// A robot or an articulated environment. Immutable once built; shared through `Arc`.
#[derive(Debug, PartialEq)]
pub struct Model {
    name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    link_index: HashMap<String, usize>,
    joint_index: HashMap<String, usize>,
    source: Option<PathBuf>,
    warnings: Vec<String>,
    moves_as_object: bool,
}

impl Model {
    /// Builds a model from links and joints (any order), checking that they form a tree:
    /// one root, every other link the child of exactly one joint, no loops, joint names
    /// unique, mimic targets present. Links are re-ordered parent-first.
    pub fn new(
        name: &str,
        links: Vec<Link>,
        joints: Vec<Joint>,
        source: Option<PathBuf>,
        source_name: &str,
    ) -> Result<Model, RobotError> {
        let structure = |reason: String| RobotError::Structure {
            source_name: source_name.to_string(),
            reason,
        };
        if links.is_empty() {
            return Err(structure("there are no links".into()));
        }
        let mut names = HashMap::new();
        for (i, l) in links.iter().enumerate() {
            if names.insert(l.name.clone(), i).is_some() {
                return Err(structure(format!("two links are named `{}`", l.name)));
            }
        }
        let mut parent_of: Vec<Option<usize>> = vec![None; links.len()];
        let mut joint_names = HashMap::new();
        for (k, j) in joints.iter().enumerate() {
            if joint_names.insert(j.name.clone(), k).is_some() {
                return Err(structure(format!("two joints are named `{}`", j.name)));
            }
            if j.parent == j.child {
                return Err(structure(format!(
                    "joint `{}` connects link `{}` to itself",
                    j.name, links[j.parent].name
                )));
            }
            if let Some(other) = parent_of[j.child] {
                return Err(structure(format!(
                    "link `{}` is the child of two joints, `{}` and `{}` (a loop)",
                    links[j.child].name, joints[other].name, j.name
                )));
            }
            parent_of[j.child] = Some(k);
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|&i| parent_of[i].is_none())
            .collect();
        if roots.len() != 1 {
            let names: Vec<&str> = roots.iter().map(|&i| links[i].name.as_str()).collect();
            return Err(structure(if roots.is_empty() {
                "every link has a parent: the joints form a loop".to_string()
            } else {
                format!(
                    "{} roots ({}); a model needs exactly one link without a parent joint",
                    roots.len(),
                    names.join(", ")
                )
            }));
        }
        // Parent-first order by breadth-first search from the root.
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        for (k, j) in joints.iter().enumerate() {
            children[j.parent].push(k);
        }
        let mut order = vec![roots[0]];
        let mut head = 0;
        while head < order.len() {
            let l = order[head];
            head += 1;
            for &k in &children[l] {
                order.push(joints[k].child);
            }
        }
        if order.len() != links.len() {
            let reached: std::collections::HashSet<usize> = order.iter().copied().collect();
            let lost: Vec<&str> = (0..links.len())
                .filter(|i| !reached.contains(i))
                .map(|i| links[i].name.as_str())
                .collect();
            return Err(structure(format!(
                "links {} are not connected to the root `{}` (a loop of joints)",
                lost.join(", "),
                links[roots[0]].name
            )));
        }
        let mut new_index = vec![0; links.len()];
        for (new, &old) in order.iter().enumerate() {
            new_index[old] = new;
        }
        let mut sorted: Vec<Link> = order.iter().map(|&i| links[i].clone()).collect();
        let joints: Vec<Joint> = joints
            .into_iter()
            .map(|mut j| {
                j.parent = new_index[j.parent];
                j.child = new_index[j.child];
                j
            })
            .collect();
        for (k, j) in joints.iter().enumerate() {
            sorted[j.child].parent_joint = Some(k);
        }
        sorted[0].parent_joint = None;
        for j in &joints {
            if let Some(m) = j.mimic {
                if !joints[m.joint].kind.is_movable() {
                    return Err(structure(format!(
                        "joint `{}` mimics `{}`, which does not move",
                        j.name, joints[m.joint].name
                    )));
                }
            }
        }
        let link_index = sorted
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.clone(), i))
            .collect();
        Ok(Model {
            name: name.to_string(),
            links: sorted,
            joints,
            link_index,
            joint_index: joint_names,
            source,
            warnings: Vec::new(),
            moves_as_object: false,
        })
    }

    /// The model's name (URDF `robot name`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The file it was read from, if any.
    pub fn source(&self) -> Option<&PathBuf> {
        self.source.as_ref()
    }

    /// What was tolerated or repaired while reading it, one sentence each (massless links,
    /// computed inertias, unlimited joints, missing visual meshes, ...); empty for a clean
    /// file.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    pub(crate) fn set_warnings(&mut self, warnings: Vec<String>) {
        self.warnings = warnings;
    }

    /// Whether the file describes an object physics moves: no movable joint, some mass, and
    /// a root that does not have mass 0 (PyBullet's mark of a static body).
    pub fn moves_as_object(&self) -> bool {
        self.moves_as_object
    }

    pub(crate) fn set_moves_as_object(&mut self, moves: bool) {
        self.moves_as_object = moves;
    }

    /// Links, root first, parents before children.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// Joints.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Index of the link called `name`, or an error listing similar names.
    pub fn link(&self, name: &str) -> Result<usize, RobotError> {
        self.link_index
            .get(name)
            .copied()
            .ok_or_else(|| RobotError::UnknownLink {
                robot: self.name.clone(),
                name: name.to_string(),
                close: close_names(name, self.links.iter().map(|l| l.name.as_str())),
            })
    }

    /// Index of the movable joint called `name`, or an error listing similar names.
    pub fn joint(&self, name: &str) -> Result<usize, RobotError> {
        match self.joint_index.get(name) {
            Some(&k) if self.joints[k].kind.is_movable() => Ok(k),
            _ => Err(RobotError::UnknownJoint {
                robot: self.name.clone(),
                name: name.to_string(),
                close: close_names(
                    name,
                    self.joints
                        .iter()
                        .filter(|j| j.kind.is_movable())
                        .map(|j| j.name.as_str()),
                ),
            }),
        }
    }

    /// Whether `link` is `top` or lies below it in the tree (moves when `top` moves).
    pub fn is_below(&self, mut link: usize, top: usize) -> bool {
        loop {
            if link == top {
                return true;
            }
            match self.links[link].parent_joint {
                Some(k) => link = self.joints[k].parent,
                None => return false,
            }
        }
    }

    /// Movable joints that do not follow another joint: the ones a joint state sets.
    pub fn free_joints(&self) -> impl Iterator<Item = usize> + '_ {
        self.joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.kind.is_movable() && j.mimic.is_none())
            .map(|(k, _)| k)
    }

    /// The value of every joint given the free joints' values in `state` (one per joint;
    /// mimic joints are recomputed from their masters, fixed joints are 0).
    pub fn resolve_mimics(&self, state: &mut [f64]) {
        for k in 0..self.joints.len() {
            state[k] = self.value_of(k, state, 0);
        }
    }

    fn value_of(&self, k: usize, state: &[f64], depth: usize) -> f64 {
        let j = &self.joints[k];
        match j.mimic {
            Some(m) if depth < self.joints.len() => {
                m.multiplier * self.value_of(m.joint, state, depth + 1) + m.offset
            }
            _ if !j.kind.is_movable() => 0.0,
            _ => state[k],
        }
    }

    /// Checks a value for joint `k`: finite, within limits, and not a mimic joint.
    pub fn check_value(&self, k: usize, value: f64) -> Result<(), RobotError> {
        let j = &self.joints[k];
        if let Some(m) = j.mimic {
            return Err(RobotError::BadJointValue {
                joint: j.name.clone(),
                reason: format!(
                    "it follows `{}` (mimic); set that joint instead",
                    self.joints[m.joint].name
                ),
            });
        }
        if !value.is_finite() {
            return Err(RobotError::BadJointValue {
                joint: j.name.clone(),
                reason: format!("value {value} is not a finite number"),
            });
        }
        if let Some(l) = j.limits {
            // A tolerance for values read back from float arithmetic.
            if value < l.lower - 1e-9 || value > l.upper + 1e-9 {
                return Err(RobotError::OutOfLimits {
                    joint: j.name.clone(),
                    value,
                    lower: l.lower,
                    upper: l.upper,
                });
            }
        }
        Ok(())
    }

    /// The joint state with every joint at 0, or at the nearest limit when 0 is outside it.
    pub fn zero_state(&self) -> Vec<f64> {
        let mut s: Vec<f64> = self
            .joints
            .iter()
            .map(|j| match j.limits {
                Some(l) if j.kind.is_movable() => 0f64.clamp(l.lower, l.upper),
                _ => 0.0,
            })
            .collect();
        self.resolve_mimics(&mut s);
        s
    }

    /// Pose of every link in the model's root frame for a joint state (one value per joint).
    pub fn link_poses(&self, state: &[f64]) -> Vec<Pose> {
        let mut poses = vec![Pose::identity(); self.links.len()];
        for i in 1..self.links.len() {
            if let Some(k) = self.links[i].parent_joint {
                let j = &self.joints[k];
                poses[i] = poses[j.parent]
                    .compose(&j.origin)
                    .compose(&joint_motion(j, state[k]));
            }
        }
        poses
    }
}

/// The motion of a joint at `value`: rotation about or translation along its axis.
pub fn joint_motion(j: &Joint, value: f64) -> Pose {
    let [x, y, z] = j.axis;
    match j.kind {
        JointKind::Revolute | JointKind::Continuous => {
            let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::new(x, y, z));
            Pose::from_isometry(nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::identity(),
                nalgebra::UnitQuaternion::from_axis_angle(&axis, value),
            ))
        }
        JointKind::Prismatic => Pose::from_xyz(x * value, y * value, z * value),
        _ => Pose::identity(),
    }
}

#[cfg(test)]
mod test {
    use super::*;

    fn link(name: &str) -> Link {
        Link {
            name: name.into(),
            parent_joint: None,
            collision: vec![],
            visual: vec![],
            inertial: None,
            friction: None,
        }
    }

    fn joint(name: &str, parent: usize, child: usize) -> Joint {
        Joint {
            name: name.into(),
            kind: JointKind::Revolute,
            parent,
            child,
            origin: Pose::from_xyz(1.0, 0.0, 0.0),
            axis: [0.0, 0.0, 1.0],
            limits: Some(Limits {
                lower: -1.0,
                upper: 1.0,
            }),
            mimic: None,
        }
    }

    #[test]
    fn links_are_sorted_parent_first() {
        // Given as c, a (root), b with a -> b -> c.
        let m = Model::new(
            "m",
            vec![link("c"), link("a"), link("b")],
            vec![joint("bc", 2, 0), joint("ab", 1, 2)],
            None,
            "test",
        )
        .unwrap();
        let names: Vec<&str> = m.links().iter().map(|l| l.name.as_str()).collect();
        assert_eq!(names, vec!["a", "b", "c"]);
        assert_eq!(m.link("c").unwrap(), 2);
    }

    #[test]
    fn forward_kinematics_of_a_planar_two_link_arm() {
        // a -(z, +1 m x)-> b -(z, +1 m x)-> c: with q = (pi/2, -pi/2), c is at (1, 1, 0).
        let m = Model::new(
            "m",
            vec![link("a"), link("b"), link("c")],
            vec![joint("ab", 0, 1), joint("bc", 1, 2)],
            None,
            "test",
        )
        .unwrap();
        let p = m.link_poses(&[std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2]);
        let [x, y, z] = p[2].xyz();
        assert!((x - 1.0).abs() < 1e-12 && (y - 1.0).abs() < 1e-12 && z.abs() < 1e-12);
        assert!(p[2].angle_to(&Pose::identity()) < 1e-12);
    }

    #[test]
    fn two_roots_and_loops_are_errors() {
        let e = Model::new("m", vec![link("a"), link("b")], vec![], None, "t").unwrap_err();
        assert!(e.to_string().contains("2 roots (a, b)"), "{e}");
        let e = Model::new(
            "m",
            vec![link("a"), link("b"), link("c")],
            vec![joint("ab", 0, 1), joint("bc", 1, 2), joint("cb", 2, 1)],
            None,
            "t",
        )
        .unwrap_err();
        assert!(e.to_string().contains("child of two joints"), "{e}");
        let e = Model::new(
            "m",
            vec![link("a"), link("b"), link("c")],
            vec![joint("bc", 1, 2), joint("cb", 2, 1)],
            None,
            "t",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("two joints") || e.to_string().contains("loop"),
            "{e}"
        );
    }

    #[test]
    fn limits_and_mimics() {
        let mut j2 = joint("bc", 1, 2);
        j2.mimic = Some(Mimic {
            joint: 0,
            multiplier: -2.0,
            offset: 0.1,
        });
        let m = Model::new(
            "m",
            vec![link("a"), link("b"), link("c")],
            vec![joint("ab", 0, 1), j2],
            None,
            "t",
        )
        .unwrap();
        let e = m.check_value(0, 1.5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "joint `ab` value 1.5 is outside its limits [-1, 1]"
        );
        assert!(m
            .check_value(1, 0.0)
            .unwrap_err()
            .to_string()
            .contains("follows `ab`"));
        let mut s = vec![0.5, 0.0];
        m.resolve_mimics(&mut s);
        assert!((s[1] - (-0.9)).abs() < 1e-12);
        let e = m.joint("ac").unwrap_err().to_string();
        assert!(e.contains("did you mean ab"), "{e}");
    }
}
