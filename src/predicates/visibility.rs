//! `visible(W, P, O)` and `occluding(W, P, O1, O2)` (paper III-B) by the paper's three
//! renders: (1) the object alone with the camera re-aimed at it — how many pixels it would
//! have; (2) the object alone from the real camera — its mask; (3) the whole scene from
//! the real camera. Visibility = object pixels in (3) / pixels in (1), at most 1; the
//! occluders are what (3) shows on the mask's pixels instead of the object.
//!
//! An object partly out of the image has a ratio below 1 and no occluders; one behind the
//! camera or beyond the far plane has ratio 0.
//!
//! **Perspective correction.** A pinhole camera draws an object off the optical axis
//! larger than the same object centred: the pixels per steradian grow as 1/cos³θ with the
//! angle θ from the axis. Render (1) centres the object, so near the image's edge it
//! under-counts (by 40 % at 27°) and a quarter of an object could be hidden with the ratio
//! still at 1. spatula therefore scales render (1)'s count by 1/cos³θ of the object's
//! centre before dividing ([`VisibilityParams::perspective_correction`], on by default;
//! off gives the paper's plain ratio), θ capped at the image corner's angle (a large
//! object whose centre is outside the picture is not magnified without bound). For an
//! object near the image centre, as in the paper's and the benchmark's camera aimed at
//! it, the two agree.

use super::PredicateError;
use crate::render::{three_renders, Backend, Camera, RenderScene};
use crate::world::{Entity, World};

/// Parameters of visibility.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VisibilityParams {
    /// Visible when the ratio is at least this (default 0.9, the paper's).
    pub threshold: f64,
    /// Which renderer counts the pixels (default: `$SPATULA_RENDER_BACKEND` or `auto`).
    pub backend: Backend,
    /// Scale render (1) by 1/cos³θ of the object's angle off the optical axis (default
    /// true; see the module docs).
    pub perspective_correction: bool,
}

impl Default for VisibilityParams {
    fn default() -> Self {
        VisibilityParams {
            threshold: 0.9,
            backend: Backend::from_env(),
            perspective_correction: true,
        }
    }
}

/// The numbers behind a visibility verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct VisibilityReport {
    /// Seen pixels / expected pixels, 0..1.
    pub ratio: f64,
    /// Pixels of the object in the whole scene (render 3).
    pub visible_pixels: usize,
    /// Pixels of the object alone, camera re-aimed (render 1).
    pub expected_pixels: usize,
    /// What render (1) predicts for the object where it is in the image (after the
    /// perspective correction): the ratio's denominator.
    pub expected_here: f64,
    /// Share of the object's pixels in the image that something covers, 0..1.
    pub occluded_fraction: f64,
    /// Pixels of the object alone from the real camera (render 2).
    pub mask_pixels: usize,
    /// What covers the object, with how many of its pixels, most first.
    pub occluders: Vec<(String, usize)>,
    /// Whether the ratio reaches the threshold.
    pub visible: bool,
}

