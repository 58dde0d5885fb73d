//! A description proposed from a URDF's structure, for robots spatula ships none for: the
//! user reads it (`suggest-robot-description`), edits it and sets it.
//!
//! - **Arms** end at tool frames: links named like a tool frame (`*tool_frame*`, `tool0`,
//!   `ee_link`, `end_effector`, `tcp`, `grasptarget`), else the link after the last joint of
//!   every chain of at least [`ARM_JOINTS`] free joints (a flange). An arm starts where the
//!   tree branches into another arm (a torso carrying two) or at the root. `l_`/`r_` tool
//!   frames make the arms `left` and `right`; a robot with one arm calls it `arm`.
//! - **Grippers**: the free joints below the arm's last joint whose names say finger, jaw or
//!   gripper; closed is the limit at which the links they move come closest together.
//! - **Axes**: approach points from the hand towards the fingers (or the tool frame's offset
//!   from the wrist, or the last joint's axis for a flange), snapped to the nearest tool
//!   axis; up is across the approach and the fingers' closing direction.
//! - **Camera**: a link named `*optical_frame` (a ROS optical frame), else one named like a
//!   camera (x forward).
//! - **Torso**: the prismatic joints above the arms. **Head**: the joints outside the arms
//!   that turn the camera. **Base**: mobile when wheels or casters are joints of the URDF or
//!   its root is a `base_footprint`, fixed otherwise. **Park**: none (the joints stay as they are).

use super::{Base, CameraMount, Convention, Description};
use crate::robot::aim::aiming_joints;
use crate::robot::model::{JointKind, Model};
use crate::robot::{Arm, Axis, GripperJoint};

/// A branch with this many free joints is an arm.
pub const ARM_JOINTS: usize = 4;

/// Words that mark a tool frame in link names.
const TOOL_MARKS: &[&str] = &[
    "tool_frame",
    "tool0",
    "ee_link",
    "end_effector",
    "tcp",
    "grasptarget",
    "grasp_target",
];

/// Words that mark a gripper joint.
const GRIPPER_MARKS: &[&str] = &["finger", "jaw", "gripper", "knuckle"];

/// Words that mark a joint of a gripper's drive, not its fingers.
const DRIVE_MARKS: &[&str] = &["motor", "screw", "tip", "palm"];

/// Optical frames tried first, in order, for a robot's camera (a PR2's).
const CAMERA_LINKS: &[&str] = &[
    "head_mount_kinect_rgb_optical_frame",
    "wide_stereo_optical_frame",
    "narrow_stereo_optical_frame",
];

/// The description spatula proposes for `model`.
pub fn suggest(model: &Model) -> Description {
    let arms = arms(model);
    let arm_joints: Vec<usize> = arms
        .iter()
        .flat_map(|a| {
            a.joints
                .iter()
                .chain(a.gripper.iter().map(|g| &g.joint))
                .copied()
        })
        .collect();
    let camera = camera(model);
    let torso = torso(model, &arms);
    let head = match &camera {
        Some(CameraMount::Link { link, .. }) => {
            let mut exclude = arm_joints.clone();
            exclude.extend(&torso);
            aiming_joints(model, *link, &exclude)
        }
        _ => Vec::new(),
    };
    // Wheels, casters, or ROS's mark of a mobile base: a root projected on the ground.
    let wheels = model.links()[0].name == "base_footprint"
        || model.joints().iter().any(|j| {
            j.kind == JointKind::Continuous
                && (j.name.contains("wheel") || j.name.contains("caster"))
        });
    Description {
        base: if wheels { Base::Mobile } else { Base::Fixed },
        arms,
        camera,
        torso,
        head,
        park: Vec::new(),
    }
}

fn is_free(model: &Model, k: usize) -> bool {
    let j = &model.joints()[k];
    j.kind.is_movable() && j.mimic.is_none()
}

/// A joint named like a finger's, or one that finger joints follow (a gripper's drive).
fn is_gripper_joint(model: &Model, k: usize) -> bool {
    let marked = |name: &str| {
        let name = name.to_ascii_lowercase();
        GRIPPER_MARKS.iter().any(|m| name.contains(m))
    };
    let name = model.joints()[k].name.to_ascii_lowercase();
    if DRIVE_MARKS.iter().any(|m| name.contains(m)) {
        return false;
    }
    marked(&name)
        || model
            .joints()
            .iter()
            .any(|j| j.mimic.is_some_and(|m| m.joint == k) && marked(&j.name))
}

