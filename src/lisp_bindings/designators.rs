//! Scheme module `spatula/designator-core`: designator values, their descriptions, the plans
//! location designators compile into, the chain state resolution keeps, and the parallel
//! search (`%designator-search!`). The relational search is Scheme (`lib/designators.scm`).

use std::sync::Arc;

use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, count, custom, error, fail, list, make_list, name, number, pose, pose_value,
    show, string, symbol, world, Native, SResult,
};
use super::costmap::costmap_value;

use crate::designators::resolve::Search;
use crate::designators::{self, Designator, Kind, Prepared, Validator, Value};
use crate::world::World;

/// A designator in Scheme.
#[derive(Clone, Debug)]
pub struct DesignatorValue(pub Arc<Designator>);

impl Custom for DesignatorValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        let d = &self.0;
        let state = d.chain().lock();
        let what = match state.solutions.get(d.index()) {
            Some(v) => format!(" = {}", v.short()),
            None if state.failure.is_some() && state.solutions.len() == d.index() => {
                " (no solution)".to_string()
            }
            None => String::new(),
        };
        let nth = if d.index() > 0 {
            format!(" solution {}", d.index() + 1)
        } else {
            String::new()
        };
        Some(Ok(format!("#<designator {}{nth}{what}>", d.description())))
    }

    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<DesignatorValue>()
            .is_some_and(|o| {
                Arc::ptr_eq(o.0.chain(), self.0.chain()) && o.0.index() == self.0.index()
            })
    }
}

fn designator_arg(fname: &str, v: &SteelVal) -> SResult<Arc<Designator>> {
    custom::<DesignatorValue>(v).map(|d| d.0).ok_or_else(|| {
        error(format!(
            "{fname}: expected a designator, e.g. (a location ((on counter))), got {}",
            show(v)
        ))
    })
}

/// The designator `v` holds, if it holds one.
pub(super) fn designator_of(v: &SteelVal) -> Option<Arc<Designator>> {
    custom::<DesignatorValue>(v).map(|d| d.0)
}

fn designator_value(d: Designator) -> SResult<SteelVal> {
    DesignatorValue(Arc::new(d)).into_steelval()
}

/// A property value from Scheme: nested `(an object (...))` lists become designators.
fn value_of(fname: &str, v: &SteelVal) -> SResult<Value> {
    Ok(match v {
        SteelVal::SymbolV(s) => Value::Symbol(s.to_string()),
        SteelVal::NumV(x) => Value::Number(*x),
        SteelVal::IntV(i) => Value::Number(*i as f64),
        SteelVal::StringV(s) => Value::Text(s.to_string()),
        SteelVal::Custom(_) => match custom::<DesignatorValue>(v) {
            Some(d) => Value::Designator(d.0),
            None => {
                return Err(error(format!(
                "{fname}: a designator's values are names, numbers, poses and designators; got {}",
                show(v)
            )))
            }
        },
        SteelVal::ListV(l) => {
            let items: Vec<SteelVal> = l.iter().cloned().collect();
            let head = items.first().and_then(|h| match h {
                SteelVal::SymbolV(s) => Some(s.to_string()),
                _ => None,
            });
            if matches!(head.as_deref(), Some("a" | "an")) {
                if items.len() != 3 {
                    return Err(error(format!(
                        "{fname}: a nested designator is (an object ((key value) ...)), got {}",
                        show(v)
                    )));
                }
                let kind = name(fname, "the designator's kind", &items[1])?;
                Value::Designator(Arc::new(parse(fname, &kind, &items[2])?))
            } else if let Ok(p) = pose(fname, "", v) {
                Value::Pose(p)
            } else {
                Value::List(
                    items
                        .iter()
                        .map(|x| value_of(fname, x))
                        .collect::<SResult<_>>()?,
                )
            }
        }
        other => {
            return Err(error(format!(
                "{fname}: a designator's values are names, numbers, poses and designators; got {}",
                show(other)
            )))
        }
    })
}

/// A designator from its kind and description `((key value) ...)`.
fn parse(fname: &str, kind: &str, description: &SteelVal) -> SResult<Designator> {
    let kind = Kind::parse(kind).map_err(fail(fname))?;
    let shape = || {
        error(format!(
            "{fname}: {} {} designator's description is a list of (key value) properties, e.g. ((on counter) (for cup-1)); got {}",
            kind.article(),
            kind.name(),
            show(description)
        ))
    };
    let SteelVal::ListV(props) = description else {
        return Err(shape());
    };
    let mut out = Vec::new();
    for p in props.iter() {
        let SteelVal::ListV(kv) = p else {
            return Err(shape());
        };
        let mut items = kv.iter();
        let key = match items.next() {
            Some(SteelVal::SymbolV(s)) => s.to_string(),
            _ => {
                return Err(error(format!(
                    "{fname}: each property is (key value) with a symbol key; got {}",
                    show(p)
                )))
            }
        };
        let values = items
            .map(|x| value_of(fname, x))
            .collect::<SResult<Vec<_>>>()?;
        out.push((key, values));
    }
    Designator::new(kind, out).map_err(fail(fname))
}

