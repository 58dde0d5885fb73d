//! Object knowledge: a class hierarchy over object types and the links of URDF models, and
//! what each class says about using it (the grasps that suit it, how it opens, what it
//! holds).
//!
//! Written as Scheme data (`lib/classes.scm` ships the household's; `docs/tutorial.md`
//! shows the form): `(class (is-a parent ...) (key value ...) ...)` entries and a
//! `(link-names (pattern class) ...)` table that gives a link its class by its name. A
//! catalog type is the class of its own name; a class inherits what its parents say unless
//! it says it itself. The classes travel with the world's catalog, so a world value says
//! what its things are.

use std::sync::{Arc, OnceLock};

use super::WorldError;
use crate::robot::Datum;

/// One class: its parents and what it says, in the order written.
#[derive(Clone, Debug, PartialEq)]
pub struct Class {
    /// The class's name (a catalog type's name for a type).
    pub name: String,
    /// The classes it is a kind of.
    pub parents: Vec<String>,
    /// Its other entries, `(key value ...)`, as written.
    pub properties: Vec<Datum>,
}

/// The class table and the link naming table.
#[derive(Clone, Debug, PartialEq)]
pub struct Classes {
    classes: Vec<Class>,
    link_names: Vec<(String, String)>,
}

/// The keys a class entry may have besides `is-a`.
pub const CLASS_KEYS: &[&str] = &["grasps", "opens", "holds", "doc"];

impl Classes {
    /// The household classes of `lib/classes.scm` (read once, shared).
    pub fn shipped() -> Arc<Classes> {
        static SHIPPED: OnceLock<Arc<Classes>> = OnceLock::new();
        SHIPPED
            .get_or_init(|| {
                let d = Datum::parse(include_str!("../../lib/classes.scm"))
                    .expect("lib/classes.scm is one form");
                Arc::new(Classes::from_datum(&d).expect("lib/classes.scm is well-formed"))
            })
            .clone()
    }

    /// Reads `(object-classes entry ... (link-names (pattern class) ...))`.
    pub fn from_datum(d: &Datum) -> Result<Classes, WorldError> {
        let bad = |m: String| WorldError::BadClass(m);
        let Some(("object-classes", entries)) = d.head() else {
            return Err(bad(format!(
                "expected (object-classes (class (is-a parent ...) ...) ...), got {d}"
            )));
        };
        let mut out = Classes {
            classes: Vec::new(),
            link_names: Vec::new(),
        };
        for e in entries {
            match e.head() {
                Some(("link-names", rows)) => {
                    for r in rows {
                        match r.items() {
                            Some([Datum::Text(p), Datum::Symbol(c)]) => {
                                out.link_names.push((p.clone(), c.clone()))
                            }
                            _ => {
                                return Err(bad(format!(
                                    "a link-names row is (\"pattern\" class), got {r}"
                                )))
                            }
                        }
                    }
                }
                Some((name, items)) => {
                    let (parents, properties) = classes_entry(name, items)?;
                    out = out.define(name, parents, properties)?;
                }
                None => {
                    return Err(bad(format!(
                        "a class entry is (name (is-a parent ...) ...), got {e}"
                    )))
                }
            }
        }
        for (p, c) in &out.link_names {
            if out.class(c).is_none() {
                return Err(bad(format!(
                    "link-names: `{p}` names the unknown class `{c}`"
                )));
            }
        }
        Ok(out)
    }

    /// The written form, which [`Classes::from_datum`] reads back.
    pub fn to_datum(&self) -> Datum {
        let mut items: Vec<Datum> = self.classes.iter().map(Class::to_datum).collect();
        items.push(Datum::form(
            "link-names",
            self.link_names
                .iter()
                .map(|(p, c)| Datum::List(vec![Datum::Text(p.clone()), Datum::sym(c)])),
        ));
        Datum::form("object-classes", items)
    }

    /// The class called `name`, when there is one.
    pub fn class(&self, name: &str) -> Option<&Class> {
        self.classes.iter().find(|c| c.name == name)
    }

    /// Every class's name, in the order defined.
    pub fn names(&self) -> Vec<&str> {
        self.classes.iter().map(|c| c.name.as_str()).collect()
    }

