//! Scheme module `spatula/world`: worlds, objects, poses, types and shapes.

use std::path::Path;

use steel::rvals::{Custom, CustomType, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, boolean, custom, error, fail, finite, list, make_list, name, options, pose,
    pose_value, show, string, symbol, symbols, world, Native, SResult,
};
use super::state::current_state;
use crate::world::{
    kitchen_world, mesh_shape, Geometry, MeshMode, Motion, ObjectOptions, ObjectType, Physical,
    Pose, Shape, World,
};

impl Custom for World {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(self.to_string()))
    }

    // Without this, Steel's `equal?` (and so miniKanren's `==`) says any two worlds are
    // equal. Two worlds are equal when they are the same value.
    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<World>()
            .is_some_and(|o| self.same_value(o))
    }
}

/// A collision shape built in Scheme, e.g. `(cylinder-shape 0.04 0.1)`.
#[derive(Clone, Debug)]
pub struct ShapeValue(pub Shape);

impl Custom for ShapeValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        let s = &self.0;
        let at = if *s.local_pose() == Pose::identity() {
            String::new()
        } else {
            format!(" at {}", s.local_pose())
        };
        Some(Ok(format!("#<shape {}{at}>", s.geometry().describe())))
    }

    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<ShapeValue>()
            .is_some_and(|o| o.0 == self.0)
    }
}

fn shape_list(fname: &str, v: &SteelVal) -> SResult<Vec<Shape>> {
    let items = match v {
        SteelVal::Custom(_) => vec![v.clone()],
        _ => list(fname, "shapes", v)?,
    };
    if items.is_empty() {
        return Err(error(format!(
            "{fname}: shapes must be a non-empty list of shapes such as (list (box-shape 0.3 0.2 0.1))"
        )));
    }
    items
        .iter()
        .map(|s| {
            custom::<ShapeValue>(s).map(|s| s.0).ok_or_else(|| {
                error(format!(
                    "{fname}: shapes must be made by box-shape, cylinder-shape, sphere-shape, capsule-shape, frustum-shape or mesh-shape; got {}",
                    show(s)
                ))
            })
        })
        .collect()
}

/// The object named by argument 1 in the world of argument 0.
fn object_arg(fname: &str, a: &[SteelVal]) -> SResult<std::sync::Arc<crate::world::Object>> {
    let w = world(fname, &a[0])?;
    let o = w
        .object(&name(fname, "the name", &a[1])?)
        .map_err(fail(fname))?
        .clone();
    Ok(o)
}

pub(super) fn world_value(w: World) -> SResult<SteelVal> {
    use steel::rvals::IntoSteelVal;
    w.into_steelval()
}

fn shape_value(s: Shape) -> SResult<SteelVal> {
    use steel::rvals::IntoSteelVal;
    ShapeValue(s).into_steelval()
}

fn bounds_value((lo, hi): ([f64; 3], [f64; 3])) -> SteelVal {
    let l = |v: [f64; 3]| make_list(v.iter().map(|x| SteelVal::NumV(*x)).collect());
    make_list(vec![l(lo), l(hi)])
}

fn pair(key: &str, v: SteelVal) -> SteelVal {
    make_list(vec![symbol(key), v])
}

