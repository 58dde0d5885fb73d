//! Scheme module `spatula/robot`: URDF models in worlds, joint states, link poses, arms,
//! inverse kinematics, reachability and blocking.

use std::path::{Path, PathBuf};

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, boolean, cons, count, error, fail, fail_robot, finite, list, make_list, name,
    options, pose, pose_value, show, string, symbol, symbols, world, Native, SResult,
};
use super::state::current_state;
use super::world::world_value;
use crate::predicates::{self, BlockingParams, ReachParams};
use crate::robot::{load_urdf, spatula_pr2, Arm, CollisionMode, UrdfOptions};
use crate::world::{Articulation, Entity, Motion, Object, World};

/// The articulation of the robot named by `a[1]` in the world `a[0]`.
pub(super) fn robot_arg(
    fname: &str,
    a: &[SteelVal],
) -> SResult<(World, String, std::sync::Arc<Articulation>)> {
    let w = world(fname, &a[0])?;
    let r = name(fname, "the robot", &a[1])?;
    let o = w.object(&r).map_err(fail(fname))?;
    let art = o.articulation().cloned().ok_or_else(|| {
        error(format!(
            "{fname}: `{r}` is a `{}`, not a robot or an articulated model; robots: {}",
            o.type_name(),
            robots_of(&w)
        ))
    })?;
    Ok((w, r, art))
}

fn robots_of(w: &World) -> String {
    let names: Vec<&str> = w
        .objects()
        .filter(|o| o.articulation().is_some())
        .map(|o| o.name())
        .collect();
    if names.is_empty() {
        "(none; load one with assert-urdf)".into()
    } else {
        names.join(", ")
    }
}

/// `((joint . value) ...)` into pairs, each value a finite number.
fn joint_values(fname: &str, v: &SteelVal) -> SResult<Vec<(String, f64)>> {
    let items = list(fname, "the joint values", v)?;
    items
        .iter()
        .map(|item| {
            let bad = || {
                error(format!(
                    "{fname}: joint values are pairs (joint . value) such as (torso_lift_joint . 0.1), got {}",
                    show(item)
                ))
            };
            match item {
                SteelVal::Pair(p) => Ok((
                    name(fname, "a joint", p.car_ref()).map_err(|_| bad())?,
                    finite(fname, "a joint value (radians or metres)", p.cdr_ref())?,
                )),
                SteelVal::ListV(l) if l.len() == 2 => Ok((
                    name(fname, "a joint", &l[0]).map_err(|_| bad())?,
                    finite(fname, "a joint value (radians or metres)", &l[1])?,
                )),
                _ => Err(bad()),
            }
        })
        .collect()
}

fn pair(k: &str, v: f64) -> SteelVal {
    cons(symbol(k), SteelVal::NumV(v))
}

fn reach_params(fname: &str, rest: &[SteelVal]) -> SResult<ReachParams> {
    let mut p = current_state().lock().checks.reach;
    for (k, v) in options(fname, rest, &["torso", "seed", "restarts"])? {
        match k.as_str() {
            "torso" => p.include_torso = boolean(fname, "'torso", &v)?,
            "seed" => p.ik.seed = count(fname, "'seed", &v)?,
            _ => p.ik.restarts = restarts(fname, &v)?,
        }
    }
    Ok(p)
}

/// The most IK restarts and iterations a call may ask for: an IK runs to its end once
/// begun, so a billion of either would be a call no time limit stops.
const MAX_RESTARTS: u64 = 1_000;
const MAX_ITERATIONS: u64 = 10_000;

fn restarts(fname: &str, v: &SteelVal) -> SResult<usize> {
    match count(fname, "'restarts", v)? {
        n if n > MAX_RESTARTS => Err(error(format!(
            "{fname}: 'restarts is {n}; it must be from 0 to {MAX_RESTARTS}"
        ))),
        n => Ok(n as usize),
    }
}

fn arm_value(model: &crate::robot::Model, arm: &Arm) -> SteelVal {
    make_list(vec![
        symbol(&arm.name),
        make_list(vec![symbol("base"), symbol(&model.links()[arm.base].name)]),
        make_list(vec![symbol("tool"), symbol(&model.links()[arm.tool].name)]),
        make_list(
            std::iter::once(symbol("joints"))
                .chain(arm.joints.iter().map(|&k| symbol(&model.joints()[k].name)))
                .collect(),
        ),
    ])
}

