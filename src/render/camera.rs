//! Cameras: the pose of an optical frame (z forward, x right, y down) and intrinsics.

use nalgebra::{Matrix3, Point3, Rotation3, UnitQuaternion, Vector3};

use super::RenderError;
use crate::geometry::Pose;

/// Field of view, resolution and clipping planes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intrinsics {
    /// Horizontal field of view, radians (default 58°, a Kinect's).
    pub hfov: f64,
    /// Image width, pixels (default 160).
    pub width: u32,
    /// Image height, pixels (default 120).
    pub height: u32,
    /// Near clipping plane, metres along the optical axis (default 0.1).
    pub near: f64,
    /// Far clipping plane, metres along the optical axis (default 10).
    pub far: f64,
}

impl Default for Intrinsics {
    fn default() -> Self {
        Intrinsics {
            hfov: 58f64.to_radians(),
            width: 160,
            height: 120,
            near: 0.1,
            far: 10.0,
        }
    }
}

impl Intrinsics {
    /// Checks the numbers; the message names the bad one and what is accepted.
    pub fn validate(&self) -> Result<(), RenderError> {
        let bad = |m: String| Err(RenderError::BadCamera(m));
        if !(self.hfov.is_finite() && self.hfov > 0.0 && self.hfov < std::f64::consts::PI) {
            return bad(format!(
                "horizontal field of view {} rad; it must be between 0 and pi (e.g. 1.012 = 58 degrees)",
                self.hfov
            ));
        }
        if self.width == 0 || self.height == 0 || self.width > 8192 || self.height > 8192 {
            return bad(format!(
                "resolution {}x{}; width and height must be 1 to 8192 pixels",
                self.width, self.height
            ));
        }
        if !(self.near.is_finite() && self.near > 0.0) {
            return bad(format!(
                "near plane {}; it must be a positive distance in metres",
                self.near
            ));
        }
        if !(self.far.is_finite() && self.far > self.near) {
            return bad(format!(
                "far plane {} with near plane {}; far must be finite and greater than near",
                self.far, self.near
            ));
        }
        Ok(())
    }

    /// Focal length in pixels.
    pub fn focal(&self) -> f64 {
        self.width as f64 / 2.0 / (self.hfov / 2.0).tan()
    }

    /// Vertical field of view, radians.
    pub fn vfov(&self) -> f64 {
        2.0 * (self.height as f64 / 2.0 / self.focal()).atan()
    }
}

/// A camera in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Pose of the optical frame in the world: z forward, x right, y down.
    pub pose: Pose,
    /// Intrinsics.
    pub intrinsics: Intrinsics,
}

impl Camera {
    /// A camera; fails on bad intrinsics.
    pub fn new(pose: Pose, intrinsics: Intrinsics) -> Result<Camera, RenderError> {
        intrinsics.validate()?;
        Ok(Camera { pose, intrinsics })
    }

    /// The camera's origin in the world.
    pub fn origin(&self) -> [f64; 3] {
        self.pose.xyz()
    }

    /// The world direction (unit) of the ray through pixel coordinates `(u, v)`
    /// (continuous: the centre of pixel (i, j) is (i + 0.5, j + 0.5)).
    pub fn ray_direction(&self, u: f64, v: f64) -> [f64; 3] {
        self.ray_direction_with(self.intrinsics.focal(), u, v)
    }

    /// [`Camera::ray_direction`] with the focal length (pixels) already computed.
    pub fn ray_direction_with(&self, f: f64, u: f64, v: f64) -> [f64; 3] {
        let cx = self.intrinsics.width as f64 / 2.0;
        let cy = self.intrinsics.height as f64 / 2.0;
        let d = Vector3::new((u - cx) / f, (v - cy) / f, 1.0).normalize();
        let w = self.pose.isometry().rotation * d;
        [w.x, w.y, w.z]
    }

    /// Where a world point lands: `(u, v, depth)` with depth along the optical axis, or
    /// `None` when it is not in front of the camera.
    pub fn project(&self, p: [f64; 3]) -> Option<(f64, f64, f64)> {
        self.project_with(self.intrinsics.focal(), p)
    }