/// A chain solution or property value back in Scheme.
fn to_scheme(v: &Value) -> SResult<SteelVal> {
    Ok(match v {
        Value::Symbol(s) => symbol(s),
        Value::Number(x) => SteelVal::NumV(*x),
        Value::Text(s) => s.as_str().into_steelval()?,
        Value::Pose(p) => pose_value(p),
        Value::Designator(d) => DesignatorValue(d.clone()).into_steelval()?,
        Value::List(items) => make_list(items.iter().map(to_scheme).collect::<SResult<_>>()?),
    })
}

/// `("unstable" stable cup-1)`: why a candidate failing it is turned down, and the check.
fn validator_value(v: &Validator) -> SResult<SteelVal> {
    let spec = validator_spec(v);
    Ok(super::convert::cons(
        v.reason().as_str().into_steelval()?,
        spec,
    ))
}

/// A validator as Scheme data: `(stable cup-1)`, `(collision-free)`, `(drivable POSE)`.
fn validator_spec(v: &Validator) -> SteelVal {
    match v {
        Validator::Drivable(start) => return make_list(vec![symbol(v.name()), pose_value(start)]),
        Validator::Opens {
            container,
            target,
            arm,
        } => {
            return make_list(vec![
                symbol(v.name()),
                symbol(container),
                SteelVal::NumV(*target),
                opt_symbol(arm),
            ])
        }
        _ => {}
    }
    make_list(
        std::iter::once(symbol(v.name()))
            .chain(v.arguments().into_iter().map(symbol))
            .collect(),
    )
}

fn opt_symbol(s: &Option<String>) -> SteelVal {
    s.as_deref().map_or(SteelVal::BoolV(false), symbol)
}

/// The `spatula/designator-core` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/designator-core");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("make-designator", "kind description", make_designator),
    native!("designator?", "value", is_designator),
    native!("designator-kind", "designator", designator_kind),
    native!("designator-properties", "designator", designator_properties),
    native!("designator-get", "designator key", designator_get),
    native!(
        "designator-description",
        "designator",
        designator_description
    ),
    native!("designator-index", "designator", designator_index),
    native!("designator-fresh", "designator", designator_fresh),
    native!("designator-tried", "designator", designator_tried),
    native!("designator-rejections", "designator", designator_rejections),
    native!("designator-failure", "designator", designator_failure),
    native!("%designator-next", "designator", designator_next),
    native!("%designator-nested", "designator", designator_nested),
    native!("%designator-world", "designator", designator_world),
    native!("%designator-form", "designator", designator_form),
    native!("%designator-seed", "designator", designator_seed),
    native!(
        "%designator-set-world!",
        "designator world",
        designator_set_world
    ),
    native!(
        "%location-plan",
        "designator world names [search?]",
        location_plan
    ),
    native!("%designator-draw!", "designator", designator_draw),
    native!(
        "%designator-search!",
        "designator world max-samples min-distance threads",
        designator_search
    ),
    native!("%default-threads", "", default_threads),
    native!(
        "%designator-reject!",
        "designator reason",
        designator_reject
    ),
    native!(
        "%designator-start-search!",
        "designator max-samples",
        designator_start_search
    ),
    native!("%designator-fail!", "designator message", designator_fail),
    native!("%set-search-trace!", "on?", set_search_trace),
    native!("%search-trace?", "", is_search_trace),
    native!("%designator-summary", "designator", designator_summary),
    native!("%designator-solutions", "designator", designator_solutions),
    native!(
        "%designator-add-solution!",
        "designator value",
        designator_add_solution
    ),
    native!(
        "%designator-candidates",
        "designator",
        designator_candidates
    ),
    native!(
        "%designator-set-candidates!",
        "designator candidates",
        designator_set_candidates
    ),
];

fn make_designator(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let kind = name(fname, "the kind (location, object or action)", &a[0])?;
    designator_value(parse(fname, &kind, &a[1])?)
}

fn is_designator(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(custom::<DesignatorValue>(&a[0]).is_some()))
}

fn designator_kind(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(symbol(designator_arg(fname, &a[0])?.kind().name()))
}

fn designator_properties(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let items = d
        .properties()
        .iter()
        .map(|p| Ok(make_list(vec![symbol(&p.key), to_scheme(&p.value)?])))
        .collect::<SResult<Vec<_>>>()?;
    Ok(make_list(items))
}

fn designator_get(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let key = name(fname, "the key", &a[1])?;
    match d.get(&key) {
        Some(v) => to_scheme(v),
        None => Ok(SteelVal::BoolV(false)),
    }
}