    /// A table with `name` defined (replacing its entry, keeping its place) as a kind of
    /// `parents`, saying `properties`. Fails, changing nothing, on an unknown parent, a
    /// class that would be its own ancestor, or a property that is not `(key value ...)`
    /// with a known key.
    pub fn define(
        &self,
        name: &str,
        parents: Vec<String>,
        properties: Vec<Datum>,
    ) -> Result<Classes, WorldError> {
        let bad = |m: String| WorldError::BadClass(m);
        if name.is_empty() || name.contains(char::is_whitespace) {
            return Err(bad(format!("a class name is a symbol, got `{name}`")));
        }
        for p in &parents {
            if self.class(p).is_none() && p != name {
                return Err(bad(format!(
                    "`{name}`: its parent `{p}` is no class; known: {}",
                    self.names().join(", ")
                )));
            }
            if p == name || self.ancestors(p).iter().any(|a| a == name) {
                return Err(bad(format!(
                    "`{name}` cannot be a kind of `{p}`: `{p}` is a kind of `{name}` already"
                )));
            }
        }
        for d in &properties {
            match d.head() {
                Some((k, [_, ..])) if CLASS_KEYS.contains(&k) => {}
                _ => {
                    return Err(bad(format!(
                        "`{name}`: a property is (key value ...) with key one of {}, got {d}",
                        CLASS_KEYS.join(", ")
                    )))
                }
            }
        }
        let class = Class {
            name: name.to_string(),
            parents,
            properties,
        };
        let mut out = self.clone();
        match out.classes.iter_mut().find(|c| c.name == name) {
            Some(c) => *c = class,
            None => out.classes.push(class),
        }
        Ok(out)
    }

    /// A table where links whose names match `pattern` (`*` matches any run of
    /// characters) are of `class`, before every pattern there was. Fails on an unknown
    /// class or an empty pattern.
    pub fn name_links(&self, pattern: &str, class: &str) -> Result<Classes, WorldError> {
        if pattern.is_empty() {
            return Err(WorldError::BadClass(
                "a link name pattern is a non-empty string, like \"*_drawer_main\"".to_string(),
            ));
        }
        if self.class(class).is_none() {
            return Err(WorldError::BadClass(format!(
                "no class `{class}`; known: {}",
                self.names().join(", ")
            )));
        }
        let mut out = self.clone();
        out.link_names.retain(|(p, _)| p != pattern);
        out.link_names
            .insert(0, (pattern.to_string(), class.to_string()));
        Ok(out)
    }

    /// The class of a link called `link`: the first pattern it matches.
    pub fn link_class(&self, link: &str) -> Option<&str> {
        self.link_names
            .iter()
            .find(|(p, _)| matches(p, link))
            .map(|(_, c)| c.as_str())
    }

    /// `name` and everything it is a kind of, nearest first, each once.
    pub fn ancestors(&self, name: &str) -> Vec<String> {
        let mut out = vec![name.to_string()];
        let mut k = 0;
        while k < out.len() {
            if let Some(c) = self.class(&out[k]) {
                for p in &c.parents {
                    if !out.contains(p) {
                        out.push(p.clone());
                    }
                }
            }
            k += 1;
        }
        out
    }

    /// Whether `name` (a type or a class) is `class` or a kind of it.
    pub fn is_a(&self, name: &str, class: &str) -> bool {
        self.ancestors(name).iter().any(|a| a == class)
    }

    /// What `name` says about `key`, or the nearest ancestor that says it: the values of
    /// its `(key value ...)` entry.
    pub fn property(&self, name: &str, key: &str) -> Option<&[Datum]> {
        self.ancestors(name).iter().find_map(|a| {
            self.class(a)?
                .properties
                .iter()
                .find_map(|d| match d.head() {
                    Some((k, values)) if k == key => Some(values),
                    _ => None,
                })
        })
    }
}

impl Class {
    fn to_datum(&self) -> Datum {
        let mut items = Vec::new();
        if !self.parents.is_empty() {
            items.push(Datum::form(
                "is-a",
                self.parents.iter().map(|p| Datum::sym(p)),
            ));
        }
        items.extend(self.properties.iter().cloned());
        Datum::form(&self.name, items)
    }
}

/// Splits an entry's items into its parents (`(is-a ...)`) and its properties.
pub fn classes_entry(name: &str, items: &[Datum]) -> Result<(Vec<String>, Vec<Datum>), WorldError> {
    let mut parents = Vec::new();
    let mut properties = Vec::new();
    for i in items {
        match i.head() {
            Some(("is-a", ps)) => {
                for p in ps {
                    match p.symbol() {
                        Some(s) => parents.push(s.to_string()),
                        None => {
                            return Err(WorldError::BadClass(format!(
                                "`{name}`: (is-a ...) lists class names, got {p}"
                            )))
                        }
                    }
                }
            }
            _ => properties.push(i.clone()),
        }
    }
    Ok((parents, properties))
}