/// `(assert-urdf world name path pose . options)`: a robot, an environment or an object
/// read from a URDF. A URDF whose joints are all fixed and whose links weigh something is a
/// rigid object physics moves (a mug); `'static #t` keeps it fixed, `'static #f` makes any
/// all-fixed URDF move (with `'mass` when its links weigh nothing).
fn assert_urdf(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the name", &a[1])?;
    let p = pose(fname, "the base pose", &a[3])?;
    let (package_path, sandbox) = {
        let s = current_state();
        let s = s.lock();
        (s.package_path.clone(), s.sandbox.clone())
    };
    let mut urdf = UrdfOptions {
        package_path,
        readable: sandbox.map(|s| s.readable().to_vec()),
        ..UrdfOptions::default()
    };
    let mut joints = Vec::new();
    let (mut fixed, mut mass, mut type_name) = (None, None, None);
    for (k, v) in options(
        fname,
        &a[4..],
        &["collision", "joints", "static", "mass", "type"],
    )? {
        match k.as_str() {
            "collision" => {
                urdf.collision = match name(fname, "'collision", &v)?.as_str() {
                    "auto" => CollisionMode::Auto,
                    "convex" => CollisionMode::Convex,
                    "triangles" => CollisionMode::Triangles,
                    other => {
                        return Err(error(format!(
                            "{fname}: 'collision must be 'auto, 'convex or 'triangles, got '{other}"
                        )))
                    }
                }
            }
            "static" => fixed = Some(boolean(fname, "'static", &v)?),
            "mass" => {
                let m = finite(fname, "'mass (kilograms)", &v)?;
                if m <= 0.0 {
                    return Err(error(format!(
                        "{fname}: 'mass must be a positive number of kilograms, got {m}"
                    )));
                }
                mass = Some(m)
            }
            "type" => type_name = Some(name(fname, "'type", &v)?),
            _ => joints = joint_values(fname, &v)?,
        }
    }
    let (model, path) = match &a[2] {
        SteelVal::SymbolV(s) if s.as_str() == "spatula-pr2" => (spatula_pr2(), None),
        v => {
            let path = PathBuf::from(string(fname, "the path (or 'spatula-pr2)", v)?);
            let path = super::convert::readable(fname, &path)?;
            (load_urdf(&path, &urdf).map_err(fail(fname))?, Some(path))
        }
    };
    let rigid = !model.joints().iter().any(|j| j.kind.is_movable());
    let moves = match fixed {
        Some(s) => !s,
        None => rigid && model.moves_as_object(),
    };
    if moves && !rigid {
        return Err(error(format!(
            "{fname}: `{}` has movable joints: a robot or an articulated model, which spatula holds fixed; 'static #f is for URDFs whose joints are all fixed",
            model.name()
        )));
    }
    let model = if moves && urdf.collision == CollisionMode::Auto && !model.moves_as_object() {
        // Read for a static object (exact triangles); a moving one needs hulls.
        let path = path.as_ref().expect("the shipped robot has movable joints");
        load_urdf(
            path,
            &UrdfOptions {
                collision: CollisionMode::Convex,
                ..urdf.clone()
            },
        )
        .map_err(fail(fname))?
    } else {
        model
    };
    if let Some(path) = &path {
        report_warnings(path, &model);
    }
    let out = if moves {
        if !joints.is_empty() {
            return Err(error(format!(
                "{fname}: `{}` has no movable joints to set with 'joints",
                model.name()
            )));
        }
        let stem = path
            .as_ref()
            .and_then(|p| p.file_stem())
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| model.name().to_string());
        let t = type_name.unwrap_or(stem);
        let o = Object::from_model(&n, &t, model, p, mass, Motion::Dynamic).map_err(fail(fname))?;
        w.insert(o).map_err(fail(fname))?
    } else {
        if type_name.is_some() || mass.is_some() {
            return Err(error(format!(
                "{fname}: 'type and 'mass are for objects physics moves; `{}` is held fixed (a robot or an environment is typed by its URDF name)",
                model.name()
            )));
        }
        let set: Vec<(&str, f64)> = joints.iter().map(|(j, v)| (j.as_str(), *v)).collect();
        let art = Articulation::new(model)
            .with_joints(&set)
            .map_err(fail(fname))?;
        w.assert_articulated(&n, art, p).map_err(fail(fname))?
    };
    world_value(out)
}

/// Queues the warnings of a URDF file the first time this session loads it.
fn report_warnings(path: &Path, model: &crate::robot::Model) {
    if model.warnings().is_empty() {
        return;
    }
    let state = current_state();
    let mut s = state.lock();
    let key = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
    if s.urdfs_reported.insert(key) {
        let n = model.warnings().len();
        let mut lines = vec![format!(
            "{}: {n} warning{} (the file loads; (urdf-warnings w name) lists them):",
            path.display(),
            if n == 1 { "" } else { "s" }
        )];
        lines.extend(model.warnings().iter().map(|x| format!("  {x}")));
        if s.notices_to_stderr {
            for l in lines {
                eprintln!("{l}");
            }
        } else {
            s.notices.extend(lines);
        }
    }
}

