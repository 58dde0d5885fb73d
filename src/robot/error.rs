//! Errors of robot models: URDF files, names, joint values, IK targets.

use thiserror::Error;

use crate::geometry::GeometryError;

/// Why a model could not be loaded or a kinematic request could not be served.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RobotError {
    /// The URDF file could not be read.
    #[error("cannot read URDF {path}: {reason}")]
    Io {
        /// The file.
        path: String,
        /// The system's reason.
        reason: String,
    },
    /// The text is not well-formed XML or not a URDF.
    #[error("{source_name} is not a valid URDF: {reason}")]
    Format {
        /// File name, or `<string>`.
        source_name: String,
        /// What is wrong, with the line where known.
        reason: String,
    },
    /// The link/joint graph is not a tree (two roots, a loop, a link with two parents).
    #[error("{source_name}: the links do not form a tree: {reason}")]
    Structure {
        /// File name, or `<string>`.
        source_name: String,
        /// What is wrong.
        reason: String,
    },
    /// A mesh named by the URDF is not found.
    #[error("mesh `{filename}` of link `{link}` not found; looked in: {}", searched.join(", "))]
    MissingMesh {
        /// The file name as written in the URDF.
        filename: String,
        /// The link that names it.
        link: String,
        /// Every path tried.
        searched: Vec<String>,
    },
    /// A link's inertial block is not physical.
    #[error("link `{link}`: {reason}")]
    BadInertial {
        /// The link.
        link: String,
        /// What is wrong.
        reason: String,
    },
    /// A bad geometry element.
    #[error("link `{link}`: {source}")]
    Geometry {
        /// The link.
        link: String,
        /// The geometry error.
        source: GeometryError,
    },
    /// No link of that name.
    #[error("robot `{robot}` has no link `{name}`{}", suggest(close))]
    UnknownLink {
        /// The model (or, once [`RobotError::about`] names it, the robot object).
        robot: String,
        /// The name asked for.
        name: String,
        /// Similar names that exist.
        close: Vec<String>,
    },
    /// No joint of that name (or it is not movable).
    #[error("robot `{robot}` has no movable joint `{name}`{}", suggest(close))]
    UnknownJoint {
        /// The model (or, once [`RobotError::about`] names it, the robot object).
        robot: String,
        /// The name asked for.
        name: String,
        /// Similar names that exist.
        close: Vec<String>,
    },
    /// No arm of that name in the robot's description.
    #[error("robot `{robot}` has no arm `{name}`; arms: {}", arms_text(known))]
    UnknownArm {
        /// The model (or, once [`RobotError::about`] names it, the robot object).
        robot: String,
        /// The name asked for.
        name: String,
        /// The arms the description has.
        known: Vec<String>,
    },
    /// A joint value outside the joint's limits.
    #[error("joint `{joint}` value {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimits {
        /// The joint.
        joint: String,
        /// The value given.
        value: f64,
        /// Lower limit (rad or m).
        lower: f64,
        /// Upper limit (rad or m).
        upper: f64,
    },
    /// A joint value that is not a finite number, or a joint that follows another.
    #[error("joint `{joint}`: {reason}")]
    BadJointValue {
        /// The joint.
        joint: String,
        /// What is wrong.
        reason: String,
    },
    /// Any other bad request (an unknown arm, a NaN target, ...).
    #[error("{0}")]
    BadRequest(String),
}

impl RobotError {
    /// The same error about the robot object `object` of a world rather than its model: a
    /// model knows only its URDF name (`spatula-pr2`), the world the name the user gave it
    /// (`pr2`), so the layer that looks the robot up by name calls this on the model's errors.
    pub fn about(self, object: &str) -> RobotError {
        match self {
            RobotError::UnknownLink { name, close, .. } => RobotError::UnknownLink {
                robot: object.to_string(),
                name,
                close,
            },
            RobotError::UnknownJoint { name, close, .. } => RobotError::UnknownJoint {
                robot: object.to_string(),
                name,
                close,
            },
            RobotError::UnknownArm { name, known, .. } => RobotError::UnknownArm {
                robot: object.to_string(),
                name,
                known,
            },
            other => other,
        }
    }
}

fn arms_text(known: &[String]) -> String {
    if known.is_empty() {
        "(none: describe one with set-robot-description or set-robot-arm)".to_string()
    } else {
        known.join(", ")
    }
}

fn suggest(close: &[String]) -> String {
    if close.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", close.join(", "))
    }
}

/// Names in `known` that look like `name`: same letters up to small edits, or containing it.
pub fn close_names<'a>(name: &str, known: impl Iterator<Item = &'a str>) -> Vec<String> {
    let lower = name.to_ascii_lowercase();
    let mut scored: Vec<(usize, &str)> = known
        .filter_map(|k| {
            let kl = k.to_ascii_lowercase();
            let d = edit_distance(&lower, &kl);
            let limit = (lower.len() / 3).max(2);
            if d <= limit || (lower.len() >= 3 && kl.contains(&lower)) {
                Some((d, k))
            } else {
                None
            }
        })
        .collect();
    scored.sort();
    scored
        .into_iter()
        .take(5)
        .map(|(_, k)| k.to_string())
        .collect()
}

fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut cur = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn close_names_finds_typos_and_parts() {
        let known = [
            "r_gripper_tool_frame",
            "l_gripper_tool_frame",
            "torso_lift_link",
        ];
        assert_eq!(
            close_names("r_gripper_tool_fram", known.iter().copied()),
            vec!["r_gripper_tool_frame", "l_gripper_tool_frame"]
        );
        assert_eq!(
            close_names("torso", known.iter().copied()),
            vec!["torso_lift_link"]
        );
        assert!(close_names("zzz", known.iter().copied()).is_empty());
    }
}
