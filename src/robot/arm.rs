//! Arms: chains from a base link to a tool frame, discovered from a model or configured.

use super::error::RobotError;
use super::kinematics::Chain;
use super::model::Model;

/// An arm of a robot.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    /// Its name: `left`/`right` for `l_`/`r_` tool frames, else the tool frame's name.
    pub name: String,
    /// Link the arm is mounted on (the chain's base).
    pub base: usize,
    /// The tool frame (the chain's tip).
    pub tool: usize,
    /// Its free movable joints, base first.
    pub joints: Vec<usize>,
}

/// A branch with this many free joints is another arm.
const ARM_JOINTS: usize = 4;

/// Words that mark a tool frame in link names.
const TOOL_MARKS: &[&str] = &["tool_frame", "tool0", "ee_link", "end_effector", "tcp"];

impl Arm {
    /// The arm from `base` to `tool` (link names), named `name`.
    pub fn new(model: &Model, name: &str, base: &str, tool: &str) -> Result<Arm, RobotError> {
        let (b, t) = (model.link(base)?, model.link(tool)?);
        let chain = Chain::new(model, b, t)?;
        if chain.is_empty() {
            return Err(RobotError::BadRequest(format!(
                "no movable joint between `{base}` and `{tool}`: that is not an arm"
            )));
        }
        Ok(Arm {
            name: name.to_string(),
            base: b,
            tool: t,
            joints: chain.joints,
        })
    }

    /// The arm's kinematic chain.
    pub fn chain(&self, model: &Model) -> Chain {
        Chain::new(model, self.base, self.tool)
            .expect("an arm's chain was checked when it was made")
    }
}

/// The arms of a model: one per tool frame (a link whose name contains `tool_frame`,
/// `tool0`, `ee_link`, `end_effector` or `tcp`). Each arm runs from the tool frame up to
/// the first link where the tree branches into another moving part (a torso carrying two
/// arms and a head) or to the root, and must have at least one movable joint. Sorted by
/// name.
pub fn discover_arms(model: &Model) -> Vec<Arm> {
    let n = model.links().len();
    let free = |k: usize| {
        let j = &model.joints()[k];
        usize::from(j.kind.is_movable() && j.mimic.is_none())
    };
    // Free joints (movable, not mimic) in each link's subtree, bottom-up (links are
    // parent-first), and each link's child joints.
    let mut free_below = vec![0usize; n];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for i in (1..n).rev() {
        if let Some(k) = model.links()[i].parent_joint {
            let p = model.joints()[k].parent;
            free_below[p] += free_below[i] + free(k);
            children[p].push(k);
        }
    }
    let branch = |k: usize| free_below[model.joints()[k].child] + free(k);
    let mut arms = Vec::new();
    for (tool, link) in model.links().iter().enumerate() {
        if !TOOL_MARKS.iter().any(|m| link.name.contains(m)) {
            continue;
        }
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
        if let Ok(chain) = Chain::new(model, base, tool) {
            if chain.is_empty() {
                continue;
            }
            let name = if link.name.starts_with("l_") {
                "left".to_string()
            } else if link.name.starts_with("r_") {
                "right".to_string()
            } else {
                link.name.clone()
            };
            arms.push(Arm {
                name,
                base,
                tool,
                joints: chain.joints,
            });
        }
    }
    arms.sort_by(|a, b| a.name.cmp(&b.name));
    arms
}