    /// [`Camera::project`] with the focal length (pixels) already computed.
    fn project_with(&self, f: f64, p: [f64; 3]) -> Option<(f64, f64, f64)> {
        let local = self
            .pose
            .isometry()
            .inverse_transform_point(&Point3::new(p[0], p[1], p[2]));
        if local.z <= 1e-9 {
            return None;
        }
        Some((
            self.intrinsics.width as f64 / 2.0 + f * local.x / local.z,
            self.intrinsics.height as f64 / 2.0 + f * local.y / local.z,
            local.z,
        ))
    }

    /// The same camera turned to look at `target`, image up towards world +z (the paper's
    /// re-aimed render). Straight up or down, image up is world +x.
    pub fn looking_at(&self, target: [f64; 3]) -> Camera {
        let [x, y, z] = self.origin();
        let forward = Vector3::new(target[0] - x, target[1] - y, target[2] - z);
        if forward.norm() < 1e-12 {
            return *self;
        }
        let zc = forward.normalize();
        let mut up = Vector3::z();
        if zc.cross(&up).norm() < 1e-6 {
            up = Vector3::x();
        }
        let xc = zc.cross(&up).normalize();
        let yc = zc.cross(&xc);
        let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[xc, yc, zc]));
        Camera {
            pose: Pose::from_isometry(nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::new(x, y, z),
                UnitQuaternion::from_rotation_matrix(&r),
            )),
            intrinsics: self.intrinsics,
        }
    }

    /// The pixel rectangle `[u0, u1) x [v0, v1)` covering the bounds `(lo, hi)`, or `None`
    /// when they are off screen, behind the camera or beyond the far plane. Boxes that
    /// straddle the camera plane cover the whole image.
    pub fn screen_box(&self, bounds: ([f64; 3], [f64; 3])) -> Option<(u32, u32, u32, u32)> {
        self.screen_box_and_depth(bounds).map(|(r, _)| r)
    }

    /// Whether anything inside the bounds `(lo, hi)` can show at a pixel of `rect` at a
    /// depth from `near` to `far`: false only when the box lies wholly outside one of the
    /// planes of that frustum (so no ray through the rectangle meets it in that range).
    pub fn box_may_show_in(
        &self,
        (lo, hi): ([f64; 3], [f64; 3]),
        rect: (u32, u32, u32, u32),
        (near, far): (f64, f64),
    ) -> bool {
        let f = self.intrinsics.focal();
        let (cx, cy) = (
            self.intrinsics.width as f64 / 2.0,
            self.intrinsics.height as f64 / 2.0,
        );
        let slope = |p: u32, c: f64| (p as f64 - c) / f;
        let (a0, a1) = (slope(rect.0, cx), slope(rect.2, cx));
        let (b0, b1) = (slope(rect.1, cy), slope(rect.3, cy));
        let iso = self.pose.isometry();
        let corners = (0..8).map(|k| {
            iso.inverse_transform_point(&Point3::new(
                if k & 1 == 0 { lo[0] } else { hi[0] },
                if k & 2 == 0 { lo[1] } else { hi[1] },
                if k & 4 == 0 { lo[2] } else { hi[2] },
            ))
        });
        // For each half-space of the frustum, does some corner lie inside it?
        let mut inside = [false; 6];
        for c in corners {
            let tests = [
                c.z >= near,
                c.z <= far,
                c.x - a0 * c.z >= 0.0,
                c.x - a1 * c.z <= 0.0,
                c.y - b0 * c.z >= 0.0,
                c.y - b1 * c.z <= 0.0,
            ];
            for (i, t) in inside.iter_mut().zip(tests) {
                *i |= t;
            }
        }
        inside.iter().all(|&i| i)
    }

    /// [`screen_box`](Self::screen_box) and the least depth of the bounds along the
    /// optical axis (0 for bounds that straddle the camera plane).
    pub fn screen_box_and_depth(
        &self,
        (lo, hi): ([f64; 3], [f64; 3]),
    ) -> Option<((u32, u32, u32, u32), f64)> {
        let (w, h) = (self.intrinsics.width as f64, self.intrinsics.height as f64);
        // One focal length for the eight corners (`tan` shows in visibility profiles).
        let f = self.intrinsics.focal();
        let mut umin = f64::INFINITY;
        let mut umax = f64::NEG_INFINITY;
        let mut vmin = f64::INFINITY;
        let mut vmax = f64::NEG_INFINITY;
        let mut in_front = 0;
        let mut nearest = f64::INFINITY;
        for k in 0..8 {
            let c = [
                if k & 1 == 0 { lo[0] } else { hi[0] },
                if k & 2 == 0 { lo[1] } else { hi[1] },
                if k & 4 == 0 { lo[2] } else { hi[2] },
            ];
            if let Some((u, v, d)) = self.project_with(f, c) {
                in_front += 1;
                nearest = nearest.min(d);
                umin = umin.min(u);
                umax = umax.max(u);
                vmin = vmin.min(v);
                vmax = vmax.max(v);
            }
        }
        if in_front == 0 || nearest > self.intrinsics.far {
            return None;
        }
        if in_front < 8 {
            return Some(((0, 0, self.intrinsics.width, self.intrinsics.height), 0.0));
        }
        let clamp = |x: f64, m: f64| x.clamp(0.0, m) as u32;
        let (u0, u1) = (clamp(umin.floor(), w), clamp(umax.ceil(), w));
        let (v0, v1) = (clamp(vmin.floor(), h), clamp(vmax.ceil(), h));
        if u0 >= u1 || v0 >= v1 {
            return None;
        }
        Some(((u0, v0, u1, v1), nearest))
    }
}