/// The `spatula/robot` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/robot");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("assert-urdf", "world name path pose . options", assert_urdf),
    native!("robot?", "world name", is_robot),
    native!("link-names", "world robot", link_names),
    native!("joint-names", "world robot", joint_names),
    native!("joint-limits", "world robot joint", joint_limits),
    native!("joint-state", "world robot", joint_state),
    native!("set-joint-state", "world robot values", set_joint_state),
    native!("look-at", "world robot target [link]", look_at),
    native!("link-pose", "world robot link", link_pose),
    native!("robot-arms", "world robot", robot_arms),
    native!("arm-info", "world robot arm", arm_info),
    native!(
        "set-robot-arm",
        "world robot arm base-link tool-link",
        set_robot_arm
    ),
    native!("ik", "world robot arm pose . options", ik),
    native!("reachable?", "world robot object [arm]", is_reachable),
    native!("reachable-arms", "world robot object", reachable_arms),
    native!("reachable-pose?", "world robot pose arm", is_reachable_pose),
    native!("reach-report", "world robot object", reach_report),
    native!("blocking", "world robot object", blocking),
    native!("package-path", "", package_path),
    native!("set-package-path!", "directories", set_package_path),
    native!("reach-parameters", "", reach_parameters),
    native!("set-reach-parameter!", "key value", set_reach_parameter),
];

fn is_robot(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    Ok(SteelVal::BoolV(match &a[1] {
        SteelVal::SymbolV(s) | SteelVal::StringV(s) => {
            w.object(s).is_ok_and(|o| o.articulation().is_some())
        }
        _ => false,
    }))
}

fn link_names(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg(fname, a)?;
    let names: Vec<&str> = art
        .model()
        .links()
        .iter()
        .map(|l| l.name.as_str())
        .collect();
    Ok(symbols(&names))
}

fn joint_names(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg(fname, a)?;
    let m = art.model();
    let names: Vec<&str> = m
        .free_joints()
        .map(|k| m.joints()[k].name.as_str())
        .collect();
    Ok(symbols(&names))
}

fn joint_limits(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, r, art) = robot_arg(fname, a)?;
    let k = art
        .model()
        .joint(&name(fname, "the joint", &a[2])?)
        .map_err(fail_robot(fname, &r))?;
    Ok(match art.model().joints()[k].limits {
        Some(l) => make_list(vec![SteelVal::NumV(l.lower), SteelVal::NumV(l.upper)]),
        None => SteelVal::BoolV(false),
    })
}

fn joint_state(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg(fname, a)?;
    let m = art.model();
    Ok(make_list(
        m.free_joints()
            .map(|k| pair(&m.joints()[k].name, art.state()[k]))
            .collect(),
    ))
}

fn set_joint_state(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let values = joint_values(fname, &a[2])?;
    let set: Vec<(&str, f64)> = values.iter().map(|(j, v)| (j.as_str(), *v)).collect();
    let params = current_state().lock().checks.physics.contact;
    world_value(predicates::set_joints(&w, &r, &set, &params).map_err(fail(fname))?)
}

fn look_at(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let target = match &a[2] {
        SteelVal::ListV(l) if l.len() == 3 => {
            let v: Vec<f64> = l
                .iter()
                .map(|x| finite(fname, "the point to look at (x y z)", x))
                .collect::<SResult<_>>()?;
            [v[0], v[1], v[2]]
        }
        v => {
            let n = name(fname, "the target (an object or a point (x y z))", v)?;
            predicates::target_point(&w, &n).map_err(fail(fname))?
        }
    };
    let link = a
        .get(3)
        .map(|v| name(fname, "the camera link", v))
        .transpose()?;
    world_value(predicates::look_at(&w, &r, target, link.as_deref()).map_err(fail(fname))?)
}

fn link_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let l = art
        .model()
        .link(&name(fname, "the link", &a[2])?)
        .map_err(fail_robot(fname, &r))?;
    let i = w.index_of(&r).expect("the robot is in the world");
    Ok(pose_value(&w.entity_pose(Entity::Link(i, l))))
}

fn robot_arms(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg(fname, a)?;
    let names: Vec<&str> = art.arms().iter().map(|x| x.name.as_str()).collect();
    Ok(symbols(&names))
}