/// Whether `name` matches `pattern`, where `*` matches any run of characters.
fn matches(pattern: &str, name: &str) -> bool {
    let pieces: Vec<&str> = pattern.split('*').collect();
    if pieces.len() == 1 {
        return pattern == name;
    }
    let (first, last) = (pieces[0], pieces[pieces.len() - 1]);
    if !name.starts_with(first) || name.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &name[first.len()..name.len() - last.len()];
    if !name.ends_with(last) {
        return false;
    }
    for piece in &pieces[1..pieces.len() - 1] {
        match rest.find(piece) {
            Some(at) => rest = &rest[at + piece.len()..],
            None => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_match_whole_names() {
        assert!(matches("*_drawer_main", "sink_area_left_upper_drawer_main"));
        assert!(!matches(
            "*_drawer_main",
            "sink_area_left_upper_drawer_main_joint"
        ));
        assert!(matches("*handle*", "iai_fridge_door_handle"));
        assert!(matches("a*b*c", "aXbYc"));
        assert!(!matches("a*b*c", "aXcYb"));
        assert!(!matches("ab*ba", "aba"));
        assert!(matches("sink", "sink") && !matches("sink", "sink_area"));
    }

    #[test]
    fn the_shipped_classes_say_what_things_are() {
        let c = Classes::shipped();
        assert!(c.is_a("mug", "drinking-vessel") && c.is_a("mug", "container"));
        assert!(c.is_a("bowl", "container") && !c.is_a("plate", "container"));
        assert!(c.is_a("table", "supporting-surface") && !c.is_a("table", "movable"));
        assert_eq!(
            c.link_class("sink_area_left_upper_drawer_main"),
            Some("drawer")
        );
        assert_eq!(
            c.link_class("sink_area_left_upper_drawer_handle"),
            Some("handle")
        );
        assert_eq!(c.link_class("iai_fridge_door"), Some("door"));
        assert_eq!(c.link_class("iai_fridge_main"), Some("fridge"));
        assert_eq!(c.link_class("kitchen_island_surface"), Some("counter-top"));
        assert_eq!(c.link_class("sink_area"), None);
        // Inherited unless said again: a cup's grasps are a drinking vessel's.
        assert_eq!(c.property("cup", "grasps").unwrap()[0], Datum::sym("side"));
        assert_eq!(
            c.property("drawer", "opens").unwrap(),
            &[Datum::sym("joint")]
        );
        assert_eq!(
            c.property("fridge", "opens").unwrap(),
            &[Datum::sym("door")]
        );
        assert!(c.property("table", "opens").is_none());
        // Every catalog type has its place in the hierarchy.
        for t in crate::world::Catalog::household().names() {
            assert!(c.class(&t).is_some() && c.is_a(&t, "thing"), "{t}");
        }
        // The written form reads back.
        assert_eq!(&Classes::from_datum(&c.to_datum()).unwrap(), &*c);
    }

    #[test]
    fn a_user_extends_the_classes_and_bad_entries_change_nothing() {
        let c = Classes::shipped();
        let d = c
            .define("jar", vec!["container".into(), "movable".into()], vec![])
            .unwrap()
            .name_links("*_jar_shelf", "supporting-surface")
            .unwrap();
        assert!(d.is_a("jar", "container"));
        assert_eq!(d.link_class("left_jar_shelf"), Some("supporting-surface"));
        assert!(!c.is_a("jar", "container"));
        let msg = |r: Result<Classes, WorldError>| r.unwrap_err().to_string();
        assert!(
            msg(c.define("jar", vec!["vessel".into()], vec![])).contains("`vessel` is no class")
        );
        assert!(msg(c.define("movable", vec!["cup".into()], vec![]))
            .contains("is a kind of `movable` already"));
        assert!(msg(c.define("jar", vec![], vec![Datum::sym("x")])).contains("key one of"));
        assert!(msg(c.name_links("*_x", "gadget")).contains("no class `gadget`"));
        // A user's pattern comes first: it wins over the shipped ones.
        let e = c
            .name_links("fridge_area_lower_drawer_main", "fridge")
            .unwrap();
        assert_eq!(
            e.link_class("fridge_area_lower_drawer_main"),
            Some("fridge")
        );
    }
}
