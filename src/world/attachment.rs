//! What holds what: an object attached to a holder (a robot carrying it, a tray with its
//! load) moves with the holder whenever the holder is moved ([`World::move_objects`]),
//! rigidly, keeping the pose it had relative to the holder. Joint motions do not move it.
//! Attachments are part of the world value: copied with it, compared by `same_value`,
//! dropped with either object by `retract`. They are what a base path and a `(to reach)`
//! location's path check move along with the robot.

use std::sync::Arc;

use super::{World, WorldError};

impl World {
    /// A new world where `holder` holds `object`. Fails, changing nothing, when either is
    /// unknown, when they are the same, when `object` is held already (by another holder:
    /// detach it first) or when `object` holds `holder`, directly or through others.
    pub fn attach(&self, object: &str, holder: &str) -> Result<World, WorldError> {
        self.object(object)?;
        self.object(holder)?;
        if object == holder {
            return Err(WorldError::BadAttachment(format!(
                "`{object}` cannot hold itself"
            )));
        }
        match self.holder(object) {
            Some(h) if h == holder => return Ok(self.clone()),
            Some(h) => {
                return Err(WorldError::BadAttachment(format!(
                    "`{object}` is held by `{h}` already; detach it first"
                )))
            }
            None => {}
        }
        if self.attached_to(object).iter().any(|o| o == holder) {
            return Err(WorldError::BadAttachment(format!(
                "`{object}` holds `{holder}`, so `{holder}` cannot hold it"
            )));
        }
        let mut pairs = self.attached_pairs().to_vec();
        pairs.push((Arc::from(object), Arc::from(holder)));
        Ok(self.with_attached(pairs))
    }

    /// A new world where nothing holds `object` (what it holds stays attached to it). An
    /// object nothing holds is no error; an unknown one is.
    pub fn detach(&self, object: &str) -> Result<World, WorldError> {
        self.object(object)?;
        if self.holder(object).is_none() {
            return Ok(self.clone());
        }
        let pairs = self
            .attached_pairs()
            .iter()
            .filter(|(o, _)| &**o != object)
            .cloned()
            .collect();
        Ok(self.with_attached(pairs))
    }

    /// What holds `object`, if anything.
    pub fn holder(&self, object: &str) -> Option<&str> {
        self.attached_pairs()
            .iter()
            .find(|(o, _)| &**o == object)
            .map(|(_, h)| &**h)
    }

    /// Everything that moves with `holder`: what it holds, what those hold, and so on, in
    /// the order they were attached. Empty for an unknown name.
    pub fn attached_to(&self, holder: &str) -> Vec<String> {
        let mut found: Vec<String> = Vec::new();
        let mut frontier = vec![holder.to_string()];
        while let Some(h) = frontier.pop() {
            for (o, by) in self.attached_pairs() {
                if **by == *h && !found.iter().any(|f| **f == **o) && **o != *holder {
                    found.push(o.to_string());
                    frontier.push(o.to_string());
                }
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use crate::world::{kitchen_world, Pose};

    #[test]
    fn what_a_robot_holds_moves_with_it_and_keeps_its_offset() {
        let w = kitchen_world();
        let cup = w.pose("cup-1").unwrap();
        let robot = w.pose("pr2").unwrap();
        let held = w.attach("cup-1", "pr2").unwrap();
        let goal = Pose::from_xyz_yaw(0.5, -0.5, 0.0, 1.0);
        let moved = held.move_object("pr2", goal).unwrap();
        let offset = robot.isometry().inverse() * cup.isometry();
        let expected = goal.compose(&Pose::from_isometry(offset));
        let now = moved.pose("cup-1").unwrap();
        assert!(now.distance(&expected) < 1e-12 && now.angle_to(&expected) < 1e-12);
        // Not attached: the cup stays.
        let alone = w.move_object("pr2", goal).unwrap();
        assert_eq!(alone.pose("cup-1").unwrap(), cup);
        // Moved explicitly as well: its own pose wins.
        let both = held.move_objects(&[("pr2", goal), ("cup-1", cup)]).unwrap();
        assert_eq!(both.pose("cup-1").unwrap(), cup);
    }

    #[test]
    fn a_load_rides_with_what_carries_it() {
        let w = kitchen_world()
            .attach("cup-1", "pr2")
            .unwrap()
            .attach("spatula-1", "cup-1")
            .unwrap();
        assert_eq!(w.attached_to("pr2"), vec!["cup-1", "spatula-1"]);
        assert_eq!(w.attached_to("cup-1"), vec!["spatula-1"]);
        assert_eq!(w.holder("spatula-1"), Some("cup-1"));
        let d = w.detach("cup-1").unwrap();
        assert!(d.attached_to("pr2").is_empty());
        assert_eq!(d.attached_to("cup-1"), vec!["spatula-1"]);
        assert!(!w.same_value(&d));
        assert!(w.retract("cup-1").unwrap().attached_to("pr2").is_empty());
    }

    #[test]
    fn bad_attachments_are_refused_and_change_nothing() {
        let w = kitchen_world().attach("cup-1", "pr2").unwrap();
        let before = w.snapshot();
        let msg = |r: Result<_, crate::world::WorldError>| r.err().unwrap().to_string();
        assert!(msg(w.attach("cup-1", "cup-1")).contains("cannot hold itself"));
        assert!(msg(w.attach("cup-1", "spatula-1")).contains("held by `pr2` already"));
        assert!(msg(w.attach("pr2", "cup-1")).contains("`pr2` holds `cup-1`"));
        assert!(msg(w.attach("cup-9", "pr2")).contains("no object `cup-9`"));
        assert!(msg(w.detach("cup-9")).contains("no object `cup-9`"));
        assert_eq!(w.snapshot(), before);
        // Attaching again to the same holder is no change.
        assert!(w.attach("cup-1", "pr2").unwrap().same_value(&w));
    }
}
