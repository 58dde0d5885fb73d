//! Kinematic chains: the joints from a base link to a tip link, their forward kinematics
//! and their geometric Jacobian, for inverse kinematics.

use super::error::RobotError;
use super::model::{joint_motion, JointKind, Model};
use crate::geometry::Pose;

/// How far joint `k` can move its child from its parent's origin: the length of its
/// origin's offset plus, for a prismatic joint, its travel.
fn segment_reach(model: &Model, k: usize) -> f64 {
    let j = &model.joints()[k];
    let [x, y, z] = j.origin.xyz();
    let travel = match (j.kind, j.limits) {
        (JointKind::Prismatic, Some(l)) => l.lower.abs().max(l.upper.abs()),
        _ => 0.0,
    };
    (x * x + y * y + z * z).sqrt() + travel
}

/// One step of a chain: a joint's fixed origin, then its motion.
#[derive(Clone, Debug)]
struct Segment {
    joint: usize,
    /// Index into the chain's variables, or `None` for a joint held at its current value.
    variable: Option<usize>,
}

/// The joints between a base link and a tip link, base first.
#[derive(Clone, Debug)]
pub struct Chain {
    /// Base link index.
    pub base: usize,
    /// Tip link index (a tool frame).
    pub tip: usize,
    /// The chain's free movable joints, base first: the variables of IK.
    pub joints: Vec<usize>,
    segments: Vec<Segment>,
}

impl Chain {
    /// The chain from `base` up to `tip`. Fails when `base` is not an ancestor of `tip`.
    /// Fixed joints and mimic joints on the way are held at their current values.
    pub fn new(model: &Model, base: usize, tip: usize) -> Result<Chain, RobotError> {
        let mut path = Vec::new();
        let mut link = tip;
        while link != base {
            let Some(k) = model.links()[link].parent_joint else {
                return Err(RobotError::BadRequest(format!(
                    "link `{}` is not between `{}` and the root: no chain from `{}` to `{}`",
                    model.links()[base].name,
                    model.links()[tip].name,
                    model.links()[base].name,
                    model.links()[tip].name
                )));
            };
            path.push(k);
            link = model.joints()[k].parent;
        }
        path.reverse();
        let mut joints = Vec::new();
        let segments = path
            .into_iter()
            .map(|k| {
                let j = &model.joints()[k];
                let variable = (j.kind.is_movable() && j.mimic.is_none()).then(|| {
                    joints.push(k);
                    joints.len() - 1
                });
                Segment { joint: k, variable }
            })
            .collect();
        Ok(Chain {
            base,
            tip,
            joints,
            segments,
        })
    }

    /// Prepends the movable joint above the base (a torso), making it the first variable.
    /// Fails when the base's parent joint does not move.
    pub fn with_joint_above(&self, model: &Model) -> Result<Chain, RobotError> {
        let Some(k) = model.links()[self.base].parent_joint else {
            return Err(RobotError::BadRequest(format!(
                "link `{}` is the root: there is no joint above it",
                model.links()[self.base].name
            )));
        };
        let j = &model.joints()[k];
        if !(j.kind.is_movable() && j.mimic.is_none()) {
            return Err(RobotError::BadRequest(format!(
                "joint `{}` above `{}` does not move",
                j.name,
                model.links()[self.base].name
            )));
        }
        let mut c = Chain::new(model, j.parent, self.tip)?;
        c.base = j.parent;
        Ok(c)
    }

    /// An upper bound on how far the tip can be from the base frame's origin, metres: the
    /// sum of every joint origin's offset plus the travel of prismatic joints.
    pub fn max_reach(&self, model: &Model) -> f64 {
        self.segments
            .iter()
            .map(|s| segment_reach(model, s.joint))
            .sum()
    }

    /// The chain's first free joint (an arm's shoulder) and an upper bound on how far the
    /// tip can be from that joint's origin, metres (the offsets of the joints after it plus
    /// prismatic travel). `None` for a chain without free joints.
    pub fn shoulder_reach(&self, model: &Model) -> Option<(usize, f64)> {
        let first = self.segments.iter().position(|s| s.variable.is_some())?;
        let k = self.segments[first].joint;
        let own = match (model.joints()[k].kind, model.joints()[k].limits) {
            (JointKind::Prismatic, Some(l)) => l.lower.abs().max(l.upper.abs()),
            _ => 0.0,
        };
        let rest: f64 = self.segments[first + 1..]
            .iter()
            .map(|s| segment_reach(model, s.joint))
            .sum();
        Some((k, own + rest))
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.joints.len()
    }

