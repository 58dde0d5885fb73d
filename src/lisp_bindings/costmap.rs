//! Scheme module `spatula/costmap`: constraint constructors, costmaps, their samples and
//! pictures.

use std::path::PathBuf;
use std::sync::Arc;

use steel::gc::ShareableMut;
use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, boolean, count, custom, error, fail, finite, list, make_list, name, options,
    pose_value, show, string, world, Native, SResult,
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
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("placing", "object", placing),
    native!("region", "x0 y0 x1 y1", region),
    native!("on", "support . options", on),
    native!("inside", "container", inside),
    native!("reachable", "robot arm . options", reachable),
    native!("gaussian", "center sigma", gaussian),
    native!(
        "visibility-range",
        "camera [max-distance]",
        visibility_range
    ),
    native!("occupancy", ". options", occupancy),
    native!("left-of", "object . options", left_of),
    native!("right-of", "object . options", right_of),
    native!("behind", "object . options", behind),
    native!("in-front-of", "object . options", in_front_of),
    native!("near", "object . options", near),
    native!("far-from", "object . options", far_from),
    native!("fixed-yaw", "yaw", fixed_yaw),
    native!("random-yaw", "", random_yaw),
    native!("keep-orientation", "", keep_orientation),
    native!("facing", "target", facing),
    native!("constraint?", "value", is_constraint),
    native!(
        "make-costmap",
        "world . constraints-then-options",
        make_costmap
    ),
    native!("costmap?", "value", is_costmap),
    native!("costmap-sample", "costmap", costmap_sample),
    native!("costmap-samples", "costmap n", costmap_samples),
    native!("costmap-value", "costmap x y", costmap_value_at),
    native!("costmap-covers?", "costmap pose", is_costmap_covers),
    native!("costmap-region", "costmap", costmap_region),
    native!("costmap-cells", "costmap", costmap_cells),
    native!("costmap-constraints", "costmap", costmap_constraints),
    native!("%costmap-form", "costmap world-name", costmap_form),
    native!("make-costmap-sampler", "costmap seed", make_costmap_sampler),
    native!("costmap->png", "costmap file . options", costmap_to_png),
];

fn placing(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    constraint(Constraint::Placing(name(
        "placing",
        "the object placed",
        &a[0],
    )?))
}

fn region(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let v: Vec<f64> = a
        .iter()
        .map(|x| finite(fname, "a corner coordinate (metres)", x))
        .collect::<SResult<_>>()?;
    let c = Constraint::Region(Region::new(v[0], v[1], v[2], v[3]));
    check_constraint(&c).map_err(fail(fname))?;
    constraint(c)
}

fn on(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let support = name(fname, "the support", &a[0])?;
    let mut shrink = true;
    for (_, v) in options(fname, &a[1..], &["shrink"])? {
        shrink = boolean(fname, "'shrink", &v)?;
    }
    constraint(Constraint::On { support, shrink })
}

fn inside(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let container = name(fname, "the container", &a[0])?;
    constraint(Constraint::Inside { container })
}

fn reachable(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let robot = name(fname, "the robot", &a[0])?;
    let arm = name(fname, "the arm", &a[1])?;
    let (mut inner, mut outer, mut sigma) = (0.3, 0.95, None);
    for (k, v) in options(fname, &a[2..], &["inner", "outer", "gaussian"])? {
        match k.as_str() {
            "inner" => inner = finite(fname, "'inner (a fraction of the reach)", &v)?,
            "outer" => outer = finite(fname, "'outer (a fraction of the reach)", &v)?,
            _ => sigma = Some(finite(fname, "'gaussian (σ in metres)", &v)?),
        }
    }
    let c = Constraint::Reachable {
        robot,
        arm,
        inner,
        outer,
        sigma,
    };
    check_constraint(&c).map_err(fail(fname))?;
    constraint(c)
}

fn gaussian(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let center = anchor_arg(fname, "the centre", &a[0])?;
    let sigma = match &a[1] {
        SteelVal::ListV(l) if l.len() == 2 => (
            finite(fname, "σx (metres)", &l[0])?,
            finite(fname, "σy (metres)", &l[1])?,
        ),
        v => {
            let s = finite(fname, "σ (metres, or a list (σx σy))", v)?;
            (s, s)
        }
    };
    let c = Constraint::Gaussian { center, sigma };
    check_constraint(&c).map_err(fail(fname))?;
    constraint(c)
}

fn visibility_range(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let camera = camera_arg(fname, &a[0])?;
    let max_distance = match a.get(1) {
        Some(v) => finite(fname, "the detection distance (metres)", v)?,
        None => 2.5,
    };
    let c = Constraint::VisibilityRange {
        camera,
        max_distance,
    };
    check_constraint(&c).map_err(fail(fname))?;
    constraint(c)
}

fn occupancy(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (mut padding, mut ignore) = (0.02, Vec::new());
    for (k, v) in options(fname, a, &["padding", "ignore"])? {
        match k.as_str() {
            "padding" => padding = finite(fname, "'padding (metres)", &v)?,
            _ => {
                ignore = list(fname, "'ignore (a list of objects)", &v)?
                    .iter()
                    .map(|n| name(fname, "an ignored object", n))
                    .collect::<SResult<_>>()?
            }
        }
    }
    let c = Constraint::Occupancy { padding, ignore };
    check_constraint(&c).map_err(fail(fname))?;
    constraint(c)
}

fn left_of(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    spatial("left-of", Relation::LeftOf, a)
}

fn right_of(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    spatial("right-of", Relation::RightOf, a)
}

fn behind(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    spatial("behind", Relation::Behind, a)
}

