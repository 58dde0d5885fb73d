//! What a designator says: its kind and its properties, checked against the keys each kind
//! knows, and printed back the way it was written.

use std::fmt;
use std::sync::Arc;

use super::chain::{Chain, Solution};
use super::DesignatorError;
use crate::geometry::Pose;

/// The three kinds of the paper (and CRAM).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A place: where to put something, where to stand, where to look from.
    Location,
    /// A thing in the world, by type, name and relations.
    Object,
    /// An action and its parameters.
    Action,
}

impl Kind {
    /// `location`, `object`, `action`.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Location => "location",
            Kind::Object => "object",
            Kind::Action => "action",
        }
    }

    /// `a` or `an`, as the paper writes it.
    pub fn article(self) -> &'static str {
        match self {
            Kind::Location => "a",
            Kind::Object | Kind::Action => "an",
        }
    }

    /// The kind called `s`.
    pub fn parse(s: &str) -> Result<Kind, DesignatorError> {
        match s {
            "location" => Ok(Kind::Location),
            "object" => Ok(Kind::Object),
            "action" => Ok(Kind::Action),
            _ => Err(DesignatorError::Malformed(format!(
                "unknown designator kind `{s}`; known: location, object, action"
            ))),
        }
    }

    /// The keys a designator of this kind accepts, each with the kind of value it takes.
    pub fn keys(self) -> &'static [(&'static str, Expect)] {
        use Expect::*;
        match self {
            Kind::Location => &[
                ("on", Support),
                ("name", Name),
                ("for", Thing),
                // A container's inside: a drawer, a fridge.
                ("in", Thing),
                ("visible", Thing),
                ("in-reach", Thing),
                ("not-occluding", Thing),
                ("not-blocking", Thing),
                ("left-of", Thing),
                ("right-of", Thing),
                ("behind", Thing),
                ("in-front-of", Thing),
                ("near", Thing),
                ("far-from", Thing),
                ("to", Purpose),
                // What `(to reach)` / `(to see)` are about: `object`, as in CRAM and the
                // action designators; `obj` is the name it had before, still read.
                ("object", Thing),
                ("obj", Thing),
                ("robot", Name),
                // The arm that must reach the object of `(to reach)`, or open that of
                // `(to open)`.
                ("arm", Name),
                // How far `(to open)` opens its container from closed: radians for a
                // door, metres for a drawer.
                ("angle", Number),
                ("distance", Number),
            ],
            Kind::Object => &[
                ("type", Name),
                ("name", Name),
                ("on", Thing),
                ("in", Thing),
                ("visible-from", Name),
                ("reachable-by", Name),
            ],
            Kind::Action => &[
                ("type", Name),
                ("object", Thing),
                ("location", Place),
                ("target", Place),
                ("arm", Name),
                ("tool", Thing),
                ("robot", Name),
                ("angle", Number),
                // How far an opening moves a drawer, metres.
                ("distance", Number),
                ("grasp", Name),
                ("position", Height),
            ],
        }
    }
}

/// What `(to ...)` of a location may say the robot stands there for: to reach an object,
/// to see it, to open or to close a container.
pub const PURPOSES: [&str; 4] = ["reach", "see", "open", "close"];

/// The kind of value a key takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    /// A name (a symbol).
    Name,
    /// An object: a name or an object designator.
    Thing,
    /// A support: `plane` (with a `name`), an object's name or an object designator.
    Support,
    /// What the robot stands somewhere for: one of [`PURPOSES`].
    Purpose,
    /// A location designator, a pose or an object (its place).
    Place,
    /// A number.
    Number,
    /// `high`, `low` or a number (a torso position).
    Height,
}

impl Expect {
    fn describe(self) -> &'static str {
        match self {
            Expect::Name => "a name (a symbol)",
            Expect::Thing => "an object: a name or (an object (...))",
            Expect::Support => {
                "plane (with a name property), a support's name or (an object (...))"
            }
            Expect::Purpose => "reach, see, open or close",
            Expect::Place => "a location designator, a pose or an object's name",
            Expect::Number => "a number",
            Expect::Height => "high, low or a number (the torso joint's value)",
        }
    }
}

/// A property's value.
#[derive(Clone, Debug)]
pub enum Value {
    /// A symbol.
    Symbol(String),
    /// A number.
    Number(f64),
    /// A string.
    Text(String),
    /// A pose.
    Pose(Pose),
    /// A nested designator.
    Designator(Arc<Designator>),
    /// Anything else that is a list.
    List(Vec<Value>),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Symbol(s) => write!(f, "{s}"),
            Value::Number(x) => write!(f, "{x}"),
            Value::Text(s) => write!(f, "{s:?}"),
            Value::Pose(p) => {
                let [x, y, z] = p.xyz();
                let [qx, qy, qz, qw] = p.quaternion();
                write!(f, "(({x} {y} {z}) ({qx} {qy} {qz} {qw}))")
            }
            Value::Designator(d) => write!(f, "{}", d.description()),
            Value::List(items) => {
                write!(f, "(")?;
                for (i, v) in items.iter().enumerate() {
                    if i > 0 {
                        write!(f, " ")?;
                    }
                    write!(f, "{v}")?;
                }
                write!(f, ")")
            }
        }
    }
}

impl Solution for Value {
    fn short(&self) -> String {
        Value::short(self)
    }
}

impl Value {
    /// The value as a solution prints: a pose by [`Pose::short`], anything else as
    /// written.
    pub fn short(&self) -> String {
        match self {
            Value::Pose(p) => p.short(),
            other => other.to_string(),
        }
    }

    /// The symbol's name, if it is one.
    pub fn symbol(&self) -> Option<&str> {
        match self {
            Value::Symbol(s) => Some(s),
            _ => None,
        }
    }

