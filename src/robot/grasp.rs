//! The paper's two grasps (Fig. 4): a side grasp and a top grasp, as tool-frame poses
//! relative to an object.
//!
//! Both aim the tool frame (the point between the fingertips) at the object's **grasp
//! point**: the centre of its bounding box in x and y, at [`GraspParams::height`] of the way
//! up from its base. The **approach direction** is horizontal, from the robot's base to
//! the object.
//!
//! - **side**: the tool's x axis points along the approach direction, its z axis up.
//! - **top**: the tool's x axis points down, its z axis along the approach direction.
//!
//! The tool frame can be held back from the grasp point along its x axis by
//! [`GraspParams::side_offset`] / [`GraspParams::top_offset`] (for grippers whose tool
//! frame is not between the fingertips), and a pre-grasp pose lies a further
//! [`GraspParams::pre_grasp_distance`] back.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::geometry::Pose;

/// Which grasp.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GraspKind {
    /// From the side, gripper horizontal.
    Side,
    /// From above, gripper pointing down.
    Top,
}

impl GraspKind {
    /// Both grasps, in the order they are tried.
    pub const ALL: [GraspKind; 2] = [GraspKind::Side, GraspKind::Top];

    /// `"side"` or `"top"`.
    pub fn name(&self) -> &'static str {
        match self {
            GraspKind::Side => "side",
            GraspKind::Top => "top",
        }
    }
}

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

/// The grasp and pre-grasp tool poses for an object with world bounds `(lo, hi)`,
/// approached from `from` (a point, usually the robot's base).
pub fn grasp_poses(
    kind: GraspKind,
    (lo, hi): ([f64; 3], [f64; 3]),
    from: [f64; 3],
    params: &GraspParams,
) -> (Pose, Pose) {
    let point = Vector3::new(
        (lo[0] + hi[0]) / 2.0,
        (lo[1] + hi[1]) / 2.0,
        lo[2] + params.height * (hi[2] - lo[2]),
    );
    let mut approach = Vector3::new(point.x - from[0], point.y - from[1], 0.0);
    if approach.norm() < 1e-9 {
        approach = Vector3::x();
    }
    let approach = approach.normalize();
    let up = Vector3::z();
    // Columns are the tool's x, y, z axes in the world.
    let (x, z) = match kind {
        GraspKind::Side => (approach, up),
        GraspKind::Top => (-up, approach),
    };
    let y = z.cross(&x);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        Matrix3::from_columns(&[x, y, z]),
    ));
    let back = match kind {
        GraspKind::Side => params.side_offset,
        GraspKind::Top => params.top_offset,
    };
    let at = |d: f64| {
        let p = point - x * d;
        Pose::from_isometry(nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(p.x, p.y, p.z),
            rotation,
        ))
    };
    (at(back), at(back + params.pre_grasp_distance))
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn side_and_top_grasps_face_the_object_from_the_robot() {
        let bounds = ([1.0, -0.05, 0.9], [1.1, 0.05, 1.1]);
        let (side, pre) = grasp_poses(
            GraspKind::Side,
            bounds,
            [0.0, 0.0, 0.0],
            &GraspParams::default(),
        );
        let [x, y, z] = side.xyz();
        assert!((x - 1.05).abs() < 1e-12 && y.abs() < 1e-12 && (z - 1.0).abs() < 1e-12);
        // The side grasp from a robot straight behind: identity orientation.
        assert!(side.angle_to(&Pose::identity()) < 1e-9);
        assert!((pre.xyz()[0] - 0.95).abs() < 1e-12);
        let (top, _) = grasp_poses(
            GraspKind::Top,
            bounds,
            [0.0, 0.0, 0.0],
            &GraspParams::default(),
        );
        let down = top.isometry().rotation * Vector3::x();
        assert!((down - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-9);
        // The benchmark's top grasp, (0, sqrt 1/2, 0, sqrt 1/2).
        let q = top.quaternion();
        assert!((q[1] - 0.5f64.sqrt()).abs() < 1e-9 && (q[3] - 0.5f64.sqrt()).abs() < 1e-9);
    }

    #[test]
    fn the_approach_follows_the_robot() {
        let bounds = ([-0.05, 0.95, 0.0], [0.05, 1.05, 0.2]);
        let (side, _) = grasp_poses(
            GraspKind::Side,
            bounds,
            [0.0, 0.0, 0.0],
            &GraspParams::default(),
        );
        assert!((side.yaw() - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    }
}
