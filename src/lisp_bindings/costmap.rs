//! Scheme module `spatula/costmap`: constraint constructors, costmaps, their samples and
//! pictures.

use std::path::PathBuf;
use std::sync::Arc;

use steel::gc::ShareableMut;
use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    boolean, count, custom, error, fail, finite, list, make_list, name, options, pose_value, show,
    string, world, SResult,
};
use super::render::camera_arg;
use super::state::current_state;
use crate::costmap::{
    check_constraint, costmap_png, Anchor, Constraint, Costmap, CostmapOptions, CostmapSampler,
    Frame, PictureOptions, Region, Relation, YawMode,
};
use crate::world::World;

/// A constraint in Scheme, from `(on 'counter)`, `(placing 'mug)`, ...
#[derive(Clone, Debug)]
pub struct ConstraintValue(pub Constraint);

impl Custom for ConstraintValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(format!("#<constraint {}>", self.0.describe())))
    }

    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<ConstraintValue>()
            .is_some_and(|o| o.0 == self.0)
    }
}

/// A costmap in Scheme: the map, the world it was built in (for pictures) and its own
/// sample stream (for `costmap-sample`).
#[derive(Clone, Debug)]
pub struct CostmapValue {
    map: Arc<Costmap>,
    world: World,
    stream: CostmapSampler,
}

impl Custom for CostmapValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        let g = self.map.grid();
        Some(Ok(format!(
            "#<costmap {}x{} cells of {} m, {} > 0: {}>",
            g.nx(),
            g.ny(),
            g.resolution(),
            self.map.support_cells(),
            self.map.describe()
        )))
    }
}

/// A costmap's sample stream, from `(make-costmap-sampler cm seed)`.
#[derive(Clone, Debug)]
pub struct CostmapSamplerValue(pub CostmapSampler);

impl Custom for CostmapSamplerValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(format!("#<costmap-sampler {} drawn>", self.0.drawn())))
    }
}

/// The next pose of a costmap sampler value, if `v` is one.
pub fn next_costmap_sample(v: &SteelVal) -> Option<SteelVal> {
    let SteelVal::Custom(c) = v else {
        return None;
    };
    let mut guard = c.write();
    let s = guard
        .as_any_ref_mut()
        .downcast_mut::<CostmapSamplerValue>()?;
    s.0.next().map(|p| pose_value(&p))
}

/// A costmap value for Scheme, with its own sample stream seeded from the session.
pub(super) fn costmap_value(map: Arc<Costmap>, world: World) -> SResult<SteelVal> {
    let seed = current_state().lock().next_seed();
    costmap_value_seeded(map, world, seed)
}

/// A costmap value whose sample stream starts from `seed` (the session's seeds untouched).
pub(super) fn costmap_value_seeded(
    map: Arc<Costmap>,
    world: World,
    seed: u64,
) -> SResult<SteelVal> {
    let stream = map.sampler(seed);
    CostmapValue { map, world, stream }.into_steelval()
}

fn constraint(c: Constraint) -> SResult<SteelVal> {
    ConstraintValue(c).into_steelval()
}

fn costmap_arg(fname: &str, v: &SteelVal) -> SResult<CostmapValue> {
    custom::<CostmapValue>(v).ok_or_else(|| {
        error(format!(
            "{fname}: the costmap must come from make-costmap, got {}",
            show(v)
        ))
    })
}

/// A point `(x y)` or an object's name.
fn anchor_arg(fname: &str, what: &str, v: &SteelVal) -> SResult<Anchor> {
    match v {
        SteelVal::SymbolV(_) | SteelVal::StringV(_) => Ok(Anchor::Object(name(fname, what, v)?)),
        SteelVal::ListV(l) if l.len() == 2 => Ok(Anchor::Point(
            finite(fname, what, &l[0])?,
            finite(fname, what, &l[1])?,
        )),
        _ => Err(error(format!(
            "{fname}: {what} must be an object such as 'plate or a point (x y) in metres, got {}",
            show(v)
        ))),
    }
}

