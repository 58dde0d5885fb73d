//! What holds what: an object attached to a holder (a robot carrying it, a tray with its
//! load) moves with the holder whenever the holder is moved ([`World::move_objects`]),
//! rigidly, keeping the pose it had relative to the holder. Joint motions do not move it.
//! A robot holds an object in one of its arms ([`World::attach_in_arm`]): that arm is busy
//! and is the one that must reach wherever the object goes. Attachments are part of the
//! world value: copied with it, compared by `same_value`, dropped with either object by
//! `retract`. They are what a base path and a `(to reach)` location's path check move
//! along with the robot.

use std::sync::Arc;

use super::object::Attachment;
use super::{World, WorldError};

impl World {
    /// A new world where `holder` holds `object` (as a tray holds its load). Fails,
    /// changing nothing, when either is unknown, when they are the same, when `object` is
    /// held already (by another holder: detach it first) or when `object` holds `holder`,
    /// directly or through others.
    pub fn attach(&self, object: &str, holder: &str) -> Result<World, WorldError> {
        self.attach_with(object, holder, None)
    }

    /// A new world where the robot `holder` holds `object` in its arm `arm`. Fails as
    /// [`World::attach`] does, and when `holder` has no arm of that name or the arm holds
    /// something else already.
    pub fn attach_in_arm(
        &self,
        object: &str,
        holder: &str,
        arm: &str,
    ) -> Result<World, WorldError> {
        let names = |arms: &[crate::robot::Arm]| {
            arms.iter()
                .map(|a| a.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        match self.object(holder)?.articulation() {
            None => {
                return Err(WorldError::BadAttachment(format!(
                    "`{holder}` has no arms to hold `{object}` in; say (attach world {object} {holder})"
                )))
            }
            Some(a) if !a.arms().iter().any(|x| x.name == arm) => {
                return Err(WorldError::BadAttachment(format!(
                    "`{holder}` has no arm `{arm}`; its arms: {}",
                    if a.arms().is_empty() { "none".to_string() } else { names(a.arms()) }
                )))
            }
            Some(_) => {}
        }
        if let Some(other) = self
            .attachments()
            .iter()
            .find(|x| &*x.holder == holder && x.arm.as_deref() == Some(arm) && &*x.object != object)
        {
            return Err(WorldError::BadAttachment(format!(
                "the {arm} arm of `{holder}` holds `{}` already",
                other.object
            )));
        }
        self.attach_with(object, holder, Some(arm))
    }

    fn attach_with(
        &self,
        object: &str,
        holder: &str,
        arm: Option<&str>,
    ) -> Result<World, WorldError> {
        self.object(object)?;
        self.object(holder)?;
        if object == holder {
            return Err(WorldError::BadAttachment(format!(
                "`{object}` cannot hold itself"
            )));
        }
        match self.attachments().iter().find(|a| &*a.object == object) {
            Some(a) if &*a.holder == holder && a.arm.as_deref() == arm => return Ok(self.clone()),
            Some(a) => {
                return Err(WorldError::BadAttachment(format!(
                    "`{object}` is held by `{}`{} already; detach it first",
                    a.holder,
                    a.arm
                        .as_ref()
                        .map(|x| format!(" in its {x} arm"))
                        .unwrap_or_default()
                )))
            }
            None => {}
        }
        if self.attached_to(object).iter().any(|o| o == holder) {
            return Err(WorldError::BadAttachment(format!(
                "`{object}` holds `{holder}`, so `{holder}` cannot hold it"
            )));
        }
        let mut all = self.attachments().to_vec();
        all.push(Attachment {
            object: Arc::from(object),
            holder: Arc::from(holder),
            arm: arm.map(Arc::from),
        });
        Ok(self.with_attached(all))
    }

    /// A new world where nothing holds `object` (what it holds stays attached to it). An
    /// object nothing holds is no error; an unknown one is.
    pub fn detach(&self, object: &str) -> Result<World, WorldError> {
        self.object(object)?;
        if self.holder(object).is_none() {
            return Ok(self.clone());
        }
        let all = self
            .attachments()
            .iter()
            .filter(|a| &*a.object != object)
            .cloned()
            .collect();
        Ok(self.with_attached(all))
    }

    /// What holds `object`, if anything.
    pub fn holder(&self, object: &str) -> Option<&str> {
        self.attachment(object).map(|a| &*a.holder)
    }

    /// The arm `object` is held in, when a robot holds it in one.
    pub fn holding_arm(&self, object: &str) -> Option<&str> {
        self.attachment(object).and_then(|a| a.arm.as_deref())
    }

    /// What `robot` holds in its arm `arm`, if anything.
    pub fn held_in(&self, robot: &str, arm: &str) -> Option<&str> {
        self.attachments()
            .iter()
            .find(|a| &*a.holder == robot && a.arm.as_deref() == Some(arm))
            .map(|a| &*a.object)
    }

    fn attachment(&self, object: &str) -> Option<&Attachment> {
        self.attachments().iter().find(|a| &*a.object == object)
    }

    /// Everything that moves with `holder`: what it holds, what those hold, and so on, in
    /// the order they were attached. Empty for an unknown name.
    pub fn attached_to(&self, holder: &str) -> Vec<String> {
        let mut found: Vec<String> = Vec::new();
        let mut frontier = vec![holder.to_string()];
        while let Some(h) = frontier.pop() {
            for a in self.attachments() {
                let o = &*a.object;
                if *a.holder == *h && !found.iter().any(|f| f == o) && o != holder {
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

    #[test]
    fn a_robot_holds_an_object_in_one_arm_at_a_time() {
        let w = kitchen_world();
        let held = w.attach_in_arm("cup-1", "pr2", "left").unwrap();
        assert_eq!(held.holder("cup-1"), Some("pr2"));
        assert_eq!(held.holding_arm("cup-1"), Some("left"));
        assert_eq!(held.held_in("pr2", "left"), Some("cup-1"));
        assert_eq!(held.held_in("pr2", "right"), None);
        // A load is held as a whole, in no arm.
        let loaded = held.attach("spatula-1", "cup-1").unwrap();
        assert_eq!(loaded.holding_arm("spatula-1"), None);
        assert_eq!(loaded.attached_to("pr2"), vec!["cup-1", "spatula-1"]);
        // The arm is part of the value.
        let other = w.attach_in_arm("cup-1", "pr2", "right").unwrap();
        assert!(!other.same_value(&held));
        assert!(held.snapshot().contains("in its left arm"));
        // Moving the robot carries it as before.
        let goal = Pose::from_xyz_yaw(0.5, -0.5, 0.0, 1.0);
        let moved = held.move_object("pr2", goal).unwrap();
        assert_ne!(moved.pose("cup-1").unwrap(), w.pose("cup-1").unwrap());
        // Detaching frees the arm.
        let free = held.detach("cup-1").unwrap();
        assert_eq!(free.held_in("pr2", "left"), None);
        assert!(free.attach_in_arm("spatula-1", "pr2", "left").is_ok());
    }

    #[test]
    fn bad_arm_attachments_name_what_is_accepted() {
        let w = kitchen_world()
            .attach_in_arm("cup-1", "pr2", "left")
            .unwrap();
        let before = w.snapshot();
        let msg = |r: Result<_, crate::world::WorldError>| r.err().unwrap().to_string();
        let e = msg(w.attach_in_arm("spatula-1", "pr2", "middle"));
        assert!(
            e.contains("no arm `middle`") && e.contains("left") && e.contains("right"),
            "{e}"
        );
        let e = msg(w.attach_in_arm("spatula-1", "pr2", "left"));
        assert!(e.contains("left arm of `pr2` holds `cup-1`"), "{e}");
        let e = msg(w.attach_in_arm("spatula-1", "counter", "left"));
        assert!(e.contains("`counter` has no arms"), "{e}");
        let e = msg(w.attach_in_arm("cup-1", "pr2", "right"));
        assert!(e.contains("held by `pr2` in its left arm already"), "{e}");
        let e = msg(w.attach("cup-1", "pr2"));
        assert!(e.contains("in its left arm already"), "{e}");
        assert_eq!(w.snapshot(), before);
        // The same again is no change.
        assert!(w
            .attach_in_arm("cup-1", "pr2", "left")
            .unwrap()
            .same_value(&w));
    }
}