fn in_front_of(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    spatial("in-front-of", Relation::InFrontOf, a)
}

fn near(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    spatial("near", Relation::Near, a)
}

fn far_from(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    spatial("far-from", Relation::FarFrom, a)
}

fn fixed_yaw(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let c = Constraint::Orientation(YawMode::Fixed(finite(
        "fixed-yaw",
        "the yaw (radians)",
        &a[0],
    )?));
    constraint(c)
}

fn random_yaw(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    constraint(Constraint::Orientation(YawMode::Random))
}

fn keep_orientation(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    constraint(Constraint::Orientation(YawMode::Keep))
}

fn facing(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let c = Constraint::Facing(anchor_arg(fname, "the target", &a[0])?);
    check_constraint(&c).map_err(fail("facing"))?;
    constraint(c)
}

fn is_constraint(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(custom::<ConstraintValue>(&a[0]).is_some()))
}

fn make_costmap(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let (constraints, opts) = costmap_args(fname, &a[1..])?;
    let map = Arc::new(Costmap::build(&w, &constraints, &opts).map_err(fail(fname))?);
    costmap_value(map, w)
}

fn is_costmap(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(custom::<CostmapValue>(&a[0]).is_some()))
}

fn costmap_sample(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let SteelVal::Custom(c) = &a[0] else {
        return Err(costmap_arg(fname, &a[0])
            .err()
            .unwrap_or_else(|| error(fname)));
    };
    let mut guard = c.write();
    let Some(cm) = guard.as_any_ref_mut().downcast_mut::<CostmapValue>() else {
        drop(guard);
        return Err(costmap_arg(fname, &a[0])
            .err()
            .unwrap_or_else(|| error(fname)));
    };
    let p = cm.stream.next().expect("costmap streams are infinite");
    Ok(pose_value(&p))
}

fn costmap_samples(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let n = count(fname, "the number of samples", &a[1])?;
    if n > 10_000_000 {
        return Err(error(format!(
            "{fname}: {n} samples is too many for a list; take at most 10000000, or use costmap-poseo for a lazy stream"
        )));
    }
    let SteelVal::Custom(c) = &a[0] else {
        return Err(costmap_arg(fname, &a[0])
            .err()
            .unwrap_or_else(|| error(fname)));
    };
    let mut guard = c.write();
    let Some(cm) = guard.as_any_ref_mut().downcast_mut::<CostmapValue>() else {
        drop(guard);
        return Err(costmap_arg(fname, &a[0])
            .err()
            .unwrap_or_else(|| error(fname)));
    };
    let poses: Vec<SteelVal> = (&mut cm.stream)
        .take(n as usize)
        .map(|p| pose_value(&p))
        .collect();
    Ok(make_list(poses))
}

fn costmap_value_at(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let cm = costmap_arg(fname, &a[0])?;
    let x = finite(fname, "x (metres)", &a[1])?;
    let y = finite(fname, "y (metres)", &a[2])?;
    Ok(SteelVal::NumV(cm.map.value(x, y)))
}

fn is_costmap_covers(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let cm = costmap_arg(fname, &a[0])?;
    let p = super::convert::pose(fname, "the pose", &a[1])?;
    let [x, y, _] = p.xyz();
    Ok(SteelVal::BoolV(cm.map.value(x, y) > 0.0))
}

fn costmap_region(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let g = costmap_arg(fname, &a[0])?;
    let r = g.map.grid().region();
    Ok(make_list(
        [r.x.0, r.y.0, r.x.1, r.y.1]
            .into_iter()
            .map(SteelVal::NumV)
            .collect(),
    ))
}

fn costmap_cells(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let g = costmap_arg(fname, &a[0])?;
    Ok(SteelVal::IntV(g.map.support_cells() as isize))
}

fn costmap_constraints(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let g = costmap_arg(fname, &a[0])?;
    Ok(make_list(
        g.map
            .constraints()
            .iter()
            .map(|c| SteelVal::StringV(c.describe().into()))
            .collect(),
    ))
}

/// The make-costmap call that builds the costmap again in the world named so.
fn costmap_form(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let cm = costmap_arg(fname, &a[0])?;
    let w = name(fname, "the world's name", &a[1])?;
    let text = cm.map.to_scheme(&w);
    let d =
        crate::robot::Datum::parse(&text).map_err(|e| error(format!("{fname}: {e}: {text}")))?;
    Ok(super::convert::datum_value(&d))
}

fn make_costmap_sampler(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let cm = costmap_arg(fname, &a[0])?;
    // A negative integer is a 64-bit seed's bit pattern (Steel's integers are signed):
    // how a designator's printed query names its stream's seed.
    let seed = match &a[1] {
        SteelVal::IntV(i) if *i < 0 => *i as i64 as u64,
        v => count(fname, "the seed (an integer)", v)?,
    };
    CostmapSamplerValue(cm.map.sampler(seed)).into_steelval()
}

fn costmap_to_png(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let cm = costmap_arg(fname, &a[0])?;
    let file = string(fname, "the file name", &a[1])?;
    super::convert::writable(fname)?;
    let path = PathBuf::from(&file);
    let mut o = PictureOptions::default();
    for (k, v) in options(fname, &a[2..], &["samples", "width", "seed"])? {
        match k.as_str() {
            "samples" => o.samples = count(fname, "'samples", &v)?.min(1_000_000) as usize,
            "width" => o.width = count(fname, "'width (pixels)", &v)?.min(u32::MAX as u64) as u32,
            _ => o.seed = count(fname, "'seed", &v)?,
        }
    }
    costmap_png(&cm.world, &cm.map, &path, &o).map_err(fail(fname))?;
    Ok(SteelVal::StringV(file.into()))
}
