//! The costmaps location searches drew their candidates from, kept while a session records
//! them (`spatula render` draws one picture each).

use std::sync::Arc;

use super::chain::{Chain, SAME_WORLD};
use super::description::{Designator, Value};
use crate::costmap::Costmap;
use crate::world::{Pose, World};

/// The costmap a location designator's search drew its candidates from.
#[derive(Clone, Debug)]
pub struct RecordedCostmap {
    /// The designator, as written.
    pub description: String,
    /// The world it was built in.
    pub world: World,
    /// The costmap.
    pub map: Arc<Costmap>,
    /// The solutions the designator's chain had when the record was read.
    pub solutions: Vec<Pose>,
    /// The chain, to read its solutions later.
    chain: Arc<Chain<Value>>,
}

/// The costmaps kept, in the order the searches began: one per designator chain and world
/// (a `next-solution` in the same world draws from the same costmap).
#[derive(Clone, Debug, Default)]
pub struct CostmapRecord {
    kept: Vec<RecordedCostmap>,
}

impl CostmapRecord {
    /// Keeps `map`, which `d` searches `world` with, unless its chain already has one for
    /// that world.
    pub fn keep(&mut self, d: &Designator, world: &World, map: &Arc<Costmap>) {
        let seen = self
            .kept
            .iter()
            .any(|r| Arc::ptr_eq(&r.chain, d.chain()) && r.world.similar(world, SAME_WORLD));
        if !seen {
            self.kept.push(RecordedCostmap {
                description: d.description(),
                world: world.clone(),
                map: map.clone(),
                solutions: Vec::new(),
                chain: d.chain().clone(),
            });
        }
    }

    /// The costmaps kept, each with the solutions its chain has found by now.
    pub fn read(&self) -> Vec<RecordedCostmap> {
        let mut out = self.kept.clone();
        for r in &mut out {
            r.solutions = r
                .chain
                .lock()
                .solutions
                .iter()
                .filter_map(|v| match v {
                    Value::Pose(p) => Some(*p),
                    _ => None,
                })
                .collect();
        }
        out
    }
}