/// The `spatula/world` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/world");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("make-world", "", make_world),
    native!("kitchen-world", "", default_kitchen),
    native!("current-world", "", current_world),
    native!("set-current-world!", "world", set_current_world),
    native!("world?", "value", is_world),
    native!("world-copy", "world", world_copy),
    native!(
        "similar-world?",
        "world1 world2 [tolerance]",
        is_similar_world
    ),
    native!(
        "assert-object",
        "world type name pose . options",
        assert_object
    ),
    native!("retract-object", "world name", retract_object),
    native!("attach", "world object holder [arm]", attach),
    native!("holder", "world object", holder),
    native!("holding-arm", "world object", holding_arm),
    native!("detach", "world object", detach),
    native!("attached", "world holder", attached),
    native!("object-names", "world", object_names),
    native!("object?", "world name", is_object),
    native!("similar-names", "world name", similar_names),
    native!("object-type", "world name", object_type),
    native!("object-info", "world name", object_info),
    native!("object-bounds", "world name", object_bounds),
    native!("pose", "world name", pose_of_name),
    native!("assert-pose", "world name pose", assert_pose),
    native!("make-pose", "x y z [yaw]", make_pose),
    native!("pose?", "value", is_pose),
    native!("pose-distance", "pose1 pose2", pose_distance),
    native!("pose-yaw", "pose", pose_yaw),
    native!("pose-compose", "pose-a pose-b", pose_compose),
    native!("pose-relative", "from to", pose_relative),
    native!("object-types", "world", object_types),
    native!("object-type-info", "world type", object_type_info),
    native!(
        "define-object-type",
        "world name shapes . options",
        define_object_type
    ),
    native!("box-shape", "x y z", box_shape),
    native!("cylinder-shape", "radius height", cylinder_shape),
    native!("sphere-shape", "radius", sphere_shape),
    native!("capsule-shape", "radius length", capsule_shape),
    native!(
        "frustum-shape",
        "bottom-radius top-radius height",
        frustum_shape
    ),
    native!("mesh-shape", "path [mode] [scale]", mesh_shape_of_file),
    native!("shape-at", "shape pose", shape_at),
    native!("world-snapshot", "world", world_snapshot),
];

fn make_world(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    world_value(World::new())
}

fn default_kitchen(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    world_value(kitchen_world())
}

fn current_world(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    world_value(current_state().lock().current_world.clone())
}

fn set_current_world(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    current_state().lock().current_world = w;
    Ok(SteelVal::Void)
}

fn is_world(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(custom::<World>(&a[0]).is_some()))
}

fn world_copy(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    world_value(world(fname, &a[0])?.clone())
}

fn is_similar_world(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w1, w2) = (world(fname, &a[0])?, world(fname, &a[1])?);
    let tol = match a.get(2) {
        Some(v) => finite(fname, "tolerance (metres and radians)", v)?,
        None => 1e-6,
    };
    if tol < 0.0 {
        return Err(error(format!(
            "{fname}: the tolerance must be >= 0 (metres and radians), got {}",
            show(&a[2])
        )));
    }
    Ok(SteelVal::BoolV(w1.similar(&w2, tol)))
}

fn assert_object(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let ty = name(fname, "the type", &a[1])?;
    let n = name(fname, "the name", &a[2])?;
    let p = pose(fname, "the pose", &a[3])?;
    let mut opts = ObjectOptions::default();
    for (k, v) in options(fname, &a[4..], &["mass", "friction", "static", "shapes"])? {
        match k.as_str() {
            "mass" => opts.mass = Some(finite(fname, "'mass (kg)", &v)?),
            "friction" => opts.friction = Some(finite(fname, "'friction", &v)?),
            "static" => opts.fixed = Some(boolean(fname, "'static", &v)?),
            _ => opts.shapes = Some(shape_list(fname, &v)?),
        }
    }
    world_value(w.assert_object(&ty, &n, p, &opts).map_err(fail(fname))?)
}

fn retract_object(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    world_value(
        w.retract(&name(fname, "the name", &a[1])?)
            .map_err(fail(fname))?,
    )
}

fn attach(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let object = name(fname, "the object", &a[1])?;
    let holder = name(fname, "the holder", &a[2])?;
    let held = match a.get(3) {
        Some(arm) => w.attach_in_arm(&object, &holder, &name(fname, "the arm", arm)?),
        None => w.attach(&object, &holder),
    };
    world_value(held.map_err(fail(fname))?)
}

fn holder(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let object = name(fname, "the object", &a[1])?;
    w.object(&object).map_err(fail(fname))?;
    Ok(w.holder(&object).map_or(SteelVal::BoolV(false), symbol))
}