    /// The number, if it is one.
    pub fn number(&self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            _ => None,
        }
    }

    /// The nested designator, if it is one.
    pub fn designator(&self) -> Option<&Arc<Designator>> {
        match self {
            Value::Designator(d) => Some(d),
            _ => None,
        }
    }

    fn fits(&self, e: Expect) -> bool {
        match (e, self) {
            (Expect::Name, Value::Symbol(_)) => true,
            (Expect::Thing | Expect::Support, Value::Symbol(_)) => true,
            (Expect::Thing | Expect::Support, Value::Designator(d)) => d.kind() == Kind::Object,
            (Expect::Purpose, Value::Symbol(s)) => PURPOSES.contains(&s.as_str()),
            (Expect::Place, Value::Symbol(_) | Value::Pose(_)) => true,
            (Expect::Place, Value::Designator(d)) => d.kind() != Kind::Action,
            (Expect::Number | Expect::Height, Value::Number(_)) => true,
            (Expect::Height, Value::Symbol(s)) => s == "high" || s == "low",
            _ => false,
        }
    }
}

/// One `(key value)` of a description.
#[derive(Clone, Debug)]
pub struct Property {
    /// The key.
    pub key: String,
    /// The value.
    pub value: Value,
}

/// A designator: a kind, its properties, and where it stands in its chain of solutions
/// (the first designator is solution 0; `next-solution` makes solution 1, ...).
#[derive(Clone, Debug)]
pub struct Designator {
    kind: Kind,
    properties: Vec<Property>,
    chain: Arc<Chain<Value>>,
    index: usize,
}

impl Designator {
    /// A checked designator: every key known to its kind, each with one value of the kind
    /// that key takes. `properties` are `(key, values)` as written.
    pub fn new(kind: Kind, properties: Vec<(String, Vec<Value>)>) -> Result<Self, DesignatorError> {
        let keys = kind.keys();
        let mut out = Vec::with_capacity(properties.len());
        for (key, mut values) in properties {
            let Some((_, expect)) = keys.iter().find(|(k, _)| *k == key) else {
                return Err(DesignatorError::Malformed(format!(
                    "{} {} designator has no key `{key}`; known: {}",
                    kind.article(),
                    kind.name(),
                    keys.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ")
                )));
            };
            let value = match values.len() {
                0 => {
                    return Err(DesignatorError::Malformed(format!(
                        "`({key})` has no value; it takes {}",
                        expect.describe()
                    )))
                }
                1 => values.pop().expect("one value"),
                _ => {
                    return Err(DesignatorError::Malformed(format!(
                        "`({key} {})` has {} values; it takes one: {}",
                        values
                            .iter()
                            .map(|v| v.to_string())
                            .collect::<Vec<_>>()
                            .join(" "),
                        values.len(),
                        expect.describe()
                    )))
                }
            };
            if !value.fits(*expect) {
                return Err(DesignatorError::Malformed(format!(
                    "`({key} {value})`: {key} takes {}, got {value}",
                    expect.describe()
                )));
            }
            if out.iter().any(|p: &Property| p.key == key) && !repeatable(kind, &key) {
                return Err(DesignatorError::Malformed(format!(
                    "`{key}` is given twice; give it once"
                )));
            }
            out.push(Property { key, value });
        }
        if kind == Kind::Action && !out.iter().any(|p| p.key == "type") {
            return Err(DesignatorError::Malformed(
                "an action designator needs a type, e.g. (an action ((type picking-up) (object cup-1)))"
                    .to_string(),
            ));
        }
        Ok(Designator {
            kind,
            properties: out,
            chain: Arc::new(Chain::default()),
            index: 0,
        })
    }

    /// Its kind.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// Its properties, in the order written.
    pub fn properties(&self) -> &[Property] {
        &self.properties
    }

    /// The first value of `key`.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.properties
            .iter()
            .find(|p| p.key == key)
            .map(|p| &p.value)
    }

    /// Every value of `key`, in order.
    pub fn all(&self, key: &str) -> impl Iterator<Item = &Value> + '_ {
        let key = key.to_string();
        self.properties
            .iter()
            .filter(move |p| p.key == key)
            .map(|p| &p.value)
    }

    /// Which solution of its chain it stands for (0 for the first).
    pub fn index(&self) -> usize {
        self.index
    }

    /// The chain of solutions it shares with the designators `next-solution` made from it.
    pub fn chain(&self) -> &Arc<Chain<Value>> {
        &self.chain
    }

    /// The designator for the next solution of the same chain.
    pub fn next(&self) -> Designator {
        Designator {
            index: self.index + 1,
            ..self.clone()
        }
    }

    /// The same description with a chain of its own (resolved afresh, e.g. in a new world).
    pub fn fresh(&self) -> Designator {
        Designator {
            chain: Arc::new(Chain::default()),
            index: 0,
            ..self.clone()
        }
    }

    /// `(a location ((on counter) (for cup-1)))`, as written.
    pub fn description(&self) -> String {
        let article = self.kind.article();
        let props: Vec<String> = self
            .properties
            .iter()
            .map(|p| format!("({} {})", p.key, p.value))
            .collect();
        format!("({article} {} ({}))", self.kind.name(), props.join(" "))
    }
}

/// Keys that may appear more than once: a location may keep several things visible.
fn repeatable(kind: Kind, key: &str) -> bool {
    kind == Kind::Location
        && matches!(
            key,
            "visible"
                | "in-reach"
                | "not-occluding"
                | "not-blocking"
                | "left-of"
                | "right-of"
                | "behind"
                | "in-front-of"
                | "near"
                | "far-from"
        )
}
