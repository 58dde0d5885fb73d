//! Grasps as tool-frame poses relative to an object: the paper's side and top grasps
//! (Fig. 4), and grasps from the object's own front, back, left and right, as PyCRAM's grasp
//! descriptions offer.
//!
//! Every grasp aims the tool frame (the point between the fingertips) at the object's
//! **grasp point**: the centre of its bounding box in x and y, at [`GraspParams::height`] of
//! the way up from its base. What differs is the **approach direction** (where the hand
//! comes from, in the world) and which way the hand's "up" axis points:
//!
//! - `side`: horizontal, from the robot's base towards the object; hand up is world up.
//! - `top`: straight down; hand up points horizontally away from the robot.
//! - `front`, `back`, `left`, `right`: horizontal, in the object's own frame (turned with
//!   it), as PyCRAM defines them: `front` comes from the object's -x side moving along its +x
//!   (a robot on the -x side reaches straight ahead), `back` from its +x side, `left` from its
//!   +y side, `right` from its -y side; hand up is world up.
//!
//! The hand's axes come from the arm ([`crate::robot::Arm::approach`] and
//! [`crate::robot::Arm::up`]): the same `side` grasp is a PR2 gripper's +x and a Panda
//! hand's +z pointing at the object.
//!
//! The tool frame can be held back from the grasp point along the approach by
//! [`GraspParams::side_offset`] (horizontal grasps) / [`GraspParams::top_offset`] (the top
//! grasp), for hands whose tool frame is not between the fingertips, and a pre-grasp pose
//! lies a further [`GraspParams::pre_grasp_distance`] back.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::geometry::Pose;

/// A unit axis in a link's frame (a hand's approach and up axes).
pub type Axis = [f64; 3];

/// Which grasp.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GraspKind {
    /// From the side the robot stands on, hand horizontal.
    Side,
    /// From above, hand pointing down.
    Top,
    /// From the object's front: its -x side, moving along its +x (PyCRAM's FRONT).
    Front,
    /// From the object's back: its +x side, moving along its -x.
    Back,
    /// From the object's left (its +y side).
    Left,
    /// From the object's right (its -y side).
    Right,
}

impl GraspKind {
    /// Every grasp.
    pub const ALL: [GraspKind; 6] = [
        GraspKind::Side,
        GraspKind::Top,
        GraspKind::Front,
        GraspKind::Back,
        GraspKind::Left,
        GraspKind::Right,
    ];

    /// The grasps an arm offers unless its description says otherwise: side, then top.
    pub const DEFAULT: [GraspKind; 2] = [GraspKind::Side, GraspKind::Top];

    /// `"side"`, `"top"`, `"front"`, ...
    pub fn name(&self) -> &'static str {
        match self {
            GraspKind::Side => "side",
            GraspKind::Top => "top",
            GraspKind::Front => "front",
            GraspKind::Back => "back",
            GraspKind::Left => "left",
            GraspKind::Right => "right",
        }
    }

    /// The grasp called `name`.
    pub fn parse(name: &str) -> Option<GraspKind> {
        GraspKind::ALL.into_iter().find(|g| g.name() == name)
    }
}

/// The tool frame's axes of a PR2-like hand: approach +x, up +z.
pub const PR2_HAND: (Axis, Axis) = ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]);

/// Where and how grasps hold an object. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspParams {
    /// Height of the grasp point as a fraction of the object's height above its base
    /// (default 0.5: the middle).
    pub height: f64,
    /// Tool frame held back from the grasp point along the approach, side grasp, metres
    /// (default 0).
    pub side_offset: f64,
    /// Tool frame held above the grasp point, top grasp, metres (default 0).
    pub top_offset: f64,
    /// Distance of the pre-grasp pose behind the grasp pose, metres (default 0.1).
    pub pre_grasp_distance: f64,
    /// Whether reaching also needs the pre-grasp pose (default false, as in the paper).
    pub check_pre_grasp: bool,
}

