//! Robot descriptions and URDF warnings in `spatula/robot`: `set-robot-description`,
//! `robot-description`, `suggest-robot-description`, `robot-camera`, `robot-camera-link`,
//! `robot-can-look?`, `turned-to`, `urdf-warnings`.

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    datum, datum_value as value, error, fail, make_list, name, options, symbol, world, SResult,
};
use super::render::{camera_value, set_intrinsic, CAMERA_KEYS};
use super::robot::robot_arg;
use super::state::current_state;
use super::world::world_value;
use crate::predicates;
use crate::robot::description::suggest;
use crate::robot::{CameraMount, Description};

fn set_robot_description(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "set-robot-description";
    let (w, r, art) = robot_arg(F, a)?;
    let d = datum(F, &a[2])?;
    let description = Description::from_datum(&d, art.model(), &r).map_err(fail(F))?;
    world_value(
        w.update_articulation(&r, |x| Ok(x.with_description(description.clone())))
            .map_err(fail(F))?,
    )
}

fn robot_description(a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg("robot-description", a)?;
    Ok(value(&art.description().to_datum(art.model())))
}

fn suggest_robot_description(a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg("suggest-robot-description", a)?;
    Ok(value(&suggest(art.model()).to_datum(art.model())))
}

fn robot_camera(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "robot-camera";
    let w = world(F, &a[0])?;
    let r = name(F, "the robot", &a[1])?;
    let defaults = current_state().lock().checks.camera;
    let mut c = predicates::robot_camera(&w, &r, defaults).map_err(fail(F))?;
    for (k, v) in options(F, &a[2..], CAMERA_KEYS)? {
        set_intrinsic(F, &mut c.intrinsics, &k, &v)?;
    }
    c.intrinsics.validate().map_err(fail(F))?;
    camera_value(c)
}

fn robot_camera_link(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "robot-camera-link";
    let (_, r, art) = robot_arg(F, a)?;
    match &art.description().camera {
        Some(CameraMount::Link { link, .. }) => Ok(symbol(&art.model().links()[*link].name)),
        Some(CameraMount::External { .. }) => Err(error(format!(
            "{F}: robot `{r}` sees through a camera in the world, not a link; use (robot-camera w '{r})"
        ))),
        None => Err(error(format!(
            "{F}: robot `{r}` has no camera: its description names none; add (camera (link name)) with set-robot-description"
        ))),
    }
}

fn robot_can_look(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "robot-can-look?";
    let w = world(F, &a[0])?;
    let r = name(F, "the robot", &a[1])?;
    Ok(SteelVal::BoolV(
        predicates::can_aim(&w, &r).map_err(fail(F))?,
    ))
}

fn turned_to(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "turned-to";
    let w = world(F, &a[0])?;
    let r = name(F, "the robot", &a[1])?;
    let o = name(F, "the object to look at", &a[2])?;
    let target = predicates::target_point(&w, &o).map_err(fail(F))?;
    if !predicates::can_aim(&w, &r).map_err(fail(F))? {
        return world_value(w);
    }
    world_value(predicates::look_at(&w, &r, target, None).map_err(fail(F))?)
}

fn urdf_warnings(a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "urdf-warnings";
    let w = world(F, &a[0])?;
    let n = name(F, "the object", &a[1])?;
    let o = w.object(&n).map_err(fail(F))?;
    let warnings = o.model().map(|m| m.warnings().to_vec()).unwrap_or_default();
    Ok(make_list(
        warnings
            .iter()
            .map(|s| SteelVal::StringV(s.as_str().into()))
            .collect(),
    ))
}

/// Registers the description functions in `spatula/robot`.
pub fn register(module: &mut BuiltInModule) {
    let mut m = module;
    scheme_fn!(m, "set-robot-description", "world robot description", |a| {
        set_robot_description(a)
    });
    scheme_fn!(
        m,
        "robot-description",
        "world robot",
        |a| robot_description(a)
    );
    scheme_fn!(m, "suggest-robot-description", "world robot", |a| {
        suggest_robot_description(a)
    });
    scheme_fn!(
        m,
        "robot-camera",
        "world robot . options",
        |a| robot_camera(a)
    );
    scheme_fn!(
        m,
        "robot-camera-link",
        "world robot",
        |a| robot_camera_link(a)
    );
    scheme_fn!(m, "robot-can-look?", "world robot", |a| robot_can_look(a));
    scheme_fn!(m, "turned-to", "world robot object", |a| turned_to(a));
    scheme_fn!(m, "urdf-warnings", "world name", |a| urdf_warnings(a));
}
