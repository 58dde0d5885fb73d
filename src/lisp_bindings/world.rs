//! Scheme module `spatula/world`: worlds, objects, poses, types and shapes.

use std::path::Path;

use steel::rvals::{Custom, CustomType, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    boolean, custom, error, fail, finite, list, make_list, name, options, pose, pose_value, show,
    string, symbol, symbols, world, SResult,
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

    scheme_fn!(m, "make-world", "", |_a| world_value(World::new()));
    scheme_fn!(m, "kitchen-world", "", |_a| world_value(kitchen_world()));
    scheme_fn!(m, "current-world", "", |_a| {
        world_value(current_state().lock().current_world.clone())
    });
    scheme_fn!(m, "set-current-world!", "world", |a| {
        let w = world("set-current-world!", &a[0])?;
        current_state().lock().current_world = w;
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "world?", "value", |a| {
        Ok(SteelVal::BoolV(custom::<World>(&a[0]).is_some()))
    });
    scheme_fn!(m, "world-copy", "world", |a| {
        world_value(world("world-copy", &a[0])?.clone())
    });
    scheme_fn!(m, "similar-world?", "world1 world2 [tolerance]", |a| {
        const F: &str = "similar-world?";
        let (w1, w2) = (world(F, &a[0])?, world(F, &a[1])?);
        let tol = match a.get(2) {
            Some(v) => finite(F, "tolerance (metres and radians)", v)?,
            None => 1e-6,
        };
        if tol < 0.0 {
            return Err(error(format!(
                "{F}: the tolerance must be >= 0 (metres and radians), got {}",
                show(&a[2])
            )));
        }
        Ok(SteelVal::BoolV(w1.similar(&w2, tol)))
    });
    scheme_fn!(m, "assert-object", "world type name pose . options", |a| {
        const F: &str = "assert-object";
        let w = world(F, &a[0])?;
        let ty = name(F, "the type", &a[1])?;
        let n = name(F, "the name", &a[2])?;
        let p = pose(F, "the pose", &a[3])?;
        let mut opts = ObjectOptions::default();
        for (k, v) in options(F, &a[4..], &["mass", "friction", "static", "shapes"])? {
            match k.as_str() {
                "mass" => opts.mass = Some(finite(F, "'mass (kg)", &v)?),
                "friction" => opts.friction = Some(finite(F, "'friction", &v)?),
                "static" => opts.fixed = Some(boolean(F, "'static", &v)?),
                _ => opts.shapes = Some(shape_list(F, &v)?),
            }
        }
        world_value(w.assert_object(&ty, &n, p, &opts).map_err(fail(F))?)
    },);
    scheme_fn!(m, "retract-object", "world name", |a| {
        const F: &str = "retract-object";
        let w = world(F, &a[0])?;
        world_value(w.retract(&name(F, "the name", &a[1])?).map_err(fail(F))?)
    });
    scheme_fn!(m, "object-names", "world", |a| {
        Ok(symbols(&world("object-names", &a[0])?.names()))
    });
    scheme_fn!(m, "object?", "world name", |a| {
        let w = world("object?", &a[0])?;
        Ok(SteelVal::BoolV(match &a[1] {
            SteelVal::SymbolV(s) | SteelVal::StringV(s) => w.contains(s),
            _ => false,
        }))
    });
    scheme_fn!(m, "similar-names", "world name", |a| {
        const F: &str = "similar-names";
        let w = world(F, &a[0])?;
        let n = name(F, "the name", &a[1])?;
        Ok(symbols(&w.similar_names(&n)))
    });
    scheme_fn!(m, "object-type", "world name", |a| {
        const F: &str = "object-type";
        let o = object_arg(F, a)?;
        Ok(symbol(o.type_name()))
    });
    scheme_fn!(m, "object-info", "world name", |a| {
        const F: &str = "object-info";
        let o = object_arg(F, a)?;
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
    });
    scheme_fn!(m, "object-bounds", "world name", |a| {
        const F: &str = "object-bounds";
        let w = world(F, &a[0])?;
        let e = w.resolve(&name(F, "the name", &a[1])?).map_err(fail(F))?;
        Ok(bounds_value(w.entity_aabb(e)))
    });
    scheme_fn!(m, "pose", "world name", |a| {
        const F: &str = "pose";
        let w = world(F, &a[0])?;
        let e = w.resolve(&name(F, "the name", &a[1])?).map_err(fail(F))?;
        Ok(pose_value(&w.entity_pose(e)))
    });
    scheme_fn!(m, "assert-pose", "world name pose", |a| {
        const F: &str = "assert-pose";
        let w = world(F, &a[0])?;
        let n = name(F, "the name", &a[1])?;
        let p = pose(F, "the pose", &a[2])?;
        world_value(w.move_object(&n, p).map_err(fail(F))?)
    });
    scheme_fn!(m, "make-pose", "x y z [yaw]", |a| {
        const F: &str = "make-pose";
        let x = finite(F, "x (metres)", &a[0])?;
        let y = finite(F, "y (metres)", &a[1])?;
        let z = finite(F, "z (metres)", &a[2])?;
        let yaw = match a.get(3) {
            Some(v) => finite(F, "yaw (radians)", v)?,
            None => 0.0,
        };
        Ok(pose_value(&Pose::from_xyz_yaw(x, y, z, yaw)))
    });
    scheme_fn!(m, "pose?", "value", |a| {
        Ok(SteelVal::BoolV(pose("pose?", "value", &a[0]).is_ok()))
    });
    scheme_fn!(m, "pose-distance", "pose1 pose2", |a| {
        const F: &str = "pose-distance";
        Ok(SteelVal::NumV(
            pose(F, "pose1", &a[0])?.distance(&pose(F, "pose2", &a[1])?),
        ))
    });
    scheme_fn!(m, "pose-yaw", "pose", |a| {
        Ok(SteelVal::NumV(pose("pose-yaw", "the pose", &a[0])?.yaw()))
    });
    scheme_fn!(m, "pose-compose", "pose-a pose-b", |a| {
        const F: &str = "pose-compose";
        let p = pose(F, "the first pose", &a[0])?;
        let q = pose(F, "the second pose", &a[1])?;
        Ok(pose_value(&p.compose(&q)))
    });
    scheme_fn!(m, "pose-relative", "from to", |a| {
        const F: &str = "pose-relative";
        let p = pose(F, "the reference pose", &a[0])?;
        let q = pose(F, "the pose", &a[1])?;
        Ok(pose_value(&Pose::from_isometry(
            p.isometry().inverse() * q.isometry(),
        )))
    });
    scheme_fn!(m, "object-types", "world", |a| {
        Ok(symbols(&world("object-types", &a[0])?.catalog().names()))
    });
    scheme_fn!(m, "object-type-info", "world type", |a| {
        const F: &str = "object-type-info";
        let w = world(F, &a[0])?;
        let t = w
            .catalog()
            .get(&name(F, "the type", &a[1])?)
            .map_err(fail(F))?
            .clone();
        Ok(SteelVal::StringV(t.doc().into()))
    });
    scheme_fn!(
        m,
        "define-object-type",
        "world name shapes . options",
        |a| {
            const F: &str = "define-object-type";
            let w = world(F, &a[0])?;
            let n = name(F, "the type name", &a[1])?;
            let shapes = shape_list(F, &a[2])?;
            let mut physical = Physical {
                mass: 1.0,
                friction: 0.5,
                motion: Motion::Dynamic,
            };
            let mut doc = format!("user type `{n}`");
            for (k, v) in options(F, &a[3..], &["mass", "friction", "static", "doc"])? {
                match k.as_str() {
                    "mass" => physical.mass = finite(F, "'mass (kg)", &v)?,
                    "friction" => physical.friction = finite(F, "'friction", &v)?,
                    "static" => {
                        physical.motion = if boolean(F, "'static", &v)? {
                            Motion::Static
                        } else {
                            Motion::Dynamic
                        }
                    }
                    _ => doc = string(F, "'doc", &v)?,
                }
            }
            let t = ObjectType::new(&n, shapes, physical, &doc).map_err(fail(F))?;
            world_value(w.with_type(t))
        },
    );
    scheme_fn!(m, "box-shape", "x y z", |a| {
        const F: &str = "box-shape";
        let size = [
            finite(F, "x size (metres)", &a[0])?,
            finite(F, "y size (metres)", &a[1])?,
            finite(F, "z size (metres)", &a[2])?,
        ];
        shape_value(Shape::new(Geometry::Box { size }).map_err(fail(F))?)
    });
    scheme_fn!(m, "cylinder-shape", "radius height", |a| {
        const F: &str = "cylinder-shape";
        let radius = finite(F, "radius (metres)", &a[0])?;
        let height = finite(F, "height (metres)", &a[1])?;
        shape_value(Shape::new(Geometry::Cylinder { radius, height }).map_err(fail(F))?)
    });
    scheme_fn!(m, "sphere-shape", "radius", |a| {
        const F: &str = "sphere-shape";
        let radius = finite(F, "radius (metres)", &a[0])?;
        shape_value(Shape::new(Geometry::Sphere { radius }).map_err(fail(F))?)
    });
    scheme_fn!(m, "capsule-shape", "radius length", |a| {
        const F: &str = "capsule-shape";
        let radius = finite(F, "radius (metres)", &a[0])?;
        let length = finite(F, "length (metres)", &a[1])?;
        shape_value(Shape::new(Geometry::Capsule { radius, length }).map_err(fail(F))?)
    });
    scheme_fn!(m, "frustum-shape", "bottom-radius top-radius height", |a| {
        const F: &str = "frustum-shape";
        let bottom_radius = finite(F, "bottom radius (metres)", &a[0])?;
        let top_radius = finite(F, "top radius (metres)", &a[1])?;
        let height = finite(F, "height (metres)", &a[2])?;
        shape_value(
            Shape::new(Geometry::Frustum {
                bottom_radius,
                top_radius,
                height,
            })
            .map_err(fail(F))?,
        )
    },);
    scheme_fn!(m, "mesh-shape", "path [mode] [scale]", |a| {
        const F: &str = "mesh-shape";
        let path = string(F, "the path", &a[0])?;
        let mode = match a.get(1) {
            None => MeshMode::Convex,
            Some(v) => match name(F, "the mode", v)?.as_str() {
                "convex" => MeshMode::Convex,
                "triangles" => MeshMode::Triangles,
                other => {
                    return Err(error(format!(
                        "{F}: mode must be 'convex (the hull, for objects that move) or 'triangles (exact, for static objects), got '{other}"
                    )))
                }
            },
        };
        let scale = match a.get(2) {
            None => [1.0; 3],
            Some(SteelVal::ListV(l)) if l.len() == 3 => {
                let v: Vec<f64> = l
                    .iter()
                    .map(|x| finite(F, "scale", x))
                    .collect::<SResult<_>>()?;
                [v[0], v[1], v[2]]
            }
            Some(v) => {
                let s = finite(F, "scale (a number or a list (sx sy sz))", v)?;
                [s; 3]
            }
        };
        shape_value(mesh_shape(Path::new(&path), mode, scale).map_err(fail(F))?)
    });
    scheme_fn!(m, "shape-at", "shape pose", |a| {
        const F: &str = "shape-at";
        let s = custom::<ShapeValue>(&a[0]).ok_or_else(|| {
            error(format!(
                "{F}: the shape must be made by a *-shape function, got {}",
                show(&a[0])
            ))
        })?;
        let p = pose(F, "the pose (in the object frame)", &a[1])?;
        shape_value(s.0.placed(p))
    });
    scheme_fn!(m, "world-snapshot", "world", |a| {
        Ok(SteelVal::StringV(
            world("world-snapshot", &a[0])?.snapshot().into(),
        ))
    });
    m
}