impl Default for GraspParams {
    fn default() -> Self {
        GraspParams {
            height: 0.5,
            side_offset: 0.0,
            top_offset: 0.0,
            pre_grasp_distance: 0.1,
            check_pre_grasp: false,
        }
    }
}

impl GraspParams {
    /// Checks the numbers; the message names the bad one.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("height", self.height),
            ("side-offset", self.side_offset),
            ("top-offset", self.top_offset),
            ("pre-grasp-distance", self.pre_grasp_distance),
        ] {
            if !v.is_finite() {
                return Err(format!("grasp parameter {name} is {v}; it must be finite"));
            }
        }
        if !(0.0..=1.0).contains(&self.height) {
            return Err(format!(
                "grasp parameter height is {}; it is a fraction of the object's height, 0 to 1",
                self.height
            ));
        }
        if self.pre_grasp_distance < 0.0 {
            return Err(format!(
                "grasp parameter pre-grasp-distance is {}; it must be >= 0 metres",
                self.pre_grasp_distance
            ));
        }
        Ok(())
    }
}

/// The grasp and pre-grasp tool poses for an object with world bounds `(lo, hi)` and world
/// orientation `object`, approached from `from` (a point, usually the robot's base), by a
/// hand whose tool frame has the axes `hand` = (approach, up).
pub fn grasp_poses(
    kind: GraspKind,
    (lo, hi): ([f64; 3], [f64; 3]),
    from: [f64; 3],
    object: &UnitQuaternion<f64>,
    hand: (Axis, Axis),
    params: &GraspParams,
) -> (Pose, Pose) {
    let point = Vector3::new(
        (lo[0] + hi[0]) / 2.0,
        (lo[1] + hi[1]) / 2.0,
        lo[2] + params.height * (hi[2] - lo[2]),
    );
    let horizontal = |v: Vector3<f64>| {
        let h = Vector3::new(v.x, v.y, 0.0);
        if h.norm() < 1e-9 {
            Vector3::x()
        } else {
            h.normalize()
        }
    };
    let toward = horizontal(Vector3::new(point.x - from[0], point.y - from[1], 0.0));
    let own = |axis: Vector3<f64>| horizontal(object * axis);
    let up = Vector3::z();
    // Where the hand moves (world) and where its up axis points.
    let (approach, hand_up) = match kind {
        GraspKind::Side => (toward, up),
        GraspKind::Top => (-up, toward),
        GraspKind::Front => (own(Vector3::x()), up),
        GraspKind::Back => (-own(Vector3::x()), up),
        GraspKind::Left => (-own(Vector3::y()), up),
        GraspKind::Right => (own(Vector3::y()), up),
    };
    let rotation = hand_rotation(approach, hand_up, hand);
    let back = match kind {
        GraspKind::Top => params.top_offset,
        _ => params.side_offset,
    };
    let at = |d: f64| {
        let p = point - approach * d;
        Pose::from_isometry(nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(p.x, p.y, p.z),
            rotation,
        ))
    };
    (at(back), at(back + params.pre_grasp_distance))
}

/// The orientation of a tool frame with the axes `hand` = (approach, up) whose approach
/// axis points along the world direction `approach` and whose up axis along `up` (unit
/// vectors, perpendicular).
pub fn hand_rotation(
    approach: Vector3<f64>,
    up: Vector3<f64>,
    hand: (Axis, Axis),
) -> UnitQuaternion<f64> {
    let frame = |a: Vector3<f64>, u: Vector3<f64>| Matrix3::from_columns(&[a, u, a.cross(&u)]);
    let (a, u) = (Vector3::from(hand.0), Vector3::from(hand.1));
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        frame(approach, up) * frame(a, u).transpose(),
    ))
}

#[cfg(test)]
mod test {
    use super::*;