fn holding_arm(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let object = name(fname, "the object", &a[1])?;
    w.object(&object).map_err(fail(fname))?;
    Ok(w.holding_arm(&object)
        .map_or(SteelVal::BoolV(false), symbol))
}

fn detach(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    world_value(
        w.detach(&name(fname, "the object", &a[1])?)
            .map_err(fail(fname))?,
    )
}

fn attached(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let holder = name(fname, "the holder", &a[1])?;
    w.object(&holder).map_err(fail(fname))?;
    Ok(symbols(&w.attached_to(&holder)))
}

fn object_names(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(symbols(&world(fname, &a[0])?.names()))
}

fn is_object(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    Ok(SteelVal::BoolV(match &a[1] {
        SteelVal::SymbolV(s) | SteelVal::StringV(s) => w.contains(s),
        _ => false,
    }))
}

fn similar_names(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the name", &a[1])?;
    Ok(symbols(&w.similar_names(&n)))
}

fn object_type(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let o = object_arg(fname, a)?;
    Ok(symbol(o.type_name()))
}

fn object_info(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let o = object_arg(fname, a)?;
    let shapes = o
        .parts()
        .iter()
        .flat_map(|p| p.shapes.iter())
        .map(|s| shape_value(s.clone()))
        .collect::<SResult<Vec<_>>>()?;
    Ok(make_list(vec![
        pair("type", symbol(o.type_name())),
        pair("pose", pose_value(o.pose())),
        pair("mass", SteelVal::NumV(o.mass())),
        pair("friction", SteelVal::NumV(o.friction())),
        pair("static", SteelVal::BoolV(o.motion() == Motion::Static)),
        pair("bounds", bounds_value(o.aabb())),
        pair("shapes", make_list(shapes)),
    ]))
}

fn object_bounds(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let e = w
        .resolve(&name(fname, "the name", &a[1])?)
        .map_err(fail(fname))?;
    Ok(bounds_value(w.entity_aabb(e)))
}

fn pose_of_name(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let e = w
        .resolve(&name(fname, "the name", &a[1])?)
        .map_err(fail(fname))?;
    Ok(pose_value(&w.entity_pose(e)))
}

fn assert_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the name", &a[1])?;
    let p = pose(fname, "the pose", &a[2])?;
    world_value(w.move_object(&n, p).map_err(fail(fname))?)
}

fn make_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let x = finite(fname, "x (metres)", &a[0])?;
    let y = finite(fname, "y (metres)", &a[1])?;
    let z = finite(fname, "z (metres)", &a[2])?;
    let yaw = match a.get(3) {
        Some(v) => finite(fname, "yaw (radians)", v)?,
        None => 0.0,
    };
    Ok(pose_value(&Pose::from_xyz_yaw(x, y, z, yaw)))
}

fn is_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(pose(fname, "value", &a[0]).is_ok()))
}

fn pose_distance(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::NumV(
        pose(fname, "pose1", &a[0])?.distance(&pose(fname, "pose2", &a[1])?),
    ))
}

fn pose_yaw(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::NumV(pose(fname, "the pose", &a[0])?.yaw()))
}

fn pose_compose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let p = pose(fname, "the first pose", &a[0])?;
    let q = pose(fname, "the second pose", &a[1])?;
    Ok(pose_value(&p.compose(&q)))
}

fn pose_relative(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let p = pose(fname, "the reference pose", &a[0])?;
    let q = pose(fname, "the pose", &a[1])?;
    Ok(pose_value(&Pose::from_isometry(
        p.isometry().inverse() * q.isometry(),
    )))
}

fn object_types(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(symbols(&world(fname, &a[0])?.catalog().names()))
}

fn object_type_info(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let t = w
        .catalog()
        .get(&name(fname, "the type", &a[1])?)
        .map_err(fail(fname))?
        .clone();
    Ok(SteelVal::StringV(t.doc().into()))
}

