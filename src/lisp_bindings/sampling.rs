//! Scheme module `spatula/sampling`: seeded pose samplers and the session's seed stream.

use steel::gc::ShareableMut;
use steel::rvals::{Custom, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, count, error, fail, finite, name, options, pose, pose_value, show, world,
    Native, SResult,
};
use super::state::current_state;
use crate::costmap::{is_pose_on, PoseOnOptions, PoseOnSampler, YawMode};

/// A pose sampler in Scheme: `(make-pose-sampler w 'plate 'mug seed)`.
#[derive(Clone, Debug)]
pub struct SamplerValue(pub PoseOnSampler);

impl Custom for SamplerValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(format!("#<pose-sampler {} drawn>", self.0.drawn())))
    }
}

fn sampler_options(
    fname: &str,
    rest: &[SteelVal],
    seed: u64,
) -> Result<PoseOnOptions, steel::rerrs::SteelErr> {
    let mut o = PoseOnOptions {
        seed,
        ..PoseOnOptions::default()
    };
    for (k, v) in options(fname, rest, &["yaw", "gap", "tolerance"])? {
        match k.as_str() {
            "yaw" => {
                o.yaw = match &v {
                    SteelVal::SymbolV(s) if s.as_str() == "keep" => YawMode::Keep,
                    SteelVal::SymbolV(s) if s.as_str() == "random" => YawMode::Random,
                    SteelVal::SymbolV(_) => {
                        return Err(error(format!(
                            "{fname}: 'yaw must be 'keep, 'random or an angle in radians, got {}",
                            show(&v)
                        )))
                    }
                    _ => YawMode::Fixed(finite(fname, "'yaw (radians)", &v)?),
                }
            }
            "gap" => o.gap = finite(fname, "'gap (metres)", &v)?,
            _ => o.surface_tolerance = finite(fname, "'tolerance (metres)", &v)?,
        }
    }
    Ok(o)
}

/// The `spatula/sampling` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/sampling");

    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!(
        "make-pose-sampler",
        "world support object seed . options",
        make_pose_sampler
    ),
    native!("sampler-next!", "sampler", sampler_next),
    native!(
        "pose-on?",
        "world support object pose . options",
        pose_on_support
    ),
    native!("session-seed", "", session_seed),
    native!("set-seed!", "seed", set_seed),
    native!("next-seed!", "", next_seed),
];

fn make_pose_sampler(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let support = name(fname, "the support", &a[1])?;
    let object = name(fname, "the object", &a[2])?;
    let seed = count(fname, "the seed", &a[3])?;
    let opts = sampler_options(fname, &a[4..], seed)?;
    SamplerValue(PoseOnSampler::new(&w, &support, &object, opts).map_err(fail(fname))?)
        .into_steelval()
}

fn sampler_next(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let not_a_sampler = || {
        error(format!(
            "{fname}: the sampler must come from make-pose-sampler or make-costmap-sampler, got {}",
            show(&a[0])
        ))
    };
    if let Some(p) = super::costmap::next_costmap_sample(&a[0]) {
        return Ok(p);
    }
    let SteelVal::Custom(c) = &a[0] else {
        return Err(not_a_sampler());
    };
    let mut guard = c.write();
    let s = guard
        .as_any_ref_mut()
        .downcast_mut::<SamplerValue>()
        .ok_or_else(not_a_sampler)?;
    Ok(pose_value(&s.0.next_pose().map_err(fail(fname))?))
}

fn pose_on_support(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let support = name(fname, "the support", &a[1])?;
    let object = name(fname, "the object", &a[2])?;
    let p = pose(fname, "the pose", &a[3])?;
    let opts = sampler_options(fname, &a[4..], 0)?;
    Ok(SteelVal::BoolV(
        is_pose_on(&w, &support, &object, &p, &opts).map_err(fail(fname))?,
    ))
}

fn session_seed(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::IntV(current_state().lock().seed as isize))
}

fn set_seed(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let seed = count(fname, "the seed", &a[0])?;
    let shared = current_state();
    let mut s = shared.lock();
    s.seed = seed;
    s.seeds_drawn = 0;
    Ok(SteelVal::Void)
}

fn next_seed(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    // Steel integers are isize: keep seeds in the positive i63 range.
    Ok(SteelVal::IntV(
        (current_state().lock().next_seed() >> 1) as isize,
    ))
}
