//! Inverse kinematics: damped least squares on a [`Chain`], joint limits respected, with
//! seeded random restarts.
//!
//! Each iteration solves `(J Jᵀ + λ² I) y = e`, steps `Δq = Jᵀ y` (at most
//! [`IkParams::max_step`] radians or metres per joint), and clamps to the limits
//! (continuous joints are not clamped). The error `e` is the position error (metres) and
//! the orientation error as a rotation vector (radians), weighted by
//! [`IkParams::orientation_weight`]. The first attempt starts from the given joint values;
//! each restart draws every variable uniformly within its limits (`[-pi, pi]` for
//! continuous joints) from a generator seeded with [`IkParams::seed`], so results are
//! reproducible.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

use super::error::RobotError;
use super::kinematics::Chain;
use super::model::Model;
use crate::geometry::Pose;

/// Parameters of the solver. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkParams {
    /// Iterations per attempt (default 100).
    pub max_iterations: usize,
    /// Random restarts after the first attempt (default 4).
    pub restarts: usize,
    /// An attempt stops once the weighted error is below this (default 1e-4).
    pub convergence: f64,
    /// A solution must be this close in position, metres (default 0.005).
    pub position_tolerance: f64,
    /// ... and in orientation, radians (default 0.05; infinite: the orientation is aimed
    /// for but not checked, SCENE.md § 9.3's `reachable`).
    pub orientation_tolerance: f64,
    /// Weight of the orientation error against the position error (default 0.5); 0 solves for
    /// position only (and ignores `orientation_tolerance`).
    pub orientation_weight: f64,
    /// Damping λ (default 0.05).
    pub damping: f64,
    /// Largest change of one joint per iteration, radians or metres (default 0.4).
    pub max_step: f64,
    /// An attempt gives up when its error has not dropped by 1 % over this many iterations
    /// (default 12).
    pub patience: usize,
    /// Seed of the restarts (default 0).
    pub seed: u64,
}

impl Default for IkParams {
    fn default() -> Self {
        IkParams {
            max_iterations: 100,
            restarts: 4,
            convergence: 1e-4,
            position_tolerance: 0.005,
            orientation_tolerance: 0.05,
            orientation_weight: 0.5,
            damping: 0.05,
            max_step: 0.4,
            patience: 12,
            seed: 0,
        }
    }
}

/// What an IK request found: a solution or the closest attempt.
#[derive(Clone, Debug, PartialEq)]
pub struct IkResult {
    /// The chain's variables, base first.
    pub q: Vec<f64>,
    /// Distance of the tip from the target, metres.
    pub position_error: f64,
    /// Angle between the tip's and the target's orientation, radians.
    pub orientation_error: f64,
    /// Whether the errors are within the tolerances.
    pub success: bool,
    /// Which attempt produced it (0 = from the given start).
    pub attempt: usize,
    /// Iterations used in all attempts.
    pub iterations: usize,
}

/// Solves IK for `chain` so that its tip reaches `target` (world frame).
///
/// `base` is the world pose of the chain's base link, `state` the full joint state (for
/// joints held fixed), `start` the chain variables to begin from. Fails only on a bad
/// request (a non-finite target, a start of the wrong length); an unreachable target is a
/// result with `success == false` holding the closest attempt.
pub fn solve(
    model: &Model,
    chain: &Chain,
    base: &Pose,
    target: &Pose,
    state: &[f64],
    start: &[f64],
    params: &IkParams,
) -> Result<IkResult, RobotError> {
    if start.len() != chain.len() {
        return Err(RobotError::BadRequest(format!(
            "IK start has {} values; the chain has {} joints",
            start.len(),
            chain.len()
        )));
    }
    if !target
        .xyz()
        .iter()
        .chain(target.quaternion().iter())
        .all(|v| v.is_finite())
    {
        return Err(RobotError::BadRequest(format!(
            "IK target {target} is not finite"
        )));
    }
    let limits = chain.limits(model);
    let mut rng = Pcg64::seed_from_u64(params.seed);
    let mut best: Option<IkResult> = None;
    let mut iterations = 0;
    for attempt in 0..=params.restarts {
        let q0: Vec<f64> = if attempt == 0 {
            start.to_vec()
        } else {
            random_configuration(&limits, &mut rng)
        };
        let r = descend(model, chain, base, target, state, q0, &limits, params);
        iterations += r.iterations;
        let better = best
            .as_ref()
            .is_none_or(|b| score(&r, params) < score(b, params));
        let success = r.success;
        if better {
            best = Some(IkResult { attempt, ..r });
        }
        if success {
            break;
        }
    }
    let mut best = best.expect("at least one attempt");
    best.iterations = iterations;
    Ok(best)
}

/// Joint values drawn uniformly within `limits` (`[-pi, pi]` for continuous joints).
pub fn random_configuration(limits: &[Option<(f64, f64)>], rng: &mut impl Rng) -> Vec<f64> {
    limits
        .iter()
        .map(|l| match l {
            Some((lo, hi)) => rng.random_range(*lo..=*hi),
            None => rng.random_range(-std::f64::consts::PI..=std::f64::consts::PI),
        })
        .collect()
}

fn score(r: &IkResult, params: &IkParams) -> f64 {
    r.position_error + params.orientation_weight * r.orientation_error
}

