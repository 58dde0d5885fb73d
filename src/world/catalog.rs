//! Object types: named templates with shapes and physical properties.
//!
//! The household catalog holds real dimensions and masses. Every catalog type puts the
//! object's origin at the **centre of its base**, so an object resting on a surface at
//! height `h` has `z = h`; the one exception is `floor`, whose origin is the centre of its
//! top surface (the floor level). Dimensions below are full sizes in metres; "r" is a
//! radius; "x" is the object's forward axis.

use std::collections::BTreeMap;
use std::sync::{Arc, OnceLock};

use super::{Classes, Geometry, Motion, Object, Physical, Pose, Shape, WorldError};

/// A template for objects: shapes in the object frame plus physical properties.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectType {
    name: Arc<str>,
    shapes: Arc<[Shape]>,
    physical: Physical,
    doc: Arc<str>,
}

impl ObjectType {
    /// Makes a type; fails on an empty shape list or bad physical properties.
    pub fn new(
        name: &str,
        shapes: Vec<Shape>,
        physical: Physical,
        doc: &str,
    ) -> Result<Self, WorldError> {
        if shapes.is_empty() {
            return Err(WorldError::BadShape(format!(
                "object type `{name}` has no shapes; give at least one"
            )));
        }
        physical.validate()?;
        Ok(ObjectType {
            name: name.into(),
            shapes: shapes.into(),
            physical,
            doc: doc.into(),
        })
    }

    /// The type's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Shapes in the object frame.
    pub fn shapes(&self) -> &Arc<[Shape]> {
        &self.shapes
    }

    /// Default mass, friction and motion.
    pub fn physical(&self) -> &Physical {
        &self.physical
    }

    /// One line on what the type is, its size and where its origin is.
    pub fn doc(&self) -> &str {
        &self.doc
    }

    /// An object of this type named `name` at `pose`, with the type's properties.
    pub fn instantiate(&self, name: &str, pose: Pose) -> Result<Object, WorldError> {
        Object::new(
            name,
            &self.name,
            self.shapes.clone(),
            pose,
            self.physical.clone(),
        )
    }
}

/// A set of object types by name, and the classes they and the links of models belong to.
#[derive(Clone, Debug, PartialEq)]
pub struct Catalog {
    types: BTreeMap<Arc<str>, Arc<ObjectType>>,
    classes: Arc<Classes>,
}

impl Default for Catalog {
    fn default() -> Self {
        Catalog {
            types: BTreeMap::new(),
            classes: Classes::shipped(),
        }
    }
}

impl Catalog {
    /// A catalog with no types and the household classes.
    pub fn new() -> Self {
        Catalog::default()
    }

    /// The class hierarchy and the link naming table.
    pub fn classes(&self) -> &Classes {
        &self.classes
    }

    /// Replaces the classes.
    pub fn set_classes(&mut self, classes: Classes) {
        self.classes = Arc::new(classes);
    }

    /// The household catalog (built once, shared).
    pub fn household() -> Arc<Catalog> {
        static HOUSEHOLD: OnceLock<Arc<Catalog>> = OnceLock::new();
        HOUSEHOLD
            .get_or_init(|| Arc::new(household_catalog()))
            .clone()
    }

    /// The type called `name`, or an error listing the known types.
    pub fn get(&self, name: &str) -> Result<&Arc<ObjectType>, WorldError> {
        self.types.get(name).ok_or_else(|| WorldError::UnknownType {
            name: name.to_string(),
            known: self.names(),
        })
    }

    /// True when the catalog has a type called `name`.
    pub fn contains(&self, name: &str) -> bool {
        self.types.contains_key(name)
    }

    /// Type names in alphabetical order.
    pub fn names(&self) -> Vec<String> {
        self.types.keys().map(|k| k.to_string()).collect()
    }

    /// All types, alphabetically.
    pub fn types(&self) -> impl Iterator<Item = &Arc<ObjectType>> {
        self.types.values()
    }

    /// Adds or replaces a type.
    pub fn insert(&mut self, t: ObjectType) {
        self.types.insert(t.name.clone(), Arc::new(t));
    }
}