/// The arms, sorted by name.
fn arms(model: &Model) -> Vec<Arm> {
    let n = model.links().len();
    // Free joints (movable, not mimic, not a finger) in each link's subtree, bottom-up (links
    // are parent-first), and each link's child joints.
    let counts = |k: usize| usize::from(is_free(model, k) && !is_gripper_joint(model, k));
    let mut free_below = vec![0usize; n];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for i in (1..n).rev() {
        if let Some(k) = model.links()[i].parent_joint {
            let p = model.joints()[k].parent;
            free_below[p] += free_below[i] + counts(k);
            children[p].push(k);
        }
    }
    let depth = |mut l: usize| {
        let mut d = 0;
        while let Some(k) = model.links()[l].parent_joint {
            d += counts(k);
            l = model.joints()[k].parent;
        }
        d
    };
    let mut tools: Vec<usize> = (0..n)
        .filter(|&i| TOOL_MARKS.iter().any(|m| model.links()[i].name.contains(m)))
        .collect();
    if tools.is_empty() {
        // Flanges: the child of a free joint with no arm joint below it, deep enough.
        tools = (1..n)
            .filter(|&i| {
                let k = model.links()[i].parent_joint.expect("not the root");
                counts(k) == 1 && free_below[i] == 0 && depth(i) >= ARM_JOINTS
            })
            .collect();
    }
    let branch = |k: usize| free_below[model.joints()[k].child] + counts(k);
    let mut arms = Vec::new();
    for tool in tools {
        // Walk up until the parent carries another branch with at least ARM_JOINTS free
        // joints (another arm), or to the root. Fingers, heads and casters have fewer.
        let mut cur = tool;
        let mut base = 0;
        while let Some(k) = model.links()[cur].parent_joint {
            let p = model.joints()[k].parent;
            if children[p]
                .iter()
                .any(|&o| o != k && branch(o) >= ARM_JOINTS)
            {
                base = p;
                break;
            }
            cur = p;
            base = cur;
        }
        let name = &model.links()[tool].name;
        let arm_name = if name.starts_with("l_") {
            "left".to_string()
        } else if name.starts_with("r_") {
            "right".to_string()
        } else {
            name.clone()
        };
        let Ok(mut arm) = Arm::between(model, &arm_name, base, tool) else {
            continue;
        };
        if arm.joints.iter().any(|&k| is_gripper_joint(model, k)) {
            // A frame on a finger, not a tool frame.
            continue;
        }
        let hand = hand_link(model, &arm);
        arm.gripper = gripper(model, hand, &arm.joints);
        let (approach, up) = axes(model, &arm, hand);
        if let Ok(a) = arm.clone().with_axes(approach, up) {
            arm = a;
        }
        arms.push(arm);
    }
    if arms.len() == 1 && !["left", "right"].contains(&arms[0].name.as_str()) {
        arms[0].name = "arm".to_string();
    }
    arms.sort_by(|a, b| a.name.cmp(&b.name));
    arms.dedup_by(|a, b| a.name == b.name);
    arms
}

/// The link the arm's last joint moves: the hand (wrist) that carries tool frame and fingers.
fn hand_link(model: &Model, arm: &Arm) -> usize {
    match arm.joints.last() {
        Some(&k) => model.joints()[k].child,
        None => arm.tool,
    }
}

/// Links in `root`'s subtree, `root` first.
fn subtree(model: &Model, root: usize) -> Vec<usize> {
    let mut out = vec![root];
    let mut at = 0;
    while at < out.len() {
        let l = out[at];
        at += 1;
        for (k, j) in model.joints().iter().enumerate() {
            if j.parent == l && model.links()[j.child].parent_joint == Some(k) {
                out.push(j.child);
            }
        }
    }
    out
}

/// The gripper joints below `hand`, each with its open and closed value.
fn gripper(model: &Model, hand: usize, arm_joints: &[usize]) -> Vec<GripperJoint> {
    let links = subtree(model, hand);
    let mut out = Vec::new();
    for &l in &links[1..] {
        let Some(k) = model.links()[l].parent_joint else {
            continue;
        };
        if !is_free(model, k) || !is_gripper_joint(model, k) || arm_joints.contains(&k) {
            continue;
        }
        let Some(limits) = model.joints()[k].limits else {
            continue;
        };
        // Closed is where the moved links come closest together.
        let spread = |v: f64| {
            let mut s = model.zero_state();
            s[k] = v;
            model.resolve_mimics(&mut s);
            let poses = model.link_poses(&s);
            let moved: Vec<[f64; 3]> = links
                .iter()
                .filter(|&&m| m != hand)
                .map(|&m| poses[m].xyz())
                .collect();
            let mut total = 0.0;
            for (i, a) in moved.iter().enumerate() {
                for b in &moved[i + 1..] {
                    total +=
                        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2))
                            .sqrt();
                }
            }
            total
        };
        let (open, closed) = if spread(limits.lower) <= spread(limits.upper) {
            (limits.upper, limits.lower)
        } else {
            (limits.lower, limits.upper)
        };
        out.push(GripperJoint {
            joint: k,
            open,
            closed,
        });
    }
    out
}