#[allow(clippy::too_many_arguments)]
fn descend(
    model: &Model,
    chain: &Chain,
    base: &Pose,
    target: &Pose,
    state: &[f64],
    mut q: Vec<f64>,
    limits: &[Option<(f64, f64)>],
    params: &IkParams,
) -> IkResult {
    let w = params.orientation_weight;
    let lambda2 = params.damping * params.damping;
    let t_pos = target.isometry().translation.vector;
    let t_rot = target.isometry().rotation;
    let mut iterations = 0;
    let errors = |tip: &Pose| {
        let dp = t_pos - tip.isometry().translation.vector;
        let dr = (t_rot * tip.isometry().rotation.inverse()).scaled_axis();
        (dp, dr)
    };
    for (k, lim) in limits.iter().enumerate() {
        if let Some((lo, hi)) = lim {
            q[k] = q[k].clamp(*lo, *hi);
        }
    }
    let mut best = f64::INFINITY;
    let mut since_best = 0;
    loop {
        let (tip, jac) = chain.jacobian(model, base, &q, state);
        let (dp, dr) = errors(&tip);
        let e = nalgebra::Vector6::new(dp.x, dp.y, dp.z, w * dr.x, w * dr.y, w * dr.z);
        let norm = e.norm();
        if norm < best * 0.99 {
            best = norm;
            since_best = 0;
        } else {
            since_best += 1;
        }
        // Stuck in a local minimum or against the limits: restarting is the better bet.
        let stuck = since_best > params.patience;
        if norm < params.convergence || iterations >= params.max_iterations || stuck {
            let position_error = dp.norm();
            let orientation_error = dr.norm();
            let success = position_error <= params.position_tolerance
                && (w == 0.0 || orientation_error <= params.orientation_tolerance);
            return IkResult {
                q,
                position_error,
                orientation_error,
                success,
                attempt: 0,
                iterations,
            };
        }
        iterations += 1;
        // A = J Jᵀ + λ² I, with the angular rows weighted.
        let mut a = nalgebra::Matrix6::<f64>::identity() * lambda2;
        let cols: Vec<nalgebra::Vector6<f64>> = jac
            .iter()
            .map(|c| nalgebra::Vector6::new(c[0], c[1], c[2], w * c[3], w * c[4], w * c[5]))
            .collect();
        for c in &cols {
            a += c * c.transpose();
        }
        let y = match a.cholesky() {
            Some(ch) => ch.solve(&e),
            None => break_out(),
        };
        for (k, c) in cols.iter().enumerate() {
            let mut step = c.dot(&y);
            step = step.clamp(-params.max_step, params.max_step);
            q[k] += step;
            if let Some((lo, hi)) = limits[k] {
                q[k] = q[k].clamp(lo, hi);
            }
        }
    }
}

/// `J Jᵀ + λ² I` is positive definite for λ > 0; a zero λ with a singular Jacobian is the
/// only way here, and then no step is taken.
fn break_out() -> nalgebra::Vector6<f64> {
    nalgebra::Vector6::zeros()
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::robot::{parse_urdf, UrdfOptions};

    const THREE: &str = r#"<robot name="three">
      <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="tool"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.5 0 0"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="t" type="fixed"><parent link="c"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
    </robot>"#;

    #[test]
    fn reaches_a_planar_target_with_orientation_and_respects_limits() {
        let m = parse_urdf(THREE, None, "three", &UrdfOptions::default()).unwrap();
        let c = Chain::new(&m, 0, m.link("tool").unwrap()).unwrap();
        let state = m.zero_state();
        let target = Pose::from_xyz_yaw(0.6, 0.5, 0.0, 1.0);
        let r = solve(
            &m,
            &c,
            &Pose::identity(),
            &target,
            &state,
            &[0.0; 3],
            &IkParams::default(),
        )
        .unwrap();
        assert!(r.success, "{r:?}");
        let reached = c.tip_pose(&m, &Pose::identity(), &r.q, &state);
        assert!(reached.distance(&target) < 1e-3 && reached.angle_to(&target) < 1e-2);
        assert!(r.q.iter().all(|v| (-3.0..=3.0).contains(v)));
    }

    #[test]
    fn an_out_of_reach_target_fails_with_the_closest_attempt() {
        let m = parse_urdf(THREE, None, "three", &UrdfOptions::default()).unwrap();
        let c = Chain::new(&m, 0, m.link("tool").unwrap()).unwrap();
        let state = m.zero_state();
        let target = Pose::from_xyz(3.0, 0.0, 0.0);
        let r = solve(
            &m,
            &c,
            &Pose::identity(),
            &target,
            &state,
            &[0.0; 3],
            &IkParams::default(),
        )
        .unwrap();
        assert!(!r.success);
        assert!((r.position_error - 1.8).abs() < 1e-3, "{r:?}");
    }

    #[test]
    fn the_same_seed_gives_the_same_answer() {
        let m = parse_urdf(THREE, None, "three", &UrdfOptions::default()).unwrap();
        let c = Chain::new(&m, 0, m.link("tool").unwrap()).unwrap();
        let state = m.zero_state();
        let target = Pose::from_xyz_yaw(-0.4, -0.6, 0.0, 2.5);
        let p = IkParams {
            seed: 9,
            ..IkParams::default()
        };
        let a = solve(
            &m,
            &c,
            &Pose::identity(),
            &target,
            &state,
            &[2.9, 2.9, 2.9],
            &p,
        )
        .unwrap();
        let b = solve(
            &m,
            &c,
            &Pose::identity(),
            &target,
            &state,
            &[2.9, 2.9, 2.9],
            &p,
        )
        .unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn a_nan_target_is_an_error() {
        let m = parse_urdf(THREE, None, "three", &UrdfOptions::default()).unwrap();
        let c = Chain::new(&m, 0, m.link("tool").unwrap()).unwrap();
        let bad = Pose::from_isometry(nalgebra::Isometry3::translation(f64::NAN, 0.0, 0.0));
        let e = solve(
            &m,
            &c,
            &Pose::identity(),
            &bad,
            &m.zero_state(),
            &[0.0; 3],
            &IkParams::default(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("not finite"), "{e}");
    }
}
