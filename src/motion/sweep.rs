//! What shapes moving through one world value's collision scene would hit: the scene, the
//! parts a motion may touch (the robot itself, what it carries, the floor it drives on), and
//! the test at one placement of the moving shapes.

use std::sync::Arc;

use parry3d::math::Pose as PPose;
use parry3d::shape::SharedShape;

use crate::physics::{CollisionScene, ContactParams};
use crate::world::{Entity, World};

/// Shapes placed in the world frame.
pub(crate) type Placed = Vec<(SharedShape, PPose)>;

pub(crate) struct Sweep {
    pub scene: Arc<CollisionScene>,
    /// Per scene part: true for parts a motion may touch.
    skip: Vec<bool>,
    pub contact: ContactParams,
}

impl Sweep {
    /// The scene of `w`, skipping the parts of `objects` (by index) and of `entities`.
    pub fn new(w: &World, objects: &[usize], entities: &[Entity], contact: ContactParams) -> Sweep {
        let scene = CollisionScene::of(w);
        let mut skip = vec![false; scene.len()];
        for &i in objects {
            for p in scene.object_parts(i) {
                skip[p] = true;
            }
        }
        for &e in entities {
            for p in scene.entity_parts(e) {
                skip[p] = true;
            }
        }
        Sweep {
            scene,
            skip,
            contact,
        }
    }

    /// Also skip what `e` stands for.
    pub fn skip_entity(&mut self, e: Entity) {
        for p in self.scene.entity_parts(e) {
            self.skip[p] = true;
        }
    }

    pub fn skipped(&self, p: usize) -> bool {
        self.skip[p]
    }

    /// The shapes of scene parts `parts`, as they are placed in the world.
    pub fn shapes_of(&self, parts: impl IntoIterator<Item = usize>) -> Placed {
        parts
            .into_iter()
            .flat_map(|p| self.scene.parts[p].shapes.iter().cloned())
            .collect()
    }

    /// The entities `placed` would touch, in world order, none of them skipped.
    pub fn hits(&self, placed: &[(SharedShape, PPose)]) -> Vec<Entity> {
        let parts = self
            .scene
            .parts_touching_shapes(placed, |q| self.skip[q], &self.contact);
        let mut out: Vec<Entity> = parts
            .into_iter()
            .map(|q| self.scene.part_entity(q))
            .collect();
        out.sort();
        out.dedup();
        out
    }
}

/// `shapes` moved rigidly by `delta` (applied in the world frame).
pub(crate) fn moved(shapes: &[(SharedShape, PPose)], delta: &PPose) -> Placed {
    shapes
        .iter()
        .map(|(s, p)| (s.clone(), *delta * *p))
        .collect()
}

/// Names of entities, in the order given.
pub(crate) fn names(w: &World, es: &[Entity]) -> Vec<String> {
    es.iter().map(|&e| w.entity_name(e)).collect()
}