/// `v` in the tool frame's axes, snapped to the nearest of ±x, ±y, ±z.
fn snap(v: nalgebra::Vector3<f64>) -> Option<Axis> {
    if v.norm() < 1e-9 {
        return None;
    }
    let k = (0..3)
        .max_by(|&a, &b| v[a].abs().total_cmp(&v[b].abs()))
        .unwrap_or(0);
    let mut a = [0.0; 3];
    a[k] = v[k].signum();
    Some(a)
}

/// The approach and up axes of the arm's tool frame.
fn axes(model: &Model, arm: &Arm, hand: usize) -> (Axis, Axis) {
    let poses = model.link_poses(&model.zero_state());
    let tool = poses[arm.tool];
    let into_tool = |w: nalgebra::Vector3<f64>| tool.isometry().rotation.inverse() * w;
    let fingers: Vec<usize> = arm
        .gripper
        .iter()
        .map(|g| model.joints()[g.joint].child)
        .collect();
    let at = |l: usize| nalgebra::Vector3::from(poses[l].xyz());
    // Approach: from the hand to the fingers' middle, or to the tool frame, or along the
    // last joint's axis.
    let middle = (!fingers.is_empty()).then(|| {
        fingers
            .iter()
            .map(|&f| at(f))
            .sum::<nalgebra::Vector3<f64>>()
            / fingers.len() as f64
    });
    let candidates = [
        middle.map(|m| m - at(hand)),
        (arm.tool != hand).then(|| at(arm.tool) - at(hand)),
        arm.joints.last().map(|&k| {
            let j = &model.joints()[k];
            let frame = poses[j.parent].compose(&j.origin);
            frame.isometry().rotation * nalgebra::Vector3::from(j.axis)
        }),
    ];
    let approach = candidates
        .iter()
        .flatten()
        .find_map(|&v| snap(into_tool(v)))
        .unwrap_or([1.0, 0.0, 0.0]);
    // Closing direction: between two fingers, or along a prismatic finger's axis.
    let between = match fingers.as_slice() {
        [a, b, ..] => Some(at(*a) - at(*b)).filter(|d| d.norm() > 1e-6),
        _ => None,
    };
    let sliding = arm.gripper.first().and_then(|g| {
        let j = &model.joints()[g.joint];
        (j.kind == JointKind::Prismatic).then(|| {
            let frame = poses[j.parent].compose(&j.origin);
            frame.isometry().rotation * nalgebra::Vector3::from(j.axis)
        })
    });
    let closing = between.or(sliding).and_then(|c| snap(into_tool(c)));
    let a = nalgebra::Vector3::from(approach);
    let up = closing
        .map(|c| a.cross(&nalgebra::Vector3::from(c)))
        .and_then(snap)
        .map(|u| u.map(f64::abs))
        .unwrap_or(if approach[2] != 0.0 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        });
    (approach, up)
}

/// The camera: an optical frame, else a link named like a camera.
fn camera(model: &Model) -> Option<CameraMount> {
    let links = model.links();
    let find = |pred: &dyn Fn(&str) -> bool| links.iter().position(|l| pred(&l.name));
    let optical = CAMERA_LINKS
        .iter()
        .find_map(|name| find(&|n| n == *name))
        .or_else(|| find(&|n| n.ends_with("optical_frame")));
    if let Some(link) = optical {
        return Some(CameraMount::Link {
            link,
            convention: Convention::Optical,
            lens: None,
        });
    }
    find(&|n| n.contains("camera") && !n.contains("optical")).map(|link| CameraMount::Link {
        link,
        convention: Convention::XForward,
        lens: None,
    })
}

/// Prismatic free joints between the root and the arms' bases.
fn torso(model: &Model, arms: &[Arm]) -> Vec<usize> {
    let mut out = Vec::new();
    for a in arms {
        let mut l = a.base;
        while let Some(k) = model.links()[l].parent_joint {
            if is_free(model, k)
                && model.joints()[k].kind == JointKind::Prismatic
                && !out.contains(&k)
            {
                out.push(k);
            }
            l = model.joints()[k].parent;
        }
    }
    out
}