fn spatial(fname: &str, relation: Relation, a: &[SteelVal]) -> SResult<SteelVal> {
    let reference = name(fname, "the reference object", &a[0])?;
    let mut frame = Frame::Robot(None);
    let mut distance = relation.default_distance();
    let keys: &[&str] = match relation {
        Relation::Near | Relation::FarFrom => &["distance"],
        _ => &["frame"],
    };
    for (k, v) in options(fname, &a[1..], keys)? {
        match k.as_str() {
            "distance" => distance = finite(fname, "'distance (metres)", &v)?,
            _ => {
                let f = name(fname, "'frame ('world or a robot)", &v)?;
                frame = if f == "world" {
                    Frame::World
                } else {
                    Frame::Robot(Some(f))
                };
            }
        }
    }
    let c = Constraint::Spatial {
        relation,
        reference,
        frame,
        distance,
    };
    check_constraint(&c).map_err(fail(fname))?;
    constraint(c)
}

const COSTMAP_KEYS: &[&str] = &["resolution", "gap", "tolerance"];

/// The constraints and options of `(make-costmap w c ... 'key value ...)`; lists of
/// constraints are flattened.
fn costmap_args(fname: &str, rest: &[SteelVal]) -> SResult<(Vec<Constraint>, CostmapOptions)> {
    let mut constraints = Vec::new();
    let mut k = 0;
    while k < rest.len() {
        match &rest[k] {
            SteelVal::SymbolV(s) if COSTMAP_KEYS.contains(&s.as_str()) => break,
            SteelVal::ListV(l) => {
                for v in l.iter() {
                    constraints.push(constraint_arg(fname, v)?);
                }
            }
            v => constraints.push(constraint_arg(fname, v)?),
        }
        k += 1;
    }
    let mut o = CostmapOptions::default();
    for (key, v) in options(fname, &rest[k..], COSTMAP_KEYS)? {
        match key.as_str() {
            "resolution" => o.resolution = finite(fname, "'resolution (metres)", &v)?,
            "gap" => o.gap = finite(fname, "'gap (metres)", &v)?,
            _ => o.surface_tolerance = finite(fname, "'tolerance (metres)", &v)?,
        }
    }
    Ok((constraints, o))
}

fn constraint_arg(fname: &str, v: &SteelVal) -> SResult<Constraint> {
    custom::<ConstraintValue>(v).map(|c| c.0).ok_or_else(|| {
        error(format!(
            "{fname}: expected a constraint such as (on 'counter), (placing 'mug), (reachable 'pr2 'left), (occupancy); got {}",
            show(v)
        ))
    })
}

