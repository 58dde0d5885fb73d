//! Rigid poses in the world frame (metres, radians, z up).
//!
//! A [`Pose`] is a translation plus a unit quaternion, stored in `f64`. In Scheme it is the
//! plain list `((x y z) (qx qy qz qw))`, quaternion in ROS order. Every constructor that takes
//! numbers from outside validates them, so a pose inside a world is always finite and its
//! rotation always has unit length.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

use super::GeometryError;

/// A rigid transform: where an object's origin is and how it is turned, in the world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    iso: Isometry3<f64>,
}

impl Pose {
    /// The identity pose: at the origin, not rotated.
    pub fn identity() -> Self {
        Pose {
            iso: Isometry3::identity(),
        }
    }

    /// A pose at `(x, y, z)` metres, not rotated. Panics on non-finite input only in debug
    /// builds; use [`Pose::try_new`] for values that come from users.
    pub fn from_xyz(x: f64, y: f64, z: f64) -> Self {
        debug_assert!(x.is_finite() && y.is_finite() && z.is_finite());
        Pose {
            iso: Isometry3::translation(x, y, z),
        }
    }

    /// A pose at `(x, y, z)` metres turned by `yaw` radians about world z.
    pub fn from_xyz_yaw(x: f64, y: f64, z: f64, yaw: f64) -> Self {
        Pose {
            iso: Isometry3::from_parts(
                Translation3::new(x, y, z),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
            ),
        }
    }

    /// A pose from a translation (metres) and a quaternion `(qx, qy, qz, qw)`.
    ///
    /// The quaternion is normalised; it must not be (near) zero. Every component must be
    /// finite. The error names the offending value.
    pub fn try_new(xyz: [f64; 3], q: [f64; 4]) -> Result<Self, GeometryError> {
        for (axis, v) in ["x", "y", "z"].iter().zip(xyz) {
            if !v.is_finite() {
                return Err(GeometryError::BadPose(format!(
                    "coordinate {axis} is {v}; a pose needs finite numbers (metres)"
                )));
            }
        }
        for (name, v) in ["qx", "qy", "qz", "qw"].iter().zip(q) {
            if !v.is_finite() {
                return Err(GeometryError::BadPose(format!(
                    "quaternion component {name} is {v}; a quaternion needs four finite numbers"
                )));
            }
        }
        let quat = Quaternion::new(q[3], q[0], q[1], q[2]);
        let norm = quat.norm();
        if norm < 1e-9 {
            return Err(GeometryError::BadPose(format!(
                "quaternion ({} {} {} {}) has length {norm}; a rotation needs a non-zero quaternion, e.g. (0 0 0 1)",
                q[0], q[1], q[2], q[3]
            )));
        }
        Ok(Pose {
            iso: Isometry3::from_parts(
                Translation3::new(xyz[0], xyz[1], xyz[2]),
                UnitQuaternion::new_normalize(quat),
            ),
        })
    }

    /// A pose from a nalgebra isometry.
    pub fn from_isometry(iso: Isometry3<f64>) -> Self {
        Pose { iso }
    }

    /// The pose as a nalgebra isometry.
    pub fn isometry(&self) -> &Isometry3<f64> {
        &self.iso
    }

    /// Translation in metres.
    pub fn xyz(&self) -> [f64; 3] {
        let t = self.iso.translation.vector;
        [t.x, t.y, t.z]
    }

    /// Rotation as `(qx, qy, qz, qw)`.
    pub fn quaternion(&self) -> [f64; 4] {
        let q = self.iso.rotation.quaternion();
        [q.i, q.j, q.k, q.w]
    }

    /// `(1.193 1.089 0.900) yaw 0.00`: the position to the millimetre and the yaw, as
    /// designators, explanations and traces print a candidate.
    pub fn short(&self) -> String {
        let [x, y, z] = self.xyz();
        format!("({x:.3} {y:.3} {z:.3}) yaw {:.2}", self.yaw())
    }

    /// Rotation about world z (radians), of the rotation's yaw-pitch-roll decomposition.
    pub fn yaw(&self) -> f64 {
        self.iso.rotation.euler_angles().2
    }

    /// The same rotation at another translation.
    pub fn with_xyz(&self, x: f64, y: f64, z: f64) -> Self {
        Pose {
            iso: Isometry3::from_parts(Translation3::new(x, y, z), self.iso.rotation),
        }
    }

    /// `self * other`: `other` expressed in this pose's frame, brought to the world frame.
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            iso: self.iso * other.iso,
        }
    }

    /// Distance between the two translations, metres.
    pub fn distance(&self, other: &Pose) -> f64 {
        (self.iso.translation.vector - other.iso.translation.vector).norm()
    }

    /// Angle of the rotation that takes one orientation to the other, radians in `[0, pi]`.
    pub fn angle_to(&self, other: &Pose) -> f64 {
        self.iso.rotation.angle_to(&other.iso.rotation)
    }

    /// Applies the pose to a point given in its frame.
    pub fn transform_point(&self, p: [f64; 3]) -> [f64; 3] {
        let q = self
            .iso
            .transform_point(&nalgebra::Point3::new(p[0], p[1], p[2]));
        [q.x, q.y, q.z]
    }
}

impl Default for Pose {
    fn default() -> Self {
        Pose::identity()
    }
}

impl std::fmt::Display for Pose {
    /// `((x y z) (qx qy qz qw))`, rounded to 0.1 mm and 1e-4.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [x, y, z] = self.xyz();
        let [qx, qy, qz, qw] = self.quaternion();
        let r = |v: f64| {
            let v = (v * 1e4).round() / 1e4;
            if v == 0.0 {
                0.0
            } else {
                v
            }
        };
        write!(
            f,
            "(({} {} {}) ({} {} {} {}))",
            r(x),
            r(y),
            r(z),
            r(qx),
            r(qy),
            r(qz),
            r(qw)
        )
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn rejects_non_finite_and_zero_quaternions() {
        assert!(Pose::try_new([f64::NAN, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]).is_err());
        assert!(Pose::try_new([0.0, f64::INFINITY, 0.0], [0.0, 0.0, 0.0, 1.0]).is_err());
        let e = Pose::try_new([0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("length"), "{e}");
    }

    #[test]
    fn normalises_quaternions() {
        let p = Pose::try_new([1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 2.0]).unwrap();
        assert_eq!(p.quaternion(), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(p.xyz(), [1.0, 2.0, 3.0]);
    }

    #[test]
    fn yaw_round_trips() {
        let p = Pose::from_xyz_yaw(0.0, 0.0, 0.0, 0.7);
        assert!((p.yaw() - 0.7).abs() < 1e-12);
        let q = p.quaternion();
        assert!((q[2] - (0.35f64).sin()).abs() < 1e-12);
    }
}