fn designator_description(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    d.description().into_steelval()
}

fn designator_index(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::IntV(
        designator_arg(fname, &a[0])?.index() as isize
    ))
}

fn designator_fresh(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    designator_value(designator_arg(fname, &a[0])?.fresh())
}

fn designator_tried(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let n = d.chain().lock().tried;
    Ok(SteelVal::IntV(n as isize))
}

fn designator_rejections(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let state = d.chain().lock();
    let items = state
        .rejected
        .iter()
        .map(|(why, n)| {
            Ok(make_list(vec![
                why.as_str().into_steelval()?,
                SteelVal::IntV(*n as isize),
            ]))
        })
        .collect::<SResult<Vec<_>>>()?;
    Ok(make_list(items))
}

fn designator_failure(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let state = d.chain().lock();
    match &state.failure {
        Some(f) if state.solutions.len() <= d.index() => f.as_str().into_steelval(),
        _ => Ok(SteelVal::BoolV(false)),
    }
}

/// The chain's internals, for lib/designators.scm.
fn designator_next(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    designator_value(designator_arg(fname, &a[0])?.next())
}

fn designator_nested(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let items = designators::nested(&d)
        .into_iter()
        .map(|n| DesignatorValue(Arc::new(n.clone())).into_steelval())
        .collect::<SResult<Vec<_>>>()?;
    Ok(make_list(items))
}

fn designator_world(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let w = d.chain().lock().world.clone();
    match w {
        Some(w) => super::world::world_value(w),
        None => Ok(SteelVal::BoolV(false)),
    }
}

/// The designator as the data it was written as: (an object ((type counter))).
fn designator_form(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let text = d.description();
    let datum = crate::robot::Datum::parse(&text)
        .map_err(|e| error(format!("%designator-form: {e}: {text}")))?;
    Ok(super::convert::datum_value(&datum))
}

/// The seed of the chain's candidate stream, or the one its first search will draw.
fn designator_seed(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let started = d.chain().lock().sampler.as_ref().map(|s| s.seed());
    let seed = started.unwrap_or_else(|| super::state::current_state().lock().peek_seed());
    Ok(SteelVal::IntV(seed as isize))
}

fn designator_set_world(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let w = world(fname, &a[1])?;
    d.chain().lock().world = Some(w);
    Ok(SteelVal::Void)
}

/// With `search?` #f (designator->query), the plan is made without touching the chain:
/// no seed drawn, no candidate stream started over, nothing recorded.
fn location_plan(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "reference";
    let d = designator_arg(F, &a[0])?;
    let w: World = world(F, &a[1])?;
    let names = list(F, "the nested names", &a[2])?
        .iter()
        .map(|n| name(F, "a nested designator's object", n))
        .collect::<SResult<Vec<_>>>()?;
    let (plan, map) = match designators::prepare(&d, &w, &names)
        .map_err(|e| error(format!("{F}: {}: {e}", d.description())))?
    {
        Prepared::Ready { plan, map } => (plan, map),
        Prepared::NoPlace(why) => {
            return Ok(make_list(vec![
                SteelVal::BoolV(false),
                why.into_steelval()?,
            ]))
        }
    };
    let search = !matches!(a.get(3), Some(SteelVal::BoolV(false)));
    if search {
        let shared = super::state::current_state();
        d.chain()
            .lock()
            .search_in(&w, plan.clone(), &map, || shared.lock().next_seed());
        if let Some(record) = shared.lock().recorded_costmaps.as_mut() {
            record.keep(&d, &w, &map);
        };
    }
    let validators = plan
        .validators
        .iter()
        .map(validator_value)
        .collect::<SResult<Vec<_>>>()?;
    let costmap = if search {
        costmap_value(map, w)?
    } else {
        super::costmap::costmap_value_seeded(map, w, 0)?
    };
    Ok(make_list(vec![
        costmap,
        opt_symbol(&plan.placed),
        opt_symbol(&plan.robot),
        SteelVal::BoolV(plan.camera),
        make_list(validators),
    ]))
}

/// The most threads one search uses (as `set-designator-parameter!` allows).
const MAX_THREADS: usize = 256;

fn designator_draw(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let tried = d.chain().lock().tried;
    // The relational search asks for one candidate at a time: the place to stop it, and
    // (sandboxed) to hold it to the sandbox's samples.
    {
        let state = super::state::current_state();
        let s = state.lock();
        if let Some(why) = s.overdue() {
            return Err(error(format!("reference: {}: {why}", d.description())));
        }
        if let Some(sandbox) = &s.sandbox {
            sandbox
                .check_samples("reference", tried + 1)
                .map_err(error)?;
        }
    }
    let next = d.chain().lock().draw();
    if next.is_some() {
        super::state::current_state().lock().candidates_tried += 1;
    }
    match next {
        Some(p) => Ok(pose_value(&p)),
        None => Ok(SteelVal::BoolV(false)),
    }
}

