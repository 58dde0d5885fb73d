//! The `spatula/projection` module: the world seed `(vary ...)` varies the belief state
//! by, each variation applied in Rust (`crate::projection::variation`), and the note a plan
//! leaves of the failure it ended with, for `spatula project`.

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{add_functions, error, finite, list, name, show, world, Native, SResult};
use super::state::{current_state, UnhandledFailure};
use crate::projection::variation::{self, Variation, VariationError};

/// `(world-seed)`: the seed of the world `vary` makes, or `#f` (the world as written).
fn world_seed(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(match current_state().lock().world_seed {
        Some(k) => SteelVal::IntV(k as isize),
        None => SteelVal::BoolV(false),
    })
}

const KNOWN: &str = "(pose-noise [object] sigma yaw-sigma), (present object probability), (start-region robot (x0 y0) (x1 y1)), (custom procedure)";

fn point(fname: &str, what: &str, v: &SteelVal) -> SResult<[f64; 2]> {
    let xs = list(fname, what, v)?;
    match xs.as_slice() {
        [x, y] => Ok([finite(fname, what, x)?, finite(fname, what, y)?]),
        _ => Err(error(format!(
            "{fname}: {what} must be a point (x y), got {}",
            show(v)
        ))),
    }
}

/// A variation written as data: `(pose-noise 0.02 0.1)`, `(present mondamin 0.8)`, ...
fn parse(fname: &str, v: &SteelVal) -> SResult<Variation> {
    let items = list(fname, "a variation", v)?;
    let head = items.first().and_then(|h| match h {
        SteelVal::SymbolV(s) => Some(s.to_string()),
        _ => None,
    });
    let unknown = || {
        error(format!(
            "{fname}: unknown variation {}; known: {KNOWN}",
            show(v)
        ))
    };
    let args = &items[1.min(items.len())..];
    match (head.as_deref(), args) {
        (Some("pose-noise"), [s, y]) => Ok(Variation::PoseNoise {
            object: None,
            sigma: finite(fname, "pose-noise's sigma", s)?,
            sigma_yaw: finite(fname, "pose-noise's yaw sigma", y)?,
        }),
        (Some("pose-noise"), [o, s, y]) => Ok(Variation::PoseNoise {
            object: Some(name(fname, "pose-noise's object", o)?),
            sigma: finite(fname, "pose-noise's sigma", s)?,
            sigma_yaw: finite(fname, "pose-noise's yaw sigma", y)?,
        }),
        (Some("present"), [o, p]) => Ok(Variation::Present {
            object: name(fname, "present's object", o)?,
            probability: finite(fname, "present's probability", p)?,
        }),
        (Some("start-region"), [r, lo, hi]) => Ok(Variation::StartRegion {
            robot: name(fname, "start-region's robot", r)?,
            lo: point(fname, "start-region's first corner", lo)?,
            hi: point(fname, "start-region's second corner", hi)?,
        }),
        _ => Err(unknown()),
    }
}

fn raise(fname: &str, e: VariationError) -> steel::rerrs::SteelErr {
    if let VariationError::Invalid(why) = &e {
        current_state().lock().unhandled = Some(UnhandledFailure {
            kind: "invalid-world".into(),
            message: why.clone(),
            step: None,
            designator: None,
            check: None,
        });
    }
    error(format!("{fname}: {e}"))
}

/// `(%check-variation world spec)`: the spec parsed and checked against the world; `#t`.
/// `(custom procedure)` is the Scheme side's.
fn check_variation(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "vary";
    let _ = fname;
    let w = world(F, &a[0])?;
    parse(F, &a[1])?.check(&w).map_err(|e| raise(F, e))?;
    Ok(SteelVal::BoolV(true))
}

/// `(%vary-step world spec index)`: the world varied by the spec, variation `index` of
/// the list, as the session's world seed has it.
fn vary_step(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "vary";
    let w = world(F, &a[0])?;
    let v = parse(F, &a[1])?;
    let index = super::convert::count(F, "the variation's index", &a[2])? as usize;
    let seed = current_state()
        .lock()
        .world_seed
        .ok_or_else(|| error(format!("{F}: no world seed (spatula run --world-seed K)")))?;
    let mut varied = Default::default();
    let out = v
        .apply_noting(&w, seed, index, &mut varied)
        .map_err(|e| raise(F, e))?;
    let state = current_state();
    let mut s = state.lock();
    s.varied.quantities.extend(varied.quantities);
    s.varied.placed.extend(varied.placed);
    drop(s);
    super::world::world_value(out)
}

/// `(%custom-seed index)`: the seed a `(custom procedure)` at `index` gets.
fn custom_seed(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "vary";
    let index = super::convert::count(F, "the variation's index", &a[0])? as usize;
    let seed = current_state().lock().world_seed.unwrap_or(0);
    Ok(SteelVal::IntV(variation::custom_seed(seed, index) as isize))
}

/// `(%check-varied before after)`: `after` when the objects the variation moved stand
/// clear of each other and on the map; else an `invalid world` error.
fn check_varied(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "vary";
    let before = world(F, &a[0])?;
    let after = world(F, &a[1])?;
    current_state().lock().varied_from = Some(before.clone());
    variation::check_varied(&before, &after).map_err(|e| raise(F, e))?;
    Ok(a[1].clone())
}

/// `(%note-unhandled! kind message designator step)`: the failure a top-level plan ends
/// with, kept for `spatula project` (with the check that turned the designator's last
/// candidate down, when it is a location that gave up).
fn note_unhandled(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let kind = name(fname, "the kind", &a[0])?;
    let message = super::convert::string(fname, "the message", &a[1])?;
    let d = super::designators::designator_of(&a[2]);
    let step = match &a[3] {
        SteelVal::StringV(s) => Some(s.to_string()),
        _ => None,
    };
    let check = d
        .as_ref()
        .and_then(|d| d.chain().lock().last_rejection.clone());
    current_state().lock().unhandled = Some(UnhandledFailure {
        kind,
        message,
        step,
        designator: d.map(|d| d.description()),
        check,
    });
    Ok(SteelVal::Void)
}

/// The `spatula/projection` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/projection");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("world-seed", "", world_seed),
    native!("%check-variation", "world spec", check_variation),
    native!("%vary-step", "world spec index", vary_step),
    native!("%custom-seed", "index", custom_seed),
    native!("%check-varied", "before after", check_varied),
    native!(
        "%note-unhandled!",
        "kind message designator step",
        note_unhandled
    ),
];