fn define_object_type(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the type name", &a[1])?;
    let shapes = shape_list(fname, &a[2])?;
    let mut physical = Physical {
        mass: 1.0,
        friction: 0.5,
        motion: Motion::Dynamic,
    };
    let mut doc = format!("user type `{n}`");
    for (k, v) in options(fname, &a[3..], &["mass", "friction", "static", "doc"])? {
        match k.as_str() {
            "mass" => physical.mass = finite(fname, "'mass (kg)", &v)?,
            "friction" => physical.friction = finite(fname, "'friction", &v)?,
            "static" => {
                physical.motion = if boolean(fname, "'static", &v)? {
                    Motion::Static
                } else {
                    Motion::Dynamic
                }
            }
            _ => doc = string(fname, "'doc", &v)?,
        }
    }
    let t = ObjectType::new(&n, shapes, physical, &doc).map_err(fail(fname))?;
    world_value(w.with_type(t))
}

fn box_shape(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let size = [
        finite(fname, "x size (metres)", &a[0])?,
        finite(fname, "y size (metres)", &a[1])?,
        finite(fname, "z size (metres)", &a[2])?,
    ];
    shape_value(Shape::new(Geometry::Box { size }).map_err(fail(fname))?)
}

fn cylinder_shape(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let radius = finite(fname, "radius (metres)", &a[0])?;
    let height = finite(fname, "height (metres)", &a[1])?;
    shape_value(Shape::new(Geometry::Cylinder { radius, height }).map_err(fail(fname))?)
}

fn sphere_shape(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let radius = finite(fname, "radius (metres)", &a[0])?;
    shape_value(Shape::new(Geometry::Sphere { radius }).map_err(fail(fname))?)
}

fn capsule_shape(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let radius = finite(fname, "radius (metres)", &a[0])?;
    let length = finite(fname, "length (metres)", &a[1])?;
    shape_value(Shape::new(Geometry::Capsule { radius, length }).map_err(fail(fname))?)
}

fn frustum_shape(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let bottom_radius = finite(fname, "bottom radius (metres)", &a[0])?;
    let top_radius = finite(fname, "top radius (metres)", &a[1])?;
    let height = finite(fname, "height (metres)", &a[2])?;
    shape_value(
        Shape::new(Geometry::Frustum {
            bottom_radius,
            top_radius,
            height,
        })
        .map_err(fail(fname))?,
    )
}

fn mesh_shape_of_file(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let path = string(fname, "the path", &a[0])?;
    let mode = match a.get(1) {
        None => MeshMode::Convex,
        Some(v) => match name(fname, "the mode", v)?.as_str() {
            "convex" => MeshMode::Convex,
            "triangles" => MeshMode::Triangles,
            other => {
                return Err(error(format!(
                    "{fname}: mode must be 'convex (the hull, for objects that move) or 'triangles (exact, for static objects), got '{other}"
                )))
            }
        },
    };
    let scale = match a.get(2) {
        None => [1.0; 3],
        Some(SteelVal::ListV(l)) if l.len() == 3 => {
            let v: Vec<f64> = l
                .iter()
                .map(|x| finite(fname, "scale", x))
                .collect::<SResult<_>>()?;
            [v[0], v[1], v[2]]
        }
        Some(v) => {
            let s = finite(fname, "scale (a number or a list (sx sy sz))", v)?;
            [s; 3]
        }
    };
    let path = super::convert::readable(fname, Path::new(&path))?;
    shape_value(mesh_shape(&path, mode, scale).map_err(fail(fname))?)
}

fn shape_at(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let s = custom::<ShapeValue>(&a[0]).ok_or_else(|| {
        error(format!(
            "{fname}: the shape must be made by a *-shape function, got {}",
            show(&a[0])
        ))
    })?;
    let p = pose(fname, "the pose (in the object frame)", &a[1])?;
    shape_value(s.0.placed(p))
}

fn world_snapshot(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::StringV(world(fname, &a[0])?.snapshot().into()))
}