/// The full report for object (or link) `o` seen by `camera`.
pub fn visibility_report(
    w: &World,
    camera: &Camera,
    o: &str,
    params: &VisibilityParams,
) -> Result<VisibilityReport, PredicateError> {
    if !(params.threshold.is_finite() && (0.0..=1.0).contains(&params.threshold)) {
        return Err(PredicateError::BadParameter(format!(
            "visibility threshold {} must be between 0 and 1",
            params.threshold
        )));
    }
    let target = w.resolve(o)?;
    let r = three_renders(w, target, camera, params.backend)?;
    let scene = RenderScene::of(w);
    let is_target = |p: usize| match target {
        Entity::Object(i) => scene.parts[p].entity.object() == i,
        Entity::Link(..) => scene.parts[p].entity == target,
    };
    let mut visible = 0;
    let mut covers: Vec<(Entity, usize)> = Vec::new();
    for p in r.seen.iter().flatten() {
        if is_target(*p) {
            visible += 1;
        } else {
            let e = scene.parts[*p].entity;
            match covers.iter_mut().find(|(x, _)| *x == e) {
                Some((_, n)) => *n += 1,
                None => covers.push((e, 1)),
            }
        }
    }
    covers.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let magnification = if params.perspective_correction {
        off_axis_magnification(&scene, &w.resolve(o)?, camera)
    } else {
        1.0
    };
    let expected_here = r.expected as f64 * magnification;
    let ratio = if expected_here <= 0.0 {
        0.0
    } else {
        (visible as f64 / expected_here).min(1.0)
    };
    let covered: usize = covers.iter().map(|c| c.1).sum();
    Ok(VisibilityReport {
        ratio,
        visible_pixels: visible,
        expected_pixels: r.expected,
        expected_here,
        occluded_fraction: if r.mask.is_empty() {
            0.0
        } else {
            covered as f64 / r.mask.len() as f64
        },
        mask_pixels: r.mask.len(),
        occluders: covers
            .into_iter()
            .map(|(e, n)| (w.entity_name(e), n))
            .collect(),
        visible: r.expected > 0 && ratio >= params.threshold,
    })
}

/// 1/cos³θ for the angle θ between the optical axis and the direction to the centre of
/// the entity's visual bounds, θ at most the image corner's (1 when it is behind the
/// camera: the ratio is 0 then).
fn off_axis_magnification(scene: &RenderScene, e: &Entity, camera: &Camera) -> f64 {
    let Some((lo, hi)) = scene.bounds_of(&scene.entity_parts(*e)) else {
        return 1.0;
    };
    let o = camera.origin();
    let d = nalgebra::Vector3::new(
        (lo[0] + hi[0]) / 2.0 - o[0],
        (lo[1] + hi[1]) / 2.0 - o[1],
        (lo[2] + hi[2]) / 2.0 - o[2],
    );
    let axis = camera.pose.isometry().rotation * nalgebra::Vector3::z();
    let cos = d.normalize().dot(&axis);
    if cos <= 1e-6 || !cos.is_finite() {
        return 1.0;
    }
    // No pixel of the image is farther off the axis than its corners: a large object
    // whose centre lies outside the picture (a floor, a counter seen from close by) is
    // magnified at most as much as a corner pixel, not without bound.
    let i = &camera.intrinsics;
    let half_diagonal = (f64::from(i.width).powi(2) + f64::from(i.height).powi(2)).sqrt() / 2.0;
    let corner_cos = i.focal() / (i.focal().powi(2) + half_diagonal.powi(2)).sqrt();
    let cos = cos.max(corner_cos);
    1.0 / (cos * cos * cos)
}

/// Is `o` visible from `camera` (ratio at least the threshold)?
pub fn visible(
    w: &World,
    camera: &Camera,
    o: &str,
    params: &VisibilityParams,
) -> Result<bool, PredicateError> {
    Ok(visibility_report(w, camera, o, params)?.visible)
}

/// The visibility ratio of `o`, 0..1.
pub fn visibility(
    w: &World,
    camera: &Camera,
    o: &str,
    params: &VisibilityParams,
) -> Result<f64, PredicateError> {
    Ok(visibility_report(w, camera, o, params)?.ratio)
}

/// What occludes `o`, most pixels first.
pub fn occluders(
    w: &World,
    camera: &Camera,
    o: &str,
    params: &VisibilityParams,
) -> Result<Vec<String>, PredicateError> {
    Ok(visibility_report(w, camera, o, params)?
        .occluders
        .into_iter()
        .map(|(n, _)| n)
        .collect())
}

/// Every object visible from `camera`, in world order.
pub fn visible_objects(
    w: &World,
    camera: &Camera,
    params: &VisibilityParams,
) -> Result<Vec<String>, PredicateError> {
    let mut out = Vec::new();
    for o in w.objects() {
        if visible(w, camera, o.name(), params)? {
            out.push(o.name().to_string());
        }
    }
    Ok(out)
}
