//! Scheme module `spatula/render`: cameras, visibility, occluders and pictures.

use std::path::{Path, PathBuf};

use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    add_functions, count, custom, error, fail, fail_robot, finite, make_list, name, options, pose,
    pose_value, show, string, symbol, symbols, world, Native, SResult,
};
use super::state::current_state;
use crate::predicates::{self, VisibilityParams};
use crate::render::{
    depth_png, id_image, ids_png, point_cloud_ply, scene_png, Backend, Camera, IdImage, Intrinsics,
};
use crate::world::{Entity, World};

/// A camera in Scheme.
#[derive(Clone, Debug)]
pub struct CameraValue(pub Camera);

impl Custom for CameraValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        let c = &self.0;
        let [x, y, z] = c.pose.xyz();
        Some(Ok(format!(
            "#<camera at ({x:.3} {y:.3} {z:.3}) {:.1}deg {}x{}>",
            c.intrinsics.hfov.to_degrees(),
            c.intrinsics.width,
            c.intrinsics.height
        )))
    }

    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<CameraValue>()
            .is_some_and(|o| o.0 == self.0)
    }
}

/// A depth image in Scheme, from `(render-depth w cam)`.
#[derive(Clone, Debug)]
pub struct DepthValue {
    image: IdImage,
    near: f64,
    far: f64,
}

impl Custom for DepthValue {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(format!(
            "#<depth-image {}x{}>",
            self.image.width, self.image.height
        )))
    }
}

pub(super) const CAMERA_KEYS: &[&str] = &["hfov", "width", "height", "near", "far"];

fn intrinsics_with(fname: &str, rest: &[SteelVal]) -> SResult<Intrinsics> {
    let mut i = current_state().lock().checks.camera;
    for (k, v) in options(fname, rest, CAMERA_KEYS)? {
        set_intrinsic(fname, &mut i, &k, &v)?;
    }
    i.validate().map_err(fail(fname))?;
    Ok(i)
}

pub(super) fn set_intrinsic(
    fname: &str,
    i: &mut Intrinsics,
    key: &str,
    v: &SteelVal,
) -> SResult<()> {
    match key {
        "hfov" => i.hfov = finite(fname, "'hfov (radians)", v)?,
        "width" => i.width = count(fname, "'width (pixels)", v)?.min(u32::MAX as u64) as u32,
        "height" => i.height = count(fname, "'height (pixels)", v)?.min(u32::MAX as u64) as u32,
        "near" => i.near = finite(fname, "'near (metres)", v)?,
        _ => i.far = finite(fname, "'far (metres)", v)?,
    }
    check_pixels(fname, i.width, i.height)
}

/// In a sandboxed session, refuses a camera of more pixels than the sandbox allows.
pub(super) fn check_pixels(fname: &str, width: u32, height: u32) -> SResult<()> {
    let sandbox = current_state().lock().sandbox.clone();
    match sandbox {
        Some(s) => s.check_pixels(fname, width, height).map_err(error),
        None => Ok(()),
    }
}

/// A camera argument: a camera, or a pose of an optical frame (default intrinsics).
pub(super) fn camera_arg(fname: &str, v: &SteelVal) -> SResult<Camera> {
    if let Some(c) = custom::<CameraValue>(v) {
        // However it was made (a robot description's lens too): the sandbox's bound.
        check_pixels(fname, c.0.intrinsics.width, c.0.intrinsics.height)?;
        return Ok(c.0);
    }
    if !matches!(v, SteelVal::ListV(_)) {
        return Err(error(format!(
            "{fname}: the camera must be a camera (make-camera, camera-at-link) or the pose of an optical frame (z forward, x right, y down), got {}",
            show(v)
        )));
    }
    let p = pose(
        fname,
        "the camera pose (optical frame: z forward, x right, y down)",
        v,
    )?;
    let i = current_state().lock().checks.camera;
    Camera::new(p, i).map_err(fail(fname))
}

pub(super) fn camera_value(c: Camera) -> SResult<SteelVal> {
    CameraValue(c).into_steelval()
}

fn params() -> VisibilityParams {
    current_state().lock().checks.visibility
}

/// The file (or folder) a picture is written to: refused in a sandboxed session.
fn path_arg(fname: &str, v: &SteelVal) -> SResult<PathBuf> {
    let p = PathBuf::from(string(fname, "the file name", v)?);
    super::convert::writable(fname)?;
    Ok(p)
}