fn cyl(radius: f64, height: f64, base_z: f64) -> Shape {
    Shape::at(
        Geometry::Cylinder { radius, height },
        Pose::from_xyz(0.0, 0.0, base_z + height / 2.0),
    )
    .expect("catalog cylinder")
}

fn frustum(bottom_radius: f64, top_radius: f64, height: f64, base_z: f64) -> Shape {
    Shape::at(
        Geometry::Frustum {
            bottom_radius,
            top_radius,
            height,
        },
        Pose::from_xyz(0.0, 0.0, base_z + height / 2.0),
    )
    .expect("catalog frustum")
}

/// A box whose base centre is at `(x, y, base_z)`.
fn cuboid(size: [f64; 3], x: f64, y: f64, base_z: f64) -> Shape {
    Shape::at(
        Geometry::Box { size },
        Pose::from_xyz(x, y, base_z + size[2] / 2.0),
    )
    .expect("catalog box")
}

fn household_catalog() -> Catalog {
    let dynamic = |mass: f64| Physical {
        mass,
        friction: 0.5,
        motion: Motion::Dynamic,
    };
    let fixed = Physical {
        mass: 100.0,
        friction: 0.5,
        motion: Motion::Static,
    };
    let mut c = Catalog::new();
    let mut add = |name: &str, shapes: Vec<Shape>, physical: Physical, doc: &str| {
        c.insert(ObjectType::new(name, shapes, physical, doc).expect("catalog type"));
    };

    add(
        "mug",
        vec![
            cyl(0.041, 0.095, 0.0),
            // The handle, on the +x side, 2 cm above the base.
            cuboid([0.028, 0.012, 0.06], 0.041 + 0.014, 0.0, 0.02),
        ],
        dynamic(0.32),
        "ceramic mug: body r 0.041 x 0.095 high, handle on +x; 0.32 kg; origin at the centre of its base",
    );
    add(
        "cup",
        vec![frustum(0.028, 0.036, 0.10, 0.0)],
        dynamic(0.22),
        "drinking glass: r 0.028 at the base widening to r 0.036, 0.10 high; 0.22 kg; origin at the centre of its base",
    );
    add(
        "plate",
        vec![cyl(0.13, 0.02, 0.0)],
        dynamic(0.55),
        "dinner plate: r 0.13 (26 cm across) x 0.02 high; 0.55 kg; origin at the centre of its base",
    );
    add(
        "bowl",
        vec![frustum(0.04, 0.075, 0.065, 0.0)],
        dynamic(0.35),
        "cereal bowl: r 0.04 foot widening to r 0.075 rim, 0.065 high; 0.35 kg; origin at the centre of its base",
    );
    add(
        "bottle",
        vec![
            cyl(0.045, 0.17, 0.0),
            frustum(0.045, 0.018, 0.045, 0.17),
        ],
        dynamic(0.45),
        "pancake-mix shaker bottle: r 0.045 x 0.17 body, neck narrowing to r 0.018, 0.215 high in all; 0.45 kg full; origin at the centre of its base",
    );
    add(
        "pot",
        vec![cyl(0.10, 0.12, 0.0)],
        dynamic(1.2),
        "cooking pot: r 0.10 (20 cm across) x 0.12 high; 1.2 kg; origin at the centre of its base",
    );
    add(
        "pan",
        vec![
            cyl(0.12, 0.045, 0.0),
            // Handle along +x, its end 0.32 m from the pan's centre.
            cuboid([0.20, 0.03, 0.02], 0.12 + 0.10, 0.0, 0.025),
        ],
        dynamic(1.1),
        "frying pan: r 0.12 x 0.045 high body, 0.20 long handle on +x; 1.1 kg; origin at the centre of the body's base",
    );
    add(
        "spatula",
        vec![
            // Handle, x in [-0.16, 0.04], 12 mm thick.
            cuboid([0.20, 0.025, 0.012], -0.06, 0.0, 0.0),
            // Blade, x in [0.04, 0.16], 4 mm thick.
            cuboid([0.12, 0.08, 0.004], 0.10, 0.0, 0.0),
        ],
        dynamic(0.07),
        "kitchen turner lying flat: 0.32 long along x (handle on -x, blade 0.12 x 0.08 on +x); 0.07 kg; origin at the centre of its footprint's base",
    );
    add(
        "spoon",
        vec![
            // Handle, x in [-0.0875, 0.0375], 6 mm thick.
            cuboid([0.125, 0.012, 0.006], -0.025, 0.0, 0.0),
            // Bowl, x in [0.0375, 0.0875].
            cuboid([0.05, 0.035, 0.012], 0.0625, 0.0, 0.0),
        ],
        dynamic(0.03),
        "table spoon lying flat: 0.175 long along x (handle on -x, bowl 0.05 x 0.035 on +x); 0.03 kg; origin at the centre of its footprint's base",
    );
    add(
        "milk",
        vec![cuboid([0.065, 0.065, 0.195], 0.0, 0.0, 0.0)],
        dynamic(1.0),
        "milk carton: 0.065 x 0.065 x 0.195; 1.0 kg full; origin at the centre of its base",
    );
    add(
        "pancake-maker",
        vec![cyl(0.15, 0.06, 0.0)],
        dynamic(2.2),
        "electric pancake maker: r 0.15 (30 cm plate) x 0.06 high; 2.2 kg; origin at the centre of its base",
    );
    add(
        "tray",
        vec![cuboid([0.45, 0.32, 0.02], 0.0, 0.0, 0.0)],
        dynamic(0.6),
        "serving tray: 0.45 x 0.32 x 0.02; 0.6 kg; origin at the centre of its base",
    );
    add(
        "box",
        vec![cuboid([0.30, 0.20, 0.15], 0.0, 0.0, 0.0)],
        dynamic(0.4),
        "cardboard box: 0.30 x 0.20 x 0.15; 0.4 kg; origin at the centre of its base",
    );
    add(
        "counter",
        vec![cuboid([0.60, 1.20, 0.90], 0.0, 0.0, 0.0)],
        fixed.clone(),
        "kitchen counter (static): 0.60 deep (x) x 1.20 wide (y) x 0.90 high; origin at the centre of its base on the floor, top at z + 0.90",
    );
    add(
        "stove",
        vec![cuboid([0.60, 0.60, 0.90], 0.0, 0.0, 0.0)],
        fixed.clone(),
        "stove (static): 0.60 x 0.60 x 0.90 high; origin at the centre of its base, top at z + 0.90",
    );
    let leg = |x: f64, y: f64| cuboid([0.05, 0.05, 0.71], x, y, 0.0);
    add(
        "table",
        vec![
            cuboid([0.80, 1.20, 0.04], 0.0, 0.0, 0.71),
            leg(0.35, 0.55),
            leg(-0.35, 0.55),
            leg(0.35, -0.55),
            leg(-0.35, -0.55),
        ],
        fixed.clone(),
        "dining table (static): top 0.80 (x) x 1.20 (y) x 0.04 on four legs, 0.75 high; origin at the centre of its base on the floor, top at z + 0.75",
    );
    add(
        "floor",
        vec![cuboid([20.0, 20.0, 0.10], 0.0, 0.0, -0.10)],
        fixed,
        "floor (static): 20 x 20 slab; origin at the centre of its TOP surface (the floor level)",
    );
    c
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn every_catalog_type_rests_on_its_origin() {
        for t in Catalog::household().types() {
            let o = t.instantiate("o", Pose::identity()).unwrap();
            let (lo, _) = o.aabb();
            let expected = if t.name() == "floor" { -0.10 } else { 0.0 };
            assert!(
                (lo[2] - expected).abs() < 1e-5,
                "{}: base at {} instead of {expected}",
                t.name(),
                lo[2]
            );
        }
    }

    #[test]
    fn has_the_issue_types() {
        let c = Catalog::household();
        for n in [
            "mug",
            "cup",
            "plate",
            "bowl",
            "bottle",
            "pot",
            "pan",
            "spatula",
            "pancake-maker",
            "tray",
            "counter",
            "table",
            "box",
        ] {
            assert!(c.contains(n), "{n}");
        }
        let e = c.get("teapot").unwrap_err().to_string();
        assert!(e.contains("teapot") && e.contains("mug"), "{e}");
    }
}
