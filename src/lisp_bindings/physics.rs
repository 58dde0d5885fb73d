//! Scheme module `spatula/physics`: contact and stability, and their parameters.

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, error, fail, finite, make_list, name, show, symbol, symbols, world, Native,
    SResult,
};
use super::state::current_state;
use crate::physics::{Judge, StabilityParams};
use crate::predicates;

fn point(p: [f64; 3]) -> SteelVal {
    make_list(p.iter().map(|x| SteelVal::NumV(*x)).collect())
}

/// The parameter names `set-physics-parameter!` accepts, with their docs.
pub const PARAMETERS: &[(&str, &str)] = &[
    (
        "duration",
        "simulated horizon of stable?, seconds (default 0.5)",
    ),
    ("dt", "simulation time step, seconds (default 1/240)"),
    (
        "max-translation",
        "an object moved when it travelled farther, metres (default 0.01)",
    ),
    (
        "max-rotation",
        "... or turned more, radians (default 0.0873 = 5 degrees)",
    ),
    (
        "time-until-sleep",
        "a body still this long is settled, seconds (default 0.2)",
    ),
    (
        "placement-gap",
        "lift per stack level against sinking, metres (default 0.0001)",
    ),
    (
        "neighbourhood",
        "objects this near the island take part as fixed colliders, metres (default 0.05)",
    ),
    (
        "contact-distance",
        "largest gap that counts as contact, metres (default 0.001)",
    ),
    (
        "solver-iterations",
        "velocity-solver iterations per simulation step (default 4, rapier's)",
    ),
    (
        "length-unit",
        "the size of the things simulated, metres; the solver's tolerances scale with it (default 0.1)",
    ),
    (
        "max-overlap",
        "an object starting deeper inside another is not stable, metres (default 0.002; #f: no limit)",
    ),
];

fn judge_name(j: Judge) -> &'static str {
    match j {
        Judge::Largest => "largest",
        Judge::Final => "final",
    }
}

fn get(p: &StabilityParams, key: &str) -> f64 {
    match key {
        "duration" => p.duration,
        "dt" => p.dt,
        "max-translation" => p.max_translation,
        "max-rotation" => p.max_rotation,
        "time-until-sleep" => p.time_until_sleep,
        "placement-gap" => p.placement_gap,
        "neighbourhood" => p.neighbourhood,
        "solver-iterations" => p.solver_iterations as f64,
        "length-unit" => p.length_unit,
        "max-overlap" => p.max_overlap,
        _ => p.contact.distance,
    }
}

fn set(p: &mut StabilityParams, key: &str, v: f64) {
    match key {
        "duration" => p.duration = v,
        "dt" => p.dt = v,
        "max-translation" => p.max_translation = v,
        "max-rotation" => p.max_rotation = v,
        "time-until-sleep" => p.time_until_sleep = v,
        "placement-gap" => p.placement_gap = v,
        "neighbourhood" => p.neighbourhood = v,
        // Checked to be a whole number by the caller; `validate` checks the range.
        "solver-iterations" => p.solver_iterations = v as usize,
        "length-unit" => p.length_unit = v,
        "max-overlap" => p.max_overlap = v,
        _ => p.contact.distance = v,
    }
}

/// The `spatula/physics` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/physics");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("contact?", "world a b", is_contact),
    native!("stands-on?", "world object support", is_stands_on),
    native!("contact-point", "world a b", contact_point),
    native!("contacts", "world object", contacts),
    native!("collisions", "world object", collisions),
    native!("contact-pairs", "world", contact_pairs),
    native!("stable?", "world object", is_stable),
    native!("stable-objects", "world", stable_objects),
    native!("world-stable?", "world", is_world_stable),
    native!("stability-report", "world object", stability_report),
    native!("physics-parameters", "", physics_parameters),
    native!("set-physics-parameter!", "key value", set_physics_parameter),
];

fn is_contact(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let (x, y) = (
        name(fname, "object a", &a[1])?,
        name(fname, "object b", &a[2])?,
    );
    let params = current_state().lock().checks.physics.contact;
    Ok(SteelVal::BoolV(
        predicates::contact(&w, &x, &y, &params).map_err(fail(fname))?,
    ))
}

fn is_stands_on(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let (o, s) = (
        name(fname, "the object", &a[1])?,
        name(fname, "the support", &a[2])?,
    );
    let params = current_state().lock().checks.physics.contact;
    Ok(SteelVal::BoolV(
        predicates::stands_on(&w, &o, &s, &params).map_err(fail(fname))?,
    ))
}

fn contact_point(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let (x, y) = (
        name(fname, "object a", &a[1])?,
        name(fname, "object b", &a[2])?,
    );
    let params = current_state().lock().checks.physics.contact;
    Ok(
        match predicates::contact_point(&w, &x, &y, &params).map_err(fail(fname))? {
            None => SteelVal::BoolV(false),
            Some(c) => make_list(vec![
                point(c.point1),
                point(c.point2),
                SteelVal::NumV(c.distance),
            ]),
        },
    )
}

fn contacts(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let o = name(fname, "the object", &a[1])?;
    let params = current_state().lock().checks.physics.contact;
    Ok(symbols(
        &predicates::contacts(&w, &o, &params).map_err(fail(fname))?,
    ))
}

fn collisions(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let o = name(fname, "the object", &a[1])?;
    let params = current_state().lock().checks.physics.contact;
    Ok(symbols(
        &predicates::collisions(&w, &o, &params).map_err(fail(fname))?,
    ))
}

