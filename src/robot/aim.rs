//! Pointing a frame at a point: the joint values that turn a camera's forward axis (an
//! optical frame's z, a body frame's x) towards a target, as a robot looks at something with
//! its head.
//!
//! The joints moved are the revolute and continuous ones on the path from the root to the
//! frame that are not part of an arm (for a PR2: `head_pan_joint`, `head_tilt_joint`),
//! solved by damped Gauss-Newton on the direction error with a numeric Jacobian, within
//! limits.

use super::{Model, RobotError};
use crate::geometry::Pose;

/// The joints that can turn `link`: revolute or continuous joints between the root and it,
/// excluding `exclude` (an arm's joints).
pub fn aiming_joints(model: &Model, link: usize, exclude: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    let mut l = link;
    while let Some(j) = model.links()[l].parent_joint {
        let joint = &model.joints()[j];
        let turns = matches!(
            joint.kind,
            super::JointKind::Revolute | super::JointKind::Continuous
        );
        if turns && joint.mimic.is_none() && !exclude.contains(&j) {
            out.push(j);
        }
        l = joint.parent;
    }
    out.reverse();
    out
}

/// The angle between `link`'s `forward` axis and the direction from its origin to `target`.
fn off_axis(
    model: &Model,
    state: &[f64],
    base: &Pose,
    (link, forward): (usize, [f64; 3]),
    target: [f64; 3],
) -> f64 {
    let p = base.compose(&model.link_poses(state)[link]);
    let [ox, oy, oz] = p.xyz();
    let d = [target[0] - ox, target[1] - oy, target[2] - oz];
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if n < 1e-9 {
        return 0.0;
    }
    let z = p.isometry().rotation * nalgebra::Vector3::from(forward);
    ((z.x * d[0] + z.y * d[1] + z.z * d[2]) / n)
        .clamp(-1.0, 1.0)
        .acos()
}

/// A state with `joints` set so the axis `forward` of `link` (in the link's frame) points at
/// `target` (world frame; the model stands at `base`), as closely as their limits allow, and
/// the angle left over (radians).
pub fn aim(
    model: &Model,
    state: &[f64],
    base: &Pose,
    (link, forward): (usize, [f64; 3]),
    joints: &[usize],
    target: [f64; 3],
) -> Result<(Vec<f64>, f64), RobotError> {
    let link = (link, forward);
    if target.iter().any(|c| !c.is_finite()) {
        return Err(RobotError::BadRequest(format!(
            "the point to look at must be finite, got {target:?}"
        )));
    }
    let mut s = state.to_vec();
    let clamp = |k: usize, v: f64| match model.joints()[k].limits {
        Some(l) => v.clamp(l.lower, l.upper),
        None => v,
    };
    let mut err = off_axis(model, &s, base, link, target);
    let h = 1e-5;
    for _ in 0..50 {
        if err < 1e-4 {
            break;
        }
        // Gradient of the angle by central differences; a damped step down it, halved
        // until the angle drops.
        let grad: Vec<f64> = joints
            .iter()
            .map(|&k| {
                let mut a = s.clone();
                let mut b = s.clone();
                a[k] += h;
                b[k] -= h;
                (off_axis(model, &a, base, link, target) - off_axis(model, &b, base, link, target))
                    / (2.0 * h)
            })
            .collect();
        let g2: f64 = grad.iter().map(|g| g * g).sum();
        if g2 < 1e-12 {
            break;
        }
        let mut step = err / g2;
        let mut improved = false;
        for _ in 0..12 {
            let mut t = s.clone();
            for (i, &k) in joints.iter().enumerate() {
                t[k] = clamp(k, s[k] - step * grad[i]);
            }
            model.resolve_mimics(&mut t);
            let e = off_axis(model, &t, base, link, target);
            if e < err {
                s = t;
                err = e;
                improved = true;
                break;
            }
            step /= 2.0;
        }
        if !improved {
            break;
        }
    }
    Ok((s, err))
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::robot::{spatula_pr2, Description};

    #[test]
    fn the_head_turns_the_camera_onto_the_target() {
        let m = spatula_pr2();
        let d = Description::for_model(&m);
        let mut s = m.zero_state();
        for &(k, v) in &d.park {
            s[k] = v;
        }
        let cam = (
            m.link("wide_stereo_optical_frame").unwrap(),
            [0.0, 0.0, 1.0],
        );
        let arms: Vec<usize> = d.arms.iter().flat_map(|a| a.joints.clone()).collect();
        let joints = aiming_joints(&m, cam.0, &arms);
        assert_eq!(joints, d.head);
        let names: Vec<&str> = joints
            .iter()
            .map(|&k| m.joints()[k].name.as_str())
            .collect();
        assert_eq!(names, ["head_pan_joint", "head_tilt_joint"]);
        let base = Pose::from_xyz(0.5, 0.5, 0.0);
        for target in [[1.5, 0.2, 0.9], [0.5, 1.5, 0.5], [1.0, -0.5, 1.6]] {
            let before = off_axis(&m, &s, &base, cam, target);
            let (aimed, left) = aim(&m, &s, &base, cam, &joints, target).unwrap();
            assert!(before > 0.05, "{target:?} starts off axis");
            assert!(left < 1e-3, "{target:?}: {left} rad left");
            assert!((off_axis(&m, &aimed, &base, cam, target) - left).abs() < 1e-12);
            // Only the head moved.
            for (k, (a, b)) in s.iter().zip(&aimed).enumerate() {
                if !joints.contains(&k) {
                    assert_eq!(a, b, "{} moved", m.joints()[k].name);
                }
            }
        }
        assert!(aim(&m, &s, &base, cam, &joints, [f64::NAN, 0.0, 0.0]).is_err());
    }
}
