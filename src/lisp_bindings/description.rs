//! Robot descriptions and URDF warnings in `spatula/robot`: `set-robot-description`,
//! `robot-description`, `suggest-robot-description`, `robot-camera`, `robot-camera-link`,
//! `robot-can-look?`, `turned-to`, `urdf-warnings`.

use steel::rvals::SteelVal;

use super::convert::{
    datum, datum_value as value, error, fail, make_list, name, options, symbol, world, Native,
    SResult,
};
use super::render::{camera_value, set_intrinsic, CAMERA_KEYS};
use super::robot::robot_arg;
use super::state::current_state;
use super::world::world_value;
use crate::predicates;
use crate::robot::description::suggest;
use crate::robot::{CameraMount, Description};

fn set_robot_description(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (w, r, art) = robot_arg(fname, a)?;
    let d = datum(fname, &a[2])?;
    let description = Description::from_datum(&d, art.model(), &r).map_err(fail(fname))?;
    // Its camera renders in designator searches too: the sandbox's bound here.
    if let Some(
        crate::robot::CameraMount::Link { lens: Some(l), .. }
        | crate::robot::CameraMount::External { lens: Some(l), .. },
    ) = &description.camera
    {
        super::render::check_pixels(fname, l.width, l.height)?;
    }
    world_value(
        w.update_articulation(&r, |x| Ok(x.with_description(description.clone())))
            .map_err(fail(fname))?,
    )
}

fn robot_description(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg(fname, a)?;
    Ok(value(&art.description().to_datum(art.model())))
}

fn suggest_robot_description(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, _, art) = robot_arg(fname, a)?;
    Ok(value(&suggest(art.model()).to_datum(art.model())))
}

fn robot_camera(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let r = name(fname, "the robot", &a[1])?;
    let defaults = current_state().lock().checks.camera;
    let mut c = predicates::robot_camera(&w, &r, defaults).map_err(fail(fname))?;
    for (k, v) in options(fname, &a[2..], CAMERA_KEYS)? {
        set_intrinsic(fname, &mut c.intrinsics, &k, &v)?;
    }
    c.intrinsics.validate().map_err(fail(fname))?;
    camera_value(c)
}

fn robot_camera_link(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let (_, r, art) = robot_arg(fname, a)?;
    match &art.description().camera {
        Some(CameraMount::Link { link, .. }) => Ok(symbol(&art.model().links()[*link].name)),
        Some(CameraMount::External { .. }) => Err(error(format!(
            "{fname}: robot `{r}` sees through a camera in the world, not a link; use (robot-camera w '{r})"
        ))),
        None => Err(error(format!(
            "{fname}: robot `{r}` has no camera: its description names none; add (camera (link name)) with set-robot-description"
        ))),
    }
}

fn robot_can_look(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let r = name(fname, "the robot", &a[1])?;
    Ok(SteelVal::BoolV(
        predicates::can_aim(&w, &r).map_err(fail(fname))?,
    ))
}

fn turned_to(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let r = name(fname, "the robot", &a[1])?;
    let o = name(fname, "the object to look at", &a[2])?;
    let target = predicates::target_point(&w, &o).map_err(fail(fname))?;
    if !predicates::can_aim(&w, &r).map_err(fail(fname))? {
        return world_value(w);
    }
    world_value(predicates::look_at(&w, &r, target, None).map_err(fail(fname))?)
}

fn urdf_warnings(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the object", &a[1])?;
    let o = w.object(&n).map_err(fail(fname))?;
    let warnings = o.model().map(|m| m.warnings().to_vec()).unwrap_or_default();
    Ok(make_list(
        warnings
            .iter()
            .map(|s| SteelVal::StringV(s.as_str().into()))
            .collect(),
    ))
}

/// The description functions of `spatula/robot`: Scheme name, parameters, the Rust function.
pub(super) const FUNCTIONS: &[Native] = &[
    native!(
        "set-robot-description",
        "world robot description",
        set_robot_description
    ),
    native!("robot-description", "world robot", robot_description),
    native!(
        "suggest-robot-description",
        "world robot",
        suggest_robot_description
    ),
    native!("robot-camera", "world robot . options", robot_camera),
    native!("robot-camera-link", "world robot", robot_camera_link),
    native!("robot-can-look?", "world robot", robot_can_look),
    native!("turned-to", "world robot object", turned_to),
    native!("urdf-warnings", "world name", urdf_warnings),
];