    const PANDA_HAND: (Axis, Axis) = ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]);

    fn poses(kind: GraspKind, hand: (Axis, Axis), object: UnitQuaternion<f64>) -> (Pose, Pose) {
        let bounds = ([1.0, -0.05, 0.9], [1.1, 0.05, 1.1]);
        grasp_poses(
            kind,
            bounds,
            [0.0, 0.0, 0.0],
            &object,
            hand,
            &GraspParams::default(),
        )
    }

    fn axis(p: &Pose, a: Axis) -> Vector3<f64> {
        p.isometry().rotation * Vector3::from(a)
    }

    #[test]
    fn side_and_top_grasps_face_the_object_from_the_robot() {
        let upright = UnitQuaternion::identity();
        let (side, pre) = poses(GraspKind::Side, PR2_HAND, upright);
        let [x, y, z] = side.xyz();
        assert!((x - 1.05).abs() < 1e-12 && y.abs() < 1e-12 && (z - 1.0).abs() < 1e-12);
        // The side grasp from a robot straight behind: identity orientation.
        assert!(side.angle_to(&Pose::identity()) < 1e-9);
        assert!((pre.xyz()[0] - 0.95).abs() < 1e-12);
        let (top, _) = poses(GraspKind::Top, PR2_HAND, upright);
        assert!((axis(&top, [1.0, 0.0, 0.0]) - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-9);
        // The benchmark's top grasp, (0, sqrt 1/2, 0, sqrt 1/2).
        let q = top.quaternion();
        assert!((q[1] - 0.5f64.sqrt()).abs() < 1e-9 && (q[3] - 0.5f64.sqrt()).abs() < 1e-9);
    }

    #[test]
    fn the_same_grasp_points_each_hand_the_same_way() {
        let upright = UnitQuaternion::identity();
        for kind in GraspKind::ALL {
            let (pr2, _) = poses(kind, PR2_HAND, upright);
            let (panda, _) = poses(kind, PANDA_HAND, upright);
            // Same place, and each hand's approach and up axes along the same world axes.
            assert!(pr2.distance(&panda) < 1e-12, "{kind:?}");
            let d = (axis(&pr2, PR2_HAND.0) - axis(&panda, PANDA_HAND.0)).norm();
            let u = (axis(&pr2, PR2_HAND.1) - axis(&panda, PANDA_HAND.1)).norm();
            assert!(d < 1e-9 && u < 1e-9, "{kind:?}: {d} {u}");
        }
        let (top, _) = poses(GraspKind::Top, PANDA_HAND, upright);
        assert!((axis(&top, [0.0, 0.0, 1.0]) - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-9);
    }

    #[test]
    fn object_side_grasps_turn_with_the_object() {
        let turned =
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        // The object's +x now points along world +y: its front grasp moves along +y, from
        // the -y side, and the hand lines up with the object (PyCRAM's identity FRONT).
        let (front, pre) = poses(GraspKind::Front, PR2_HAND, turned);
        assert!((axis(&front, [1.0, 0.0, 0.0]) - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-9);
        assert!(front.isometry().rotation.angle_to(&turned) < 1e-9);
        assert!((pre.xyz()[1] + 0.1).abs() < 1e-12, "{:?}", pre.xyz());
        let (left, _) = poses(GraspKind::Left, PR2_HAND, turned);
        assert!((axis(&left, [1.0, 0.0, 0.0]) - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-9);
        let (right, _) = poses(GraspKind::Right, PR2_HAND, UnitQuaternion::identity());
        assert!((axis(&right, [1.0, 0.0, 0.0]) - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-9);
        assert_eq!(GraspKind::parse("back"), Some(GraspKind::Back));
        assert_eq!(GraspKind::parse("diagonal"), None);
    }

    #[test]
    fn the_approach_follows_the_robot() {
        let bounds = ([-0.05, 0.95, 0.0], [0.05, 1.05, 0.2]);
        let (side, _) = grasp_poses(
            GraspKind::Side,
            bounds,
            [0.0, 0.0, 0.0],
            &UnitQuaternion::identity(),
            PR2_HAND,
            &GraspParams::default(),
        );
        assert!((side.yaw() - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    }
}