/// In a sandboxed session, refuses a search of more candidates than the sandbox allows.
fn check_samples(fname: &str, n: u64) -> SResult<()> {
    let sandbox = super::state::current_state().lock().sandbox.clone();
    match sandbox {
        Some(s) => s.check_samples(fname, n).map_err(error),
        None => Ok(()),
    }
}

fn designator_search(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "reference";
    let d = designator_arg(F, &a[0])?;
    let w = world(F, &a[1])?;
    let max_samples = count(F, "max-samples", &a[2])?;
    check_samples(F, max_samples)?;
    let min_distance = number(F, "min-distance", &a[3])?;
    let threads = count(F, "threads", &a[4])? as usize;
    if !(1..=MAX_THREADS).contains(&threads) {
        // lib/designators.scm checks its parameter; this is the native's own bound (each
        // size of thread pool is kept for the life of the process).
        return Err(error(format!(
            "{F}: threads is {threads}; it must be from 1 to {MAX_THREADS}"
        )));
    }
    let (checks, stop) = {
        let s = super::state::current_state();
        let s = s.lock();
        (s.checks.clone(), s.stop_check())
    };
    let mut state = d.chain().lock();
    let plan = state
        .plan
        .clone()
        .ok_or_else(|| error(format!("{F}: {} has no location plan", d.description())))?;
    let search = Search {
        world: &w,
        plan: &plan,
        checks: &checks,
        max_samples,
        min_distance,
        threads,
        stop: Some(&stop),
    };
    let before = state.tried;
    let found = search.next(&mut state);
    super::state::current_state().lock().candidates_tried += state.tried.saturating_sub(before);
    match found {
        Ok(Some(p)) => Ok(pose_value(&p)),
        Ok(None) => Ok(SteelVal::BoolV(false)),
        Err(e) => Err(error(format!("{F}: {}: {e}", d.description()))),
    }
}

fn default_threads(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::IntV(
        designators::resolve::default_threads().min(MAX_THREADS) as isize,
    ))
}

fn designator_reject(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let why = string(fname, "the reason", &a[1])?;
    d.chain().lock().reject(&why);
    Ok(SteelVal::Void)
}

fn designator_start_search(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let max_samples = count(fname, "max-samples", &a[1])?;
    check_samples("reference", max_samples)?;
    let (trace, progress) = {
        let s = super::state::current_state();
        let s = s.lock();
        (s.trace_search, s.progress.clone())
    };
    if let Some(p) = &progress {
        let mut p = p.lock().unwrap_or_else(|e| e.into_inner());
        *p = designators::SearchProgress {
            description: d.description(),
            max_samples,
            active: true,
            searches: p.searches + 1,
            ..Default::default()
        };
    }
    let mut state = d.chain().lock();
    state.start_search();
    state.trace = trace;
    state.progress = progress;
    if trace {
        println!(
            "search: {} for solution {}",
            d.description(),
            state.solutions.len() + 1
        );
    }
    Ok(SteelVal::Void)
}

fn designator_fail(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let why = string(fname, "the message", &a[1])?;
    d.chain().lock().fail(why);
    Ok(SteelVal::Void)
}

fn set_search_trace(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let SteelVal::BoolV(on) = a[0] else {
        return Err(error(format!(
            "set-designator-parameter!: trace must be #t or #f, got {}",
            show(&a[0])
        )));
    };
    super::state::current_state().lock().trace_search = on;
    Ok(SteelVal::Void)
}

fn is_search_trace(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(
        super::state::current_state().lock().trace_search,
    ))
}

fn designator_summary(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let s = d.chain().lock().summary();
    s.into_steelval()
}

fn designator_solutions(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let state = d.chain().lock();
    let items = state
        .solutions
        .iter()
        .map(to_scheme)
        .collect::<SResult<_>>()?;
    Ok(make_list(items))
}

fn designator_add_solution(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let v = value_of(fname, &a[1])?;
    d.chain().lock().add_solution(v);
    Ok(SteelVal::Void)
}

fn designator_candidates(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let state = d.chain().lock();
    match &state.candidates {
        Some(c) => Ok(make_list(c.iter().map(to_scheme).collect::<SResult<_>>()?)),
        None => Ok(SteelVal::BoolV(false)),
    }
}

fn designator_set_candidates(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = designator_arg(fname, &a[0])?;
    let c = list(fname, "the candidates", &a[1])?
        .iter()
        .map(|v| value_of(fname, v))
        .collect::<SResult<Vec<_>>>()?;
    d.chain().lock().candidates = Some(c);
    Ok(SteelVal::Void)
}