    /// True for a chain without variables.
    pub fn is_empty(&self) -> bool {
        self.joints.is_empty()
    }

    /// Limits of each variable; continuous joints get `[-pi, pi]` for sampling and no
    /// clamping (`None`).
    pub fn limits(&self, model: &Model) -> Vec<Option<(f64, f64)>> {
        self.joints
            .iter()
            .map(|&k| model.joints()[k].limits.map(|l| (l.lower, l.upper)))
            .collect()
    }

    /// Pose of the tip in the world, given the base's world pose, the variables `q` and the
    /// full joint state `state` (for the held joints).
    pub fn tip_pose(&self, model: &Model, base: &Pose, q: &[f64], state: &[f64]) -> Pose {
        let mut p = *base;
        for s in &self.segments {
            let j = &model.joints()[s.joint];
            let value = s.variable.map_or(state[s.joint], |v| q[v]);
            p = p.compose(&j.origin).compose(&joint_motion(j, value));
        }
        p
    }

    /// Tip pose and the geometric Jacobian: for each variable, the 6-vector
    /// `[linear; angular]` of the tip's velocity per unit joint velocity, world frame.
    pub fn jacobian(
        &self,
        model: &Model,
        base: &Pose,
        q: &[f64],
        state: &[f64],
    ) -> (Pose, Vec<[f64; 6]>) {
        let mut p = *base;
        // (kind, world axis, world point on the axis) per variable.
        let mut axes: Vec<(JointKind, nalgebra::Vector3<f64>, nalgebra::Vector3<f64>)> =
            Vec::with_capacity(self.joints.len());
        for s in &self.segments {
            let j = &model.joints()[s.joint];
            let frame = p.compose(&j.origin);
            let value = s.variable.map_or(state[s.joint], |v| q[v]);
            if s.variable.is_some() {
                let iso = frame.isometry();
                let axis = iso.rotation * nalgebra::Vector3::new(j.axis[0], j.axis[1], j.axis[2]);
                axes.push((j.kind, axis, iso.translation.vector));
            }
            p = frame.compose(&joint_motion(j, value));
        }
        let tip = p.isometry().translation.vector;
        let columns = axes
            .into_iter()
            .map(|(kind, axis, at)| match kind {
                JointKind::Prismatic => [axis.x, axis.y, axis.z, 0.0, 0.0, 0.0],
                _ => {
                    let v = axis.cross(&(tip - at));
                    [v.x, v.y, v.z, axis.x, axis.y, axis.z]
                }
            })
            .collect();
        (p, columns)
    }
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::robot::{parse_urdf, UrdfOptions};

    const PLANAR: &str = r#"<robot name="planar">
      <link name="base"/><link name="a"/><link name="b"/><link name="tool"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="t" type="fixed"><parent link="b"/><child link="tool"/><origin xyz="1 0 0"/></joint>
    </robot>"#;

    #[test]
    fn jacobian_matches_finite_differences() {
        let m = parse_urdf(PLANAR, None, "planar", &UrdfOptions::default()).unwrap();
        let c = Chain::new(&m, 0, m.link("tool").unwrap()).unwrap();
        assert_eq!(c.len(), 2);
        let state = m.zero_state();
        let q = [0.3, -0.7];
        let (tip, jac) = c.jacobian(&m, &Pose::identity(), &q, &state);
        // By hand: tip = (cos q1 + cos(q1+q2), sin q1 + sin(q1+q2), 0).
        let [x, y, _] = tip.xyz();
        assert!((x - (0.3f64.cos() + (-0.4f64).cos())).abs() < 1e-12);
        assert!((y - (0.3f64.sin() + (-0.4f64).sin())).abs() < 1e-12);
        for (i, col) in jac.iter().enumerate() {
            let mut dq = q;
            dq[i] += 1e-7;
            let moved = c.tip_pose(&m, &Pose::identity(), &dq, &state).xyz();
            for a in 0..3 {
                let numeric = (moved[a] - tip.xyz()[a]) / 1e-7;
                assert!((numeric - col[a]).abs() < 1e-5, "var {i} axis {a}");
            }
            assert!((col[5] - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn a_chain_needs_an_ancestor() {
        let m = parse_urdf(PLANAR, None, "planar", &UrdfOptions::default()).unwrap();
        let e = Chain::new(&m, m.link("tool").unwrap(), 0).unwrap_err();
        assert!(
            e.to_string().contains("no chain from `tool` to `base`"),
            "{e}"
        );
    }
}