fn arm_info(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, r, art) = robot_arg(fname, a)?;
    let arm = art
        .arm(&name(fname, "the arm", &a[2])?)
        .map_err(fail_robot(fname, &r))?;
    Ok(arm_value(art.model(), arm))
}

fn set_robot_arm(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let arm = Arm::new(
        art.model(),
        &name(fname, "the arm name", &a[2])?,
        &name(fname, "the base link", &a[3])?,
        &name(fname, "the tool link", &a[4])?,
    )
    .map_err(fail_robot(fname, &r))?;
    world_value(
        w.update_articulation(&r, |x| Ok(x.with_arm(arm.clone())))
            .map_err(fail(fname))?,
    )
}

fn ik(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let arm = name(fname, "the arm", &a[2])?;
    let target = pose(fname, "the target pose (of the tool frame)", &a[3])?;
    let params = reach_params(fname, &a[4..])?;
    let at = predicates::reach_pose(&w, &r, &arm, &target, &params).map_err(fail(fname))?;
    if !at.result.success {
        return Ok(SteelVal::BoolV(false));
    }
    let m = art.model();
    Ok(make_list(
        at.joints
            .iter()
            .zip(&at.result.q)
            .map(|(&k, &v)| pair(&m.joints()[k].name, v))
            .collect(),
    ))
}

fn is_reachable(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let o = name(fname, "the object", &a[2])?;
    let arm = a.get(3).map(|v| name(fname, "the arm", v)).transpose()?;
    let params = current_state().lock().checks.reach;
    Ok(SteelVal::BoolV(
        predicates::reachable(&w, &r, &o, arm.as_deref(), &params).map_err(fail(fname))?,
    ))
}

fn reachable_arms(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let o = name(fname, "the object", &a[2])?;
    let params = current_state().lock().checks.reach;
    Ok(symbols(
        &predicates::reachable_arms(&w, &r, &o, &params).map_err(fail(fname))?,
    ))
}

fn is_reachable_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let target = pose(fname, "the pose (of the tool frame)", &a[2])?;
    let arm = name(fname, "the arm", &a[3])?;
    let params = current_state().lock().checks.reach;
    Ok(SteelVal::BoolV(
        predicates::reach_pose(&w, &r, &arm, &target, &params)
            .map_err(fail(fname))?
            .result
            .success,
    ))
}

fn reach_report(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let o = name(fname, "the object", &a[2])?;
    let params = current_state().lock().checks.reach;
    let attempts =
        predicates::reach_attempts(&w, &r, &o, None, &params, false).map_err(fail(fname))?;
    Ok(make_list(
        attempts
            .iter()
            .map(|at| {
                make_list(vec![
                    symbol(&at.arm),
                    symbol(at.grasp.map_or("pose", |g| g.name())),
                    make_list(vec![symbol("reached"), SteelVal::BoolV(at.result.success)]),
                    make_list(vec![
                        symbol("position-error"),
                        SteelVal::NumV(at.result.position_error),
                    ]),
                    make_list(vec![
                        symbol("orientation-error"),
                        SteelVal::NumV(at.result.orientation_error),
                    ]),
                ])
            })
            .collect(),
    ))
}

fn blocking(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, _) = robot_arg(fname, a)?;
    let o = name(fname, "the object", &a[2])?;
    let params = {
        let s = current_state();
        let s = s.lock();
        BlockingParams {
            reach: s.checks.reach,
            solutions: s.checks.blocking_solutions,
            contact: s.checks.physics.contact,
        }
    };
    Ok(symbols(
        &predicates::blocking(&w, &r, &o, &params).map_err(fail(fname))?,
    ))
}

fn package_path(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    let dirs = current_state().lock().package_path.clone();
    Ok(make_list(
        dirs.iter()
            .map(|d| SteelVal::StringV(d.display().to_string().into()))
            .collect(),
    ))
}

fn set_package_path(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let dirs: Vec<PathBuf> = list(fname, "the directories", &a[0])?
        .iter()
        .map(|d| string(fname, "a directory", d).map(PathBuf::from))
        .collect::<SResult<_>>()?;
    // What the session may read first: a sandbox tells nothing of what lies outside it.
    for d in &dirs {
        super::convert::readable(fname, d)?;
    }
    if let Some(d) = dirs.iter().find(|d| !d.is_dir()) {
        return Err(error(format!(
            "{fname}: {} is not a directory",
            d.display()
        )));
    }
    current_state().lock().package_path = dirs;
    Ok(SteelVal::Void)
}