fn entity_arg(fname: &str, w: &World, v: &SteelVal) -> SResult<Entity> {
    w.resolve(&name(fname, "the object", v)?)
        .map_err(fail(fname))
}

fn occluder_rows(r: &predicates::VisibilityReport) -> SteelVal {
    make_list(
        r.occluders
            .iter()
            .map(|(n, k)| make_list(vec![symbol(n), SteelVal::IntV(*k as isize)]))
            .collect(),
    )
}

/// The `spatula/render` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/render");

    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("make-camera", "pose . options", make_camera),
    native!(
        "camera-at-link",
        "world robot link . options",
        camera_at_link
    ),
    native!("camera?", "value", is_camera),
    native!(
        "camera-looking-at",
        "camera world object",
        camera_looking_at
    ),
    native!("camera-pose", "camera", camera_pose),
    native!("camera-intrinsics", "camera", camera_intrinsics),
    native!("camera-defaults", "", camera_defaults),
    native!("set-camera-default!", "key value", set_camera_default),
    native!("visibility-threshold", "", visibility_threshold),
    native!(
        "set-visibility-threshold!",
        "ratio",
        set_visibility_threshold
    ),
    native!(
        "set-perspective-correction!",
        "on?",
        set_perspective_correction
    ),
    native!("render-backend", "", render_backend),
    native!("set-render-backend!", "backend", set_render_backend),
    native!("gpu-status", "", gpu_status),
    native!("visible?", "world camera object", is_visible),
    native!("visibility", "world camera object", visibility),
    native!(
        "visibility-report",
        "world camera object",
        visibility_report
    ),
    native!("visible-objects", "world camera", visible_objects),
    native!("occluders", "world camera object", occluders),
    native!("render-png", "world camera file", render_png),
    native!("render-ids-png", "world camera file", render_ids_png),
    native!(
        "render-visibility-pngs",
        "world camera object folder",
        render_visibility_pngs
    ),
    native!("render-depth", "world camera", render_depth),
    native!("depth-image-size", "depth-image", depth_image_size),
    native!("depth-image-ref", "depth-image u v", depth_image_ref),
    native!("depth->png", "depth-image file", depth_to_png),
    native!(
        "expected-point-cloud",
        "world camera file",
        expected_point_cloud
    ),
];

fn make_camera(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let p = pose(fname, "the pose of the optical frame", &a[0])?;
    camera_value(Camera::new(p, intrinsics_with(fname, &a[1..])?).map_err(fail(fname))?)
}

fn camera_at_link(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let r = name(fname, "the robot", &a[1])?;
    let link = name(fname, "the link", &a[2])?;
    let i = w
        .index_of(&r)
        .ok_or_else(|| error(format!("{fname}: {}", w.unknown(&r))))?;
    let o = w.object(&r).map_err(fail(fname))?;
    let art = o.articulation().ok_or_else(|| {
        error(format!(
            "{fname}: `{r}` is a `{}`, not a robot",
            o.type_name()
        ))
    })?;
    let l = art.model().link(&link).map_err(fail_robot(fname, &r))?;
    let p = w.entity_pose(Entity::Link(i, l));
    camera_value(Camera::new(p, intrinsics_with(fname, &a[3..])?).map_err(fail(fname))?)
}

fn is_camera(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(custom::<CameraValue>(&a[0]).is_some()))
}

fn camera_looking_at(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let c = camera_arg(fname, &a[0])?;
    let w = world(fname, &a[1])?;
    let e = entity_arg(fname, &w, &a[2])?;
    let (lo, hi) = w.entity_aabb(e);
    let centre = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
    camera_value(c.looking_at(centre))
}

fn camera_pose(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(pose_value(&camera_arg(fname, &a[0])?.pose))
}

fn camera_intrinsics(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let i = camera_arg(fname, &a[0])?.intrinsics;
    Ok(intrinsics_value(&i))
}

fn camera_defaults(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(intrinsics_value(&current_state().lock().checks.camera))
}

fn set_camera_default(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let key = name(fname, "the key", &a[0])?;
    if !CAMERA_KEYS.contains(&key.as_str()) {
        return Err(error(format!(
            "{fname}: unknown key '{key}; known: 'hfov 'width 'height 'near 'far"
        )));
    }
    // Not locked while the value is checked (the check reads the session's sandbox).
    let mut i = current_state().lock().checks.camera;
    set_intrinsic(fname, &mut i, &key, &a[1])?;
    i.validate().map_err(fail(fname))?;
    current_state().lock().checks.camera = i;
    Ok(SteelVal::Void)
}