/// The `spatula/costmap` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/costmap");

    scheme_fn!(m, "placing", "object", |a| {
        constraint(Constraint::Placing(name(
            "placing",
            "the object placed",
            &a[0],
        )?))
    });
    scheme_fn!(m, "region", "x0 y0 x1 y1", |a| {
        const F: &str = "region";
        let v: Vec<f64> = a
            .iter()
            .map(|x| finite(F, "a corner coordinate (metres)", x))
            .collect::<SResult<_>>()?;
        let c = Constraint::Region(Region::new(v[0], v[1], v[2], v[3]));
        check_constraint(&c).map_err(fail(F))?;
        constraint(c)
    });
    scheme_fn!(m, "on", "support . options", |a| {
        const F: &str = "on";
        let support = name(F, "the support", &a[0])?;
        let mut shrink = true;
        for (_, v) in options(F, &a[1..], &["shrink"])? {
            shrink = boolean(F, "'shrink", &v)?;
        }
        constraint(Constraint::On { support, shrink })
    });
    scheme_fn!(m, "reachable", "robot arm . options", |a| {
        const F: &str = "reachable";
        let robot = name(F, "the robot", &a[0])?;
        let arm = name(F, "the arm", &a[1])?;
        let (mut inner, mut outer, mut sigma) = (0.3, 0.95, None);
        for (k, v) in options(F, &a[2..], &["inner", "outer", "gaussian"])? {
            match k.as_str() {
                "inner" => inner = finite(F, "'inner (a fraction of the reach)", &v)?,
                "outer" => outer = finite(F, "'outer (a fraction of the reach)", &v)?,
                _ => sigma = Some(finite(F, "'gaussian (σ in metres)", &v)?),
            }
        }
        let c = Constraint::Reachable {
            robot,
            arm,
            inner,
            outer,
            sigma,
        };
        check_constraint(&c).map_err(fail(F))?;
        constraint(c)
    });
    scheme_fn!(m, "gaussian", "center sigma", |a| {
        const F: &str = "gaussian";
        let center = anchor_arg(F, "the centre", &a[0])?;
        let sigma = match &a[1] {
            SteelVal::ListV(l) if l.len() == 2 => (
                finite(F, "σx (metres)", &l[0])?,
                finite(F, "σy (metres)", &l[1])?,
            ),
            v => {
                let s = finite(F, "σ (metres, or a list (σx σy))", v)?;
                (s, s)
            }
        };
        let c = Constraint::Gaussian { center, sigma };
        check_constraint(&c).map_err(fail(F))?;
        constraint(c)
    });
    scheme_fn!(m, "visibility-range", "camera [max-distance]", |a| {
        const F: &str = "visibility-range";
        let camera = camera_arg(F, &a[0])?;
        let max_distance = match a.get(1) {
            Some(v) => finite(F, "the detection distance (metres)", v)?,
            None => 2.5,
        };
        let c = Constraint::VisibilityRange {
            camera,
            max_distance,
        };
        check_constraint(&c).map_err(fail(F))?;
        constraint(c)
    });
    scheme_fn!(m, "occupancy", ". options", |a| {
        const F: &str = "occupancy";
        let (mut padding, mut ignore) = (0.02, Vec::new());
        for (k, v) in options(F, a, &["padding", "ignore"])? {
            match k.as_str() {
                "padding" => padding = finite(F, "'padding (metres)", &v)?,
                _ => {
                    ignore = list(F, "'ignore (a list of objects)", &v)?
                        .iter()
                        .map(|n| name(F, "an ignored object", n))
                        .collect::<SResult<_>>()?
                }
            }
        }
        let c = Constraint::Occupancy { padding, ignore };
        check_constraint(&c).map_err(fail(F))?;
        constraint(c)
    });
    scheme_fn!(m, "left-of", "object . options", |a| spatial(
        "left-of",
        Relation::LeftOf,
        a
    ));
    scheme_fn!(m, "right-of", "object . options", |a| spatial(
        "right-of",
        Relation::RightOf,
        a
    ));
    scheme_fn!(m, "behind", "object . options", |a| spatial(
        "behind",
        Relation::Behind,
        a
    ));
    scheme_fn!(m, "in-front-of", "object . options", |a| spatial(
        "in-front-of",
        Relation::InFrontOf,
        a
    ));
    scheme_fn!(m, "near", "object . options", |a| spatial(
        "near",
        Relation::Near,
        a
    ));
    scheme_fn!(m, "far-from", "object . options", |a| spatial(
        "far-from",
        Relation::FarFrom,
        a
    ));
    scheme_fn!(m, "fixed-yaw", "yaw", |a| {
        let c = Constraint::Orientation(YawMode::Fixed(finite(
            "fixed-yaw",
            "the yaw (radians)",
            &a[0],
        )?));
        constraint(c)
    });
    scheme_fn!(m, "random-yaw", "", |_a| constraint(
        Constraint::Orientation(YawMode::Random)
    ));
    scheme_fn!(m, "keep-orientation", "", |_a| constraint(
        Constraint::Orientation(YawMode::Keep)
    ));
    scheme_fn!(m, "facing", "target", |a| {
        let c = Constraint::Facing(anchor_arg("facing", "the target", &a[0])?);
        check_constraint(&c).map_err(fail("facing"))?;
        constraint(c)
    });
    scheme_fn!(m, "constraint?", "value", |a| {
        Ok(SteelVal::BoolV(custom::<ConstraintValue>(&a[0]).is_some()))
    });

    scheme_fn!(m, "make-costmap", "world . constraints-then-options", |a| {
        const F: &str = "make-costmap";
        let w = world(F, &a[0])?;
        let (constraints, opts) = costmap_args(F, &a[1..])?;
        let map = Arc::new(Costmap::build(&w, &constraints, &opts).map_err(fail(F))?);
        costmap_value(map, w)
    });
    scheme_fn!(m, "costmap?", "value", |a| {
        Ok(SteelVal::BoolV(custom::<CostmapValue>(&a[0]).is_some()))
    });
    scheme_fn!(m, "costmap-sample", "costmap", |a| {
        const F: &str = "costmap-sample";
        let SteelVal::Custom(c) = &a[0] else {
            return Err(costmap_arg(F, &a[0]).err().unwrap_or_else(|| error(F)));
        };
        let mut guard = c.write();
        let Some(cm) = guard.as_any_ref_mut().downcast_mut::<CostmapValue>() else {
            drop(guard);
            return Err(costmap_arg(F, &a[0]).err().unwrap_or_else(|| error(F)));
        };
        let p = cm.stream.next().expect("costmap streams are infinite");
        Ok(pose_value(&p))
    });
    scheme_fn!(m, "costmap-samples", "costmap n", |a| {
        const F: &str = "costmap-samples";
        let n = count(F, "the number of samples", &a[1])?;
        if n > 10_000_000 {
            return Err(error(format!(
                "{F}: {n} samples is too many for a list; take at most 10000000, or use costmap-poseo for a lazy stream"
            )));
        }
        let SteelVal::Custom(c) = &a[0] else {
            return Err(costmap_arg(F, &a[0]).err().unwrap_or_else(|| error(F)));
        };
        let mut guard = c.write();
        let Some(cm) = guard.as_any_ref_mut().downcast_mut::<CostmapValue>() else {
            drop(guard);
            return Err(costmap_arg(F, &a[0]).err().unwrap_or_else(|| error(F)));
        };
        let poses: Vec<SteelVal> = (&mut cm.stream)
            .take(n as usize)
            .map(|p| pose_value(&p))
            .collect();
        Ok(make_list(poses))
    });
    scheme_fn!(m, "costmap-value", "costmap x y", |a| {
        const F: &str = "costmap-value";
        let cm = costmap_arg(F, &a[0])?;
        let x = finite(F, "x (metres)", &a[1])?;
        let y = finite(F, "y (metres)", &a[2])?;
        Ok(SteelVal::NumV(cm.map.value(x, y)))
    });
    scheme_fn!(m, "costmap-covers?", "costmap pose", |a| {
        const F: &str = "costmap-covers?";
        let cm = costmap_arg(F, &a[0])?;
        let p = super::convert::pose(F, "the pose", &a[1])?;
        let [x, y, _] = p.xyz();
        Ok(SteelVal::BoolV(cm.map.value(x, y) > 0.0))
    });
    scheme_fn!(m, "costmap-region", "costmap", |a| {
        let g = costmap_arg("costmap-region", &a[0])?;
        let r = g.map.grid().region();
        Ok(make_list(
            [r.x.0, r.y.0, r.x.1, r.y.1]
                .into_iter()
                .map(SteelVal::NumV)
                .collect(),
        ))
    });
    scheme_fn!(m, "costmap-cells", "costmap", |a| {
        let g = costmap_arg("costmap-cells", &a[0])?;
        Ok(SteelVal::IntV(g.map.support_cells() as isize))
    });
    scheme_fn!(m, "costmap-constraints", "costmap", |a| {
        let g = costmap_arg("costmap-constraints", &a[0])?;
        Ok(make_list(
            g.map
                .constraints()
                .iter()
                .map(|c| SteelVal::StringV(c.describe().into()))
                .collect(),
        ))
    });
    // The make-costmap call that builds the costmap again in the world named so.
    scheme_fn!(m, "%costmap-form", "costmap world-name", |a| {
        const F: &str = "%costmap-form";
        let cm = costmap_arg(F, &a[0])?;
        let w = name(F, "the world's name", &a[1])?;
        let text = cm.map.to_scheme(&w);
        let d =
            crate::robot::Datum::parse(&text).map_err(|e| error(format!("{F}: {e}: {text}")))?;
        Ok(super::convert::datum_value(&d))
    });
    scheme_fn!(m, "make-costmap-sampler", "costmap seed", |a| {
        const F: &str = "make-costmap-sampler";
        let cm = costmap_arg(F, &a[0])?;
        // A negative integer is a 64-bit seed's bit pattern (Steel's integers are signed):
        // how a designator's printed query names its stream's seed.
        let seed = match &a[1] {
            SteelVal::IntV(i) if *i < 0 => *i as i64 as u64,
            v => count(F, "the seed (an integer)", v)?,
        };
        CostmapSamplerValue(cm.map.sampler(seed)).into_steelval()
    });
    scheme_fn!(m, "costmap->png", "costmap file . options", |a| {
        const F: &str = "costmap->png";
        let cm = costmap_arg(F, &a[0])?;
        let file = string(F, "the file name", &a[1])?;
        let path = PathBuf::from(&file);
        let mut o = PictureOptions::default();
        for (k, v) in options(F, &a[2..], &["samples", "width", "seed"])? {
            match k.as_str() {
                "samples" => o.samples = count(F, "'samples", &v)?.min(1_000_000) as usize,
                "width" => o.width = count(F, "'width (pixels)", &v)?.min(u32::MAX as u64) as u32,
                _ => o.seed = count(F, "'seed", &v)?,
            }
        }
        costmap_png(&cm.world, &cm.map, &path, &o).map_err(fail(F))?;
        Ok(SteelVal::StringV(file.into()))
    });
    m
}