fn reach_parameters(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    let s = current_state();
    let s = s.lock();
    let p = s.checks.reach;
    Ok(make_list(
        [
            ("max-iterations", p.ik.max_iterations as f64),
            ("restarts", p.ik.restarts as f64),
            ("position-tolerance", p.ik.position_tolerance),
            ("orientation-tolerance", p.ik.orientation_tolerance),
            ("orientation-weight", p.ik.orientation_weight),
            ("damping", p.ik.damping),
            ("grasp-height", p.grasp.height),
            ("side-offset", p.grasp.side_offset),
            ("top-offset", p.grasp.top_offset),
            ("pre-grasp-distance", p.grasp.pre_grasp_distance),
            ("blocking-solutions", s.checks.blocking_solutions as f64),
        ]
        .iter()
        .map(|(k, v)| {
            // An orientation not checked reads as #f, as it is set.
            let v = if v.is_infinite() {
                SteelVal::BoolV(false)
            } else {
                SteelVal::NumV(*v)
            };
            make_list(vec![symbol(k), v])
        })
        .chain([
            make_list(vec![symbol("torso"), SteelVal::BoolV(p.include_torso)]),
            make_list(vec![
                symbol("check-pre-grasp"),
                SteelVal::BoolV(p.grasp.check_pre_grasp),
            ]),
        ])
        .collect(),
    ))
}

fn set_reach_parameter(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const KEYS: &[&str] = &[
        "max-iterations",
        "restarts",
        "position-tolerance",
        "orientation-tolerance",
        "orientation-weight",
        "damping",
        "grasp-height",
        "side-offset",
        "top-offset",
        "pre-grasp-distance",
        "blocking-solutions",
        "torso",
        "check-pre-grasp",
    ];
    let key = name(fname, "the key", &a[0])?;
    if !KEYS.contains(&key.as_str()) {
        let known: Vec<String> = KEYS.iter().map(|k| format!("'{k}")).collect();
        return Err(error(format!(
            "{fname}: unknown parameter '{key}; known: {}",
            known.join(" ")
        )));
    }
    let shared = current_state();
    let mut s = shared.lock();
    let mut p = s.checks.reach;
    let mut solutions = s.checks.blocking_solutions;
    let positive = |v: f64, what: &str| -> SResult<f64> {
        if v > 0.0 {
            Ok(v)
        } else {
            Err(error(format!("{fname}: {what} must be positive, got {v}")))
        }
    };
    let at_least_one = |what: &str| -> SResult<usize> {
        match count(fname, what, &a[1])? {
            0 => Err(error(format!("{fname}: {what} must be at least 1, got 0"))),
            n => Ok(n as usize),
        }
    };
    match key.as_str() {
        "torso" => p.include_torso = boolean(fname, "'torso", &a[1])?,
        "check-pre-grasp" => p.grasp.check_pre_grasp = boolean(fname, "'check-pre-grasp", &a[1])?,
        "max-iterations" => match at_least_one("'max-iterations")? {
            n if n as u64 > MAX_ITERATIONS => {
                return Err(error(format!(
                    "{fname}: 'max-iterations is {n}; it must be from 1 to {MAX_ITERATIONS}"
                )))
            }
            n => p.ik.max_iterations = n,
        },
        "restarts" => p.ik.restarts = restarts(fname, &a[1])?,
        "blocking-solutions" => solutions = at_least_one("'blocking-solutions")?,
        "orientation-tolerance" if matches!(a[1], SteelVal::BoolV(false)) => {
            p.ik.orientation_tolerance = f64::INFINITY
        }
        k => {
            let v = finite(fname, "the value", &a[1])?;
            match k {
                "position-tolerance" => {
                    p.ik.position_tolerance = positive(v, "position-tolerance")?
                }
                "orientation-tolerance" => {
                    p.ik.orientation_tolerance = positive(v, "orientation-tolerance")?
                }
                "orientation-weight" => {
                    if v < 0.0 {
                        return Err(error(format!(
                            "{fname}: orientation-weight must be >= 0, got {v}"
                        )));
                    }
                    p.ik.orientation_weight = v
                }
                "damping" => p.ik.damping = positive(v, "damping")?,
                "grasp-height" => p.grasp.height = v,
                "side-offset" => p.grasp.side_offset = v,
                "top-offset" => p.grasp.top_offset = v,
                _ => p.grasp.pre_grasp_distance = v,
            }
        }
    }
    p.grasp
        .validate()
        .map_err(|e| error(format!("{fname}: {e}")))?;
    s.checks.reach = p;
    s.checks.blocking_solutions = solutions;
    Ok(SteelVal::Void)
}