fn visibility_threshold(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::NumV(params().threshold))
}

fn set_visibility_threshold(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let t = finite(fname, "the threshold", &a[0])?;
    if !(0.0..=1.0).contains(&t) {
        return Err(error(format!(
            "{fname}: the threshold is a ratio of pixels, 0 to 1; got {t}"
        )));
    }
    current_state().lock().checks.visibility.threshold = t;
    Ok(SteelVal::Void)
}

fn set_perspective_correction(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let on = super::convert::boolean(fname, "the flag", &a[0])?;
    current_state()
        .lock()
        .checks
        .visibility
        .perspective_correction = on;
    Ok(SteelVal::Void)
}

fn render_backend(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(symbol(params().backend.name()))
}

fn set_render_backend(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let n = name(fname, "the backend", &a[0])?;
    let b = Backend::parse(&n).ok_or_else(|| {
        error(format!(
            "{fname}: unknown backend '{n}; known: 'auto 'cpu 'gpu"
        ))
    })?;
    current_state().lock().checks.visibility.backend = b;
    Ok(SteelVal::Void)
}

fn gpu_status(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::StringV(crate::render::gpu_status().into()))
}

fn is_visible(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let o = name(fname, "the object", &a[2])?;
    Ok(SteelVal::BoolV(
        predicates::visible(&w, &c, &o, &params()).map_err(fail(fname))?,
    ))
}

fn visibility(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let o = name(fname, "the object", &a[2])?;
    Ok(SteelVal::NumV(
        predicates::visibility(&w, &c, &o, &params()).map_err(fail(fname))?,
    ))
}

fn visibility_report(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let o = name(fname, "the object", &a[2])?;
    let r = predicates::visibility_report(&w, &c, &o, &params()).map_err(fail(fname))?;
    Ok(make_list(vec![
        make_list(vec![symbol("visible"), SteelVal::BoolV(r.visible)]),
        make_list(vec![symbol("ratio"), SteelVal::NumV(r.ratio)]),
        make_list(vec![
            symbol("seen-pixels"),
            SteelVal::IntV(r.visible_pixels as isize),
        ]),
        make_list(vec![
            symbol("expected-pixels"),
            SteelVal::IntV(r.expected_pixels as isize),
        ]),
        make_list(vec![
            symbol("expected-here"),
            SteelVal::NumV(r.expected_here),
        ]),
        make_list(vec![
            symbol("mask-pixels"),
            SteelVal::IntV(r.mask_pixels as isize),
        ]),
        make_list(vec![
            symbol("occluded-fraction"),
            SteelVal::NumV(r.occluded_fraction),
        ]),
        make_list(vec![symbol("occluders"), occluder_rows(&r)]),
    ]))
}

fn visible_objects(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    Ok(symbols(
        &predicates::visible_objects(&w, &c, &params()).map_err(fail(fname))?,
    ))
}

fn occluders(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let o = name(fname, "the object", &a[2])?;
    Ok(symbols(
        &predicates::occluders(&w, &c, &o, &params()).map_err(fail(fname))?,
    ))
}

fn render_png(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let p = path_arg(fname, &a[2])?;
    scene_png(&w, &c, &p, params().backend).map_err(fail(fname))?;
    Ok(SteelVal::StringV(p.to_string_lossy().to_string().into()))
}

fn render_ids_png(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let p = path_arg(fname, &a[2])?;
    let legend = ids_png(&w, &c, &p, params().backend).map_err(fail(fname))?;
    Ok(make_list(
        legend
            .iter()
            .map(|(n, rgb)| {
                make_list(vec![
                    symbol(n),
                    make_list(rgb.iter().map(|&c| SteelVal::IntV(c as isize)).collect()),
                ])
            })
            .collect(),
    ))
}

fn render_visibility_pngs(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let e = entity_arg(fname, &w, &a[2])?;
    let dir = path_arg(fname, &a[3])?;
    let files = visibility_pictures(&w, &c, e, &dir).map_err(|m| error(format!("{fname}: {m}")))?;
    Ok(make_list(
        files
            .iter()
            .map(|p| SteelVal::StringV(p.to_string_lossy().to_string().into()))
            .collect(),
    ))
}

