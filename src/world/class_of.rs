//! What classes a world's objects and links are in: an object's by its type, a link's by
//! the naming table of the classes its world's catalog carries (`classes.rs`).

use super::{Entity, World, WorldError};

impl World {
    /// The classes of what `name` names, nearest first: an object's type and what that is a
    /// kind of; a link's class by the naming table and what that is a kind of (none for a
    /// link no pattern names). Fails on an unknown name.
    pub fn classes_of(&self, name: &str) -> Result<Vec<String>, WorldError> {
        let classes = self.catalog().classes();
        Ok(match self.resolve(name)? {
            Entity::Object(i) => {
                classes.ancestors(self.objects().nth(i).expect("object index").type_name())
            }
            Entity::Link(i, l) => {
                let o = self.objects().nth(i).expect("object index");
                let link = &o.articulation().expect("a link's object").model().links()[l].name;
                classes
                    .link_class(link)
                    .map(|c| classes.ancestors(c))
                    .unwrap_or_default()
            }
        })
    }

    /// Whether what `name` names is of `class` (its type or link class, or a kind of it).
    pub fn is_a(&self, name: &str, class: &str) -> Result<bool, WorldError> {
        Ok(self.classes_of(name)?.iter().any(|c| c == class))
    }

    /// Every link of the articulated objects whose class is `class` or a kind of it, named
    /// as [`World::entity_name`] names them, in world and model order.
    pub fn links_of_class(&self, class: &str) -> Vec<String> {
        let classes = self.catalog().classes();
        let mut out = Vec::new();
        for (i, o) in self.objects().enumerate() {
            let Some(a) = o.articulation() else { continue };
            for (l, link) in a.model().links().iter().enumerate() {
                if classes
                    .link_class(&link.name)
                    .is_some_and(|c| classes.is_a(c, class))
                {
                    out.push(self.entity_name(Entity::Link(i, l)));
                }
            }
        }
        out
    }
}