fn contact_pairs(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let params = current_state().lock().checks.physics.contact;
    Ok(make_list(
        predicates::contact_pairs(&w, &params)
            .into_iter()
            .map(|(x, y)| make_list(vec![symbol(&x), symbol(&y)]))
            .collect(),
    ))
}

fn is_stable(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let o = name(fname, "the object", &a[1])?;
    let params = current_state().lock().checks.physics;
    Ok(SteelVal::BoolV(
        predicates::stable(&w, &o, &params).map_err(fail(fname))?,
    ))
}

fn stable_objects(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let params = current_state().lock().checks.physics;
    Ok(symbols(
        &predicates::stable_objects(&w, &params).map_err(fail(fname))?,
    ))
}

fn is_world_stable(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let params = current_state().lock().checks.physics;
    Ok(SteelVal::BoolV(
        predicates::world_stable(&w, &params).map_err(fail(fname))?,
    ))
}

fn stability_report(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let o = name(fname, "the object", &a[1])?;
    let params = current_state().lock().checks.physics;
    let r = predicates::stability_report(&w, &o, &params).map_err(fail(fname))?;
    let names = w.names();
    let rows = r
        .motions
        .iter()
        .map(|mo| {
            make_list(vec![
                symbol(&names[mo.object]),
                make_list(vec![symbol("moved"), SteelVal::BoolV(mo.moved)]),
                make_list(vec![symbol("translation"), SteelVal::NumV(mo.translation)]),
                make_list(vec![symbol("rotation"), SteelVal::NumV(mo.rotation)]),
                make_list(vec![
                    symbol("moved-at"),
                    mo.moved_at.map_or(SteelVal::BoolV(false), SteelVal::NumV),
                ]),
            ])
        })
        .collect();
    let rests_on = r
        .rest
        .map_or(SteelVal::BoolV(false), |rest| symbol(&names[rest.support]));
    let inside = r.overlaps.first().map_or(SteelVal::BoolV(false), |o| {
        make_list(vec![symbol(&names[o.other]), SteelVal::NumV(o.depth)])
    });
    Ok(make_list(vec![
        make_list(vec![symbol("simulated"), SteelVal::NumV(r.time)]),
        make_list(vec![symbol("steps"), SteelVal::IntV(r.steps as isize)]),
        make_list(vec![symbol("objects"), make_list(rows)]),
        make_list(vec![symbol("rests-on"), rests_on]),
        make_list(vec![symbol("starts-inside"), inside]),
    ]))
}

fn physics_parameters(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    let p = current_state().lock().checks.physics;
    let mut rows: Vec<SteelVal> = PARAMETERS
        .iter()
        .map(|(k, _)| {
            let v = match *k {
                "solver-iterations" => SteelVal::IntV(p.solver_iterations as isize),
                "max-overlap" if p.max_overlap.is_infinite() => SteelVal::BoolV(false),
                _ => SteelVal::NumV(get(&p, k)),
            };
            make_list(vec![symbol(k), v])
        })
        .collect();
    rows.push(make_list(vec![
        symbol("judge"),
        symbol(judge_name(p.judge)),
    ]));
    rows.push(make_list(vec![
        symbol("shortcut"),
        SteelVal::BoolV(p.shortcut),
    ]));
    Ok(make_list(rows))
}

fn set_physics_parameter(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let key = name(fname, "the key", &a[0])?;
    if key == "judge" {
        let j = match &a[1] {
            SteelVal::SymbolV(s) if s.as_str() == "largest" => Judge::Largest,
            SteelVal::SymbolV(s) if s.as_str() == "final" => Judge::Final,
            v => {
                return Err(error(format!(
                    "{fname}: 'judge is 'largest (the largest motion seen, the default) or 'final (where the object ends, the paper's); got {}",
                    show(v)
                )))
            }
        };
        current_state().lock().checks.physics.judge = j;
        return Ok(SteelVal::Void);
    }
    if key == "shortcut" {
        let SteelVal::BoolV(on) = a[1] else {
            return Err(error(format!(
                "{fname}: 'shortcut is #t (decide an object standing flat on one flat support, nothing else near it, without simulating: the default) or #f (always simulate); got {}",
                show(&a[1])
            )));
        };
        current_state().lock().checks.physics.shortcut = on;
        return Ok(SteelVal::Void);
    }
    if !PARAMETERS.iter().any(|(k, _)| *k == key) {
        let mut known: Vec<String> = PARAMETERS.iter().map(|(k, _)| format!("'{k}")).collect();
        known.push("'judge".to_string());
        known.push("'shortcut".to_string());
        return Err(error(format!(
            "{fname}: unknown parameter '{key}; known: {}",
            known.join(" ")
        )));
    }
    let v = match &a[1] {
        SteelVal::BoolV(false) if key == "max-overlap" => f64::INFINITY,
        v => finite(fname, "the value", v)?,
    };
    if key == "solver-iterations" && v.fract() != 0.0 {
        return Err(error(format!(
            "{fname}: 'solver-iterations must be a whole number from 1 to 64; got {}",
            show(&a[1])
        )));
    }
    let shared = current_state();
    let mut s = shared.lock();
    let mut p = s.checks.physics;
    set(&mut p, &key, v);
    p.validate()
        .map_err(|e| error(format!("{fname}: {e}; got {}", show(&a[1]))))?;
    s.checks.physics = p;
    Ok(SteelVal::Void)
}
