//! Scheme module `spatula/designator-core`: designator values, their descriptions, the plans
//! location designators compile into, the chain state resolution keeps, and the parallel
//! search (`%designator-search!`). The relational search is Scheme (`lib/designators.scm`).

use std::sync::Arc;

use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    count, custom, error, fail, list, make_list, name, number, pose, pose_value, show, string,
    symbol, world, SResult,
};
use super::costmap::costmap_value;
use crate::costmap::{Costmap, CostmapError, CostmapOptions};
use crate::designators::resolve::Search;
use crate::designators::{self, Designator, Kind, Validator, Value};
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

/// A validator as Scheme data: `(stable cup-1)`, `(collision-free floor)`.
fn validator_spec(v: &Validator) -> SteelVal {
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
    scheme_fn!(m, "make-designator", "kind description", |a| {
        const F: &str = "make-designator";
        let kind = name(F, "the kind (location, object or action)", &a[0])?;
        designator_value(parse(F, &kind, &a[1])?)
    });
    scheme_fn!(m, "designator?", "value", |a| {
        Ok(SteelVal::BoolV(custom::<DesignatorValue>(&a[0]).is_some()))
    });
    scheme_fn!(m, "designator-kind", "designator", |a| {
        Ok(symbol(
            designator_arg("designator-kind", &a[0])?.kind().name(),
        ))
    });
    scheme_fn!(m, "designator-properties", "designator", |a| {
        let d = designator_arg("designator-properties", &a[0])?;
        let items = d
            .properties()
            .iter()
            .map(|p| Ok(make_list(vec![symbol(&p.key), to_scheme(&p.value)?])))
            .collect::<SResult<Vec<_>>>()?;
        Ok(make_list(items))
    });
    scheme_fn!(m, "designator-get", "designator key", |a| {
        let d = designator_arg("designator-get", &a[0])?;
        let key = name("designator-get", "the key", &a[1])?;
        match d.get(&key) {
            Some(v) => to_scheme(v),
            None => Ok(SteelVal::BoolV(false)),
        }
    });
    scheme_fn!(m, "designator-description", "designator", |a| {
        let d = designator_arg("designator-description", &a[0])?;
        d.description().into_steelval()
    });
    scheme_fn!(m, "designator-index", "designator", |a| {
        Ok(SteelVal::IntV(
            designator_arg("designator-index", &a[0])?.index() as isize,
        ))
    });
    scheme_fn!(m, "designator-fresh", "designator", |a| {
        designator_value(designator_arg("designator-fresh", &a[0])?.fresh())
    });
    scheme_fn!(m, "designator-tried", "designator", |a| {
        let d = designator_arg("designator-tried", &a[0])?;
        let n = d.chain().lock().tried;
        Ok(SteelVal::IntV(n as isize))
    });
    scheme_fn!(m, "designator-rejections", "designator", |a| {
        let d = designator_arg("designator-rejections", &a[0])?;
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
    });
    scheme_fn!(m, "designator-failure", "designator", |a| {
        let d = designator_arg("designator-failure", &a[0])?;
        let state = d.chain().lock();
        match &state.failure {
            Some(f) if state.solutions.len() <= d.index() => f.as_str().into_steelval(),
            _ => Ok(SteelVal::BoolV(false)),
        }
    });
    // The chain's internals, for lib/designators.scm.
    scheme_fn!(m, "%designator-next", "designator", |a| {
        designator_value(designator_arg("%designator-next", &a[0])?.next())
    });
    scheme_fn!(m, "%designator-nested", "designator", |a| {
        let d = designator_arg("%designator-nested", &a[0])?;
        let items = designators::nested(&d)
            .into_iter()
            .map(|n| DesignatorValue(Arc::new(n.clone())).into_steelval())
            .collect::<SResult<Vec<_>>>()?;
        Ok(make_list(items))
    });
    scheme_fn!(m, "%designator-world", "designator", |a| {
        let d = designator_arg("%designator-world", &a[0])?;
        let w = d.chain().lock().world.clone();
        match w {
            Some(w) => super::world::world_value(w),
            None => Ok(SteelVal::BoolV(false)),
        }
    });
    // The designator as the data it was written as: (an object ((type counter))).
    scheme_fn!(m, "%designator-form", "designator", |a| {
        let d = designator_arg("%designator-form", &a[0])?;
        let text = d.description();
        let datum = crate::robot::Datum::parse(&text)
            .map_err(|e| error(format!("%designator-form: {e}: {text}")))?;
        Ok(super::convert::datum_value(&datum))
    });
    // The seed of the chain's candidate stream, or the one its first search will draw.
    scheme_fn!(m, "%designator-seed", "designator", |a| {
        let d = designator_arg("%designator-seed", &a[0])?;
        let started = d.chain().lock().sampler.as_ref().map(|s| s.seed());
        let seed = started.unwrap_or_else(|| super::state::current_state().lock().peek_seed());
        Ok(SteelVal::IntV(seed as isize))
    });
    scheme_fn!(m, "%designator-set-world!", "designator world", |a| {
        let d = designator_arg("%designator-set-world!", &a[0])?;
        let w = world("%designator-set-world!", &a[1])?;
        d.chain().lock().world = Some(w);
        Ok(SteelVal::Void)
    });
    // With `search?` #f (designator->query), the plan is made without touching the chain:
    // no seed drawn, no candidate stream started over, nothing recorded.
    scheme_fn!(
        m,
        "%location-plan",
        "designator world names [search?]",
        |a| {
            const F: &str = "reference";
            let d = designator_arg(F, &a[0])?;
            let w: World = world(F, &a[1])?;
            let names = list(F, "the nested names", &a[2])?
                .iter()
                .map(|n| name(F, "a nested designator's object", n))
                .collect::<SResult<Vec<_>>>()?;
            let plan = designators::plan(&d, &w, &names)
                .map_err(|e| error(format!("{F}: {}: {e}", d.description())))?;
            let map = match Costmap::build(&w, &plan.constraints, &CostmapOptions::default()) {
                Ok(m) => Arc::new(m),
                // No place satisfies the constraints: the designator has no solution, which a
                // plan may recover from; anything else is a mistake in the designator.
                Err(
                    e @ (CostmapError::ZeroProduct { .. }
                    | CostmapError::EmptyRegion(_)
                    | CostmapError::NoSurface(_)),
                ) => {
                    return Ok(make_list(vec![
                        SteelVal::BoolV(false),
                        e.to_string().into_steelval()?,
                    ]))
                }
                Err(e) => return Err(error(format!("{F}: {}: {e}", d.description()))),
            };
            let search = !matches!(a.get(3), Some(SteelVal::BoolV(false)));
            if search {
                // The candidate stream continues across next-solution while the world stays
                // the same; in a changed world it starts over from that world's costmap.
                let mut state = d.chain().lock();
                let same = state
                    .world
                    .as_ref()
                    .is_some_and(|old| old.similar(&w, 1e-6));
                if state.sampler.is_none() || !same {
                    let seed = super::state::current_state().lock().next_seed();
                    state.set_sampler(map.sampler(seed), w.clone());
                }
                state.plan = Some(plan.clone());
            }
            let shared = super::state::current_state();
            if let Some(rec) = shared.lock().recorded_costmaps.as_mut().filter(|_| search) {
                // One picture per designator chain and world.
                let description = d.description();
                let seen = rec
                    .iter()
                    .any(|r| Arc::ptr_eq(&r.chain, d.chain()) && r.world.similar(&w, 1e-6));
                if !seen {
                    rec.push(super::state::RecordedCostmap {
                        description,
                        world: w.clone(),
                        map: map.clone(),
                        solutions: Vec::new(),
                        chain: d.chain().clone(),
                    });
                }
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
    );
    scheme_fn!(m, "%designator-draw!", "designator", |a| {
        let d = designator_arg("%designator-draw!", &a[0])?;
        // The relational search asks for one candidate at a time: the place to stop it.
        if let Some(why) = super::state::current_state().lock().overdue() {
            return Err(error(format!("reference: {}: {why}", d.description())));
        }
        let next = d.chain().lock().draw();
        match next {
            Some(p) => Ok(pose_value(&p)),
            None => Ok(SteelVal::BoolV(false)),
        }
    });
    scheme_fn!(
        m,
        "%designator-search!",
        "designator world max-samples min-distance threads",
        |a| {
            const F: &str = "reference";
            let d = designator_arg(F, &a[0])?;
            let w = world(F, &a[1])?;
            let max_samples = count(F, "max-samples", &a[2])?;
            let min_distance = number(F, "min-distance", &a[3])?;
            let threads = count(F, "threads", &a[4])? as usize;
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
            match search.next(&mut state) {
                Ok(Some(p)) => Ok(pose_value(&p)),
                Ok(None) => Ok(SteelVal::BoolV(false)),
                Err(e) => Err(error(format!("{F}: {}: {e}", d.description()))),
            }
        }
    );
    scheme_fn!(m, "%default-threads", "", |_a| {
        Ok(SteelVal::IntV(
            designators::resolve::default_threads() as isize
        ))
    });
    scheme_fn!(m, "%designator-reject!", "designator reason", |a| {
        let d = designator_arg("%designator-reject!", &a[0])?;
        let why = string("%designator-reject!", "the reason", &a[1])?;
        d.chain().lock().reject(&why);
        Ok(SteelVal::Void)
    });
    scheme_fn!(
        m,
        "%designator-start-search!",
        "designator max-samples",
        |a| {
            let d = designator_arg("%designator-start-search!", &a[0])?;
            let max_samples = count("%designator-start-search!", "max-samples", &a[1])?;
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
    );
    scheme_fn!(m, "%designator-fail!", "designator message", |a| {
        let d = designator_arg("%designator-fail!", &a[0])?;
        let why = string("%designator-fail!", "the message", &a[1])?;
        d.chain().lock().fail(why);
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "%set-search-trace!", "on?", |a| {
        let SteelVal::BoolV(on) = a[0] else {
            return Err(error(format!(
                "set-designator-parameter!: trace must be #t or #f, got {}",
                show(&a[0])
            )));
        };
        super::state::current_state().lock().trace_search = on;
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "%search-trace?", "", |_a| {
        Ok(SteelVal::BoolV(
            super::state::current_state().lock().trace_search,
        ))
    });
    scheme_fn!(m, "%designator-summary", "designator", |a| {
        let d = designator_arg("%designator-summary", &a[0])?;
        let s = d.chain().lock().summary();
        s.into_steelval()
    });
    scheme_fn!(m, "%designator-solutions", "designator", |a| {
        let d = designator_arg("%designator-solutions", &a[0])?;
        let state = d.chain().lock();
        let items = state
            .solutions
            .iter()
            .map(to_scheme)
            .collect::<SResult<_>>()?;
        Ok(make_list(items))
    });
    scheme_fn!(m, "%designator-add-solution!", "designator value", |a| {
        let d = designator_arg("%designator-add-solution!", &a[0])?;
        let v = value_of("%designator-add-solution!", &a[1])?;
        d.chain().lock().add_solution(v);
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "%designator-candidates", "designator", |a| {
        let d = designator_arg("%designator-candidates", &a[0])?;
        let state = d.chain().lock();
        match &state.candidates {
            Some(c) => Ok(make_list(c.iter().map(to_scheme).collect::<SResult<_>>()?)),
            None => Ok(SteelVal::BoolV(false)),
        }
    });
    scheme_fn!(
        m,
        "%designator-set-candidates!",
        "designator candidates",
        |a| {
            const F: &str = "%designator-set-candidates!";
            let d = designator_arg(F, &a[0])?;
            let c = list(F, "the candidates", &a[1])?
                .iter()
                .map(|v| value_of(F, v))
                .collect::<SResult<Vec<_>>>()?;
            d.chain().lock().candidates = Some(c);
            Ok(SteelVal::Void)
        }
    );
    m
}