#[cfg(test)]
mod test {
    use super::*;

    fn along_x() -> Camera {
        Camera::new(Pose::identity(), Intrinsics::default())
            .unwrap()
            .looking_at([1.0, 0.0, 0.0])
    }

    #[test]
    fn looking_along_x_puts_right_at_minus_y_and_down_at_minus_z() {
        let c = along_x();
        let r = c.pose.isometry().rotation;
        assert!((r * Vector3::x() - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
        assert!((r * Vector3::y() - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
        let (u, v, d) = c.project([2.0, 0.0, 0.0]).unwrap();
        assert!((u - 80.0).abs() < 1e-9 && (v - 60.0).abs() < 1e-9 && (d - 2.0).abs() < 1e-12);
        // A point to the left (+y) and up (+z) lands left of and above the centre.
        let (u, v, _) = c.project([2.0, 0.5, 0.5]).unwrap();
        assert!(u < 80.0 && v < 60.0);
        assert!(c.project([-1.0, 0.0, 0.0]).is_none());
    }

    #[test]
    fn rays_go_through_the_pixels_they_project_to() {
        let c = along_x();
        let d = c.ray_direction(30.5, 90.5);
        let p = [3.0 * d[0], 3.0 * d[1], 3.0 * d[2]];
        let (u, v, _) = c.project(p).unwrap();
        assert!((u - 30.5).abs() < 1e-9 && (v - 90.5).abs() < 1e-9);
    }

    #[test]
    fn bad_intrinsics_are_errors() {
        let bad = [
            Intrinsics {
                hfov: 0.0,
                ..Intrinsics::default()
            },
            Intrinsics {
                width: 0,
                ..Intrinsics::default()
            },
            Intrinsics {
                near: 2.0,
                far: 1.0,
                ..Intrinsics::default()
            },
            Intrinsics {
                near: f64::NAN,
                ..Intrinsics::default()
            },
        ];
        for i in bad {
            assert!(Camera::new(Pose::identity(), i).is_err(), "{i:?}");
        }
    }

    #[test]
    fn screen_boxes() {
        let c = along_x();
        let b = c.screen_box(([1.9, -0.1, -0.1], [2.1, 0.1, 0.1])).unwrap();
        assert!(b.0 < 80 && b.2 > 80 && b.1 < 60 && b.3 > 60);
        assert!(c
            .screen_box(([-2.1, -0.1, -0.1], [-1.9, 0.1, 0.1]))
            .is_none());
        assert!(c
            .screen_box(([20.0, -0.1, -0.1], [20.1, 0.1, 0.1]))
            .is_none());
    }
}