fn render_depth(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let img = id_image(&w, &c, None, params().backend).map_err(fail(fname))?;
    DepthValue {
        image: img,
        near: c.intrinsics.near,
        far: c.intrinsics.far,
    }
    .into_steelval()
}

fn depth_image_size(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = depth_arg(fname, &a[0])?;
    Ok(make_list(vec![
        SteelVal::IntV(d.image.width as isize),
        SteelVal::IntV(d.image.height as isize),
    ]))
}

fn depth_image_ref(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = depth_arg(fname, &a[0])?;
    let u = count(fname, "u (column)", &a[1])?;
    let v = count(fname, "v (row)", &a[2])?;
    if u >= d.image.width as u64 || v >= d.image.height as u64 {
        return Err(error(format!(
            "{fname}: pixel ({u}, {v}) is outside the {}x{} image",
            d.image.width, d.image.height
        )));
    }
    let z = d.image.depth[(v * d.image.width as u64 + u) as usize];
    Ok(if z.is_finite() {
        SteelVal::NumV(z as f64)
    } else {
        SteelVal::BoolV(false)
    })
}

fn depth_to_png(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let d = depth_arg(fname, &a[0])?;
    let p = path_arg(fname, &a[1])?;
    depth_png(&d.image, d.near, d.far, &p).map_err(fail(fname))?;
    Ok(SteelVal::StringV(p.to_string_lossy().to_string().into()))
}

fn expected_point_cloud(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let c = camera_arg(fname, &a[1])?;
    let p = path_arg(fname, &a[2])?;
    let n = point_cloud_ply(&w, &c, &p, params().backend).map_err(fail(fname))?;
    Ok(SteelVal::IntV(n as isize))
}

fn depth_arg(fname: &str, v: &SteelVal) -> SResult<DepthValue> {
    custom::<DepthValue>(v).ok_or_else(|| {
        error(format!(
            "{fname}: expected a depth image from render-depth, got {}",
            show(v)
        ))
    })
}

fn intrinsics_value(i: &Intrinsics) -> SteelVal {
    make_list(vec![
        make_list(vec![symbol("hfov"), SteelVal::NumV(i.hfov)]),
        make_list(vec![symbol("width"), SteelVal::IntV(i.width as isize)]),
        make_list(vec![symbol("height"), SteelVal::IntV(i.height as isize)]),
        make_list(vec![symbol("near"), SteelVal::NumV(i.near)]),
        make_list(vec![symbol("far"), SteelVal::NumV(i.far)]),
    ])
}

/// The paper's Fig. 3: the shaded scene from the camera, the object alone with the camera
/// re-aimed, the object alone from the camera, and the scene's ID image. Creates `dir`.
fn visibility_pictures(
    w: &World,
    camera: &Camera,
    e: Entity,
    dir: &Path,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir)
        .map_err(|err| format!("cannot create the folder {}: {err}", dir.display()))?;
    let backend = params().backend;
    let scene = crate::render::RenderScene::of(w);
    let parts = scene.entity_parts(e);
    let bounds = scene
        .bounds_of(&parts)
        .ok_or_else(|| format!("`{}` has no visual shapes", w.entity_name(e)))?;
    let centre = [0, 1, 2].map(|k| (bounds.0[k] + bounds.1[k]) / 2.0);
    let aimed = camera.looking_at(centre);
    // Renders of the object alone: a world with only that object.
    let alone = alone_world(w, e);
    let mut out = Vec::new();
    let files = [
        ("1-scene.png", None),
        ("2-object-centred.png", Some(aimed)),
        ("3-object-mask.png", Some(*camera)),
    ];
    for (file, cam) in files {
        let p = dir.join(file);
        match cam {
            None => scene_png(w, camera, &p, backend),
            Some(c) => scene_png(&alone, &c, &p, backend),
        }
        .map_err(|err| err.to_string())?;
        out.push(p);
    }
    let p = dir.join("4-scene-ids.png");
    ids_png(w, camera, &p, backend).map_err(|err| err.to_string())?;
    out.push(p);
    Ok(out)
}

/// A world holding only the object of `e` (all its links, for a model).
fn alone_world(w: &World, e: Entity) -> World {
    let keep = w
        .objects()
        .nth(e.object())
        .expect("object index")
        .name()
        .to_string();
    let mut alone = w.clone();
    for n in w.names() {
        if n != keep {
            alone = alone.retract(&n).expect("the name exists");
        }
    }
    alone
}
