//! Scheme module `spatula/render`: cameras, visibility, occluders and pictures.

use std::path::{Path, PathBuf};

use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{
    count, custom, error, fail, fail_robot, finite, make_list, name, options, pose, pose_value,
    show, string, symbol, symbols, world, SResult,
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
    Ok(())
}

/// A camera argument: a camera, or a pose of an optical frame (default intrinsics).
pub(super) fn camera_arg(fname: &str, v: &SteelVal) -> SResult<Camera> {
    if let Some(c) = custom::<CameraValue>(v) {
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

fn path_arg(fname: &str, v: &SteelVal) -> SResult<PathBuf> {
    Ok(PathBuf::from(string(fname, "the file name", v)?))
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

    scheme_fn!(m, "make-camera", "pose . options", |a| {
        const F: &str = "make-camera";
        let p = pose(F, "the pose of the optical frame", &a[0])?;
        camera_value(Camera::new(p, intrinsics_with(F, &a[1..])?).map_err(fail(F))?)
    });
    scheme_fn!(m, "camera-at-link", "world robot link . options", |a| {
        const F: &str = "camera-at-link";
        let w = world(F, &a[0])?;
        let r = name(F, "the robot", &a[1])?;
        let link = name(F, "the link", &a[2])?;
        let i = w
            .index_of(&r)
            .ok_or_else(|| error(format!("{F}: {}", w.unknown(&r))))?;
        let o = w.object(&r).map_err(fail(F))?;
        let art = o
            .articulation()
            .ok_or_else(|| error(format!("{F}: `{r}` is a `{}`, not a robot", o.type_name())))?;
        let l = art.model().link(&link).map_err(fail_robot(F, &r))?;
        let p = w.entity_pose(Entity::Link(i, l));
        camera_value(Camera::new(p, intrinsics_with(F, &a[3..])?).map_err(fail(F))?)
    });
    scheme_fn!(m, "camera?", "value", |a| {
        Ok(SteelVal::BoolV(custom::<CameraValue>(&a[0]).is_some()))
    });
    scheme_fn!(m, "camera-looking-at", "camera world object", |a| {
        const F: &str = "camera-looking-at";
        let c = camera_arg(F, &a[0])?;
        let w = world(F, &a[1])?;
        let e = entity_arg(F, &w, &a[2])?;
        let (lo, hi) = w.entity_aabb(e);
        let centre = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
        camera_value(c.looking_at(centre))
    });
    scheme_fn!(m, "camera-pose", "camera", |a| {
        Ok(pose_value(&camera_arg("camera-pose", &a[0])?.pose))
    });
    scheme_fn!(m, "camera-intrinsics", "camera", |a| {
        let i = camera_arg("camera-intrinsics", &a[0])?.intrinsics;
        Ok(intrinsics_value(&i))
    });
    scheme_fn!(m, "camera-defaults", "", |_a| {
        Ok(intrinsics_value(&current_state().lock().checks.camera))
    });
    scheme_fn!(m, "set-camera-default!", "key value", |a| {
        const F: &str = "set-camera-default!";
        let key = name(F, "the key", &a[0])?;
        if !CAMERA_KEYS.contains(&key.as_str()) {
            return Err(error(format!(
                "{F}: unknown key '{key}; known: 'hfov 'width 'height 'near 'far"
            )));
        }
        let shared = current_state();
        let mut s = shared.lock();
        let mut i = s.checks.camera;
        set_intrinsic(F, &mut i, &key, &a[1])?;
        i.validate().map_err(fail(F))?;
        s.checks.camera = i;
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "visibility-threshold", "", |_a| {
        Ok(SteelVal::NumV(params().threshold))
    });
    scheme_fn!(m, "set-visibility-threshold!", "ratio", |a| {
        const F: &str = "set-visibility-threshold!";
        let t = finite(F, "the threshold", &a[0])?;
        if !(0.0..=1.0).contains(&t) {
            return Err(error(format!(
                "{F}: the threshold is a ratio of pixels, 0 to 1; got {t}"
            )));
        }
        current_state().lock().checks.visibility.threshold = t;
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "set-perspective-correction!", "on?", |a| {
        let on = super::convert::boolean("set-perspective-correction!", "the flag", &a[0])?;
        current_state()
            .lock()
            .checks
            .visibility
            .perspective_correction = on;
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "render-backend", "", |_a| Ok(symbol(
        params().backend.name()
    )));
    scheme_fn!(m, "set-render-backend!", "backend", |a| {
        const F: &str = "set-render-backend!";
        let n = name(F, "the backend", &a[0])?;
        let b = Backend::parse(&n)
            .ok_or_else(|| error(format!("{F}: unknown backend '{n}; known: 'auto 'cpu 'gpu")))?;
        current_state().lock().checks.visibility.backend = b;
        Ok(SteelVal::Void)
    });
    scheme_fn!(m, "gpu-status", "", |_a| {
        Ok(SteelVal::StringV(crate::render::gpu_status().into()))
    });
    scheme_fn!(m, "visible?", "world camera object", |a| {
        const F: &str = "visible?";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let o = name(F, "the object", &a[2])?;
        Ok(SteelVal::BoolV(
            predicates::visible(&w, &c, &o, &params()).map_err(fail(F))?,
        ))
    });
    scheme_fn!(m, "visibility", "world camera object", |a| {
        const F: &str = "visibility";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let o = name(F, "the object", &a[2])?;
        Ok(SteelVal::NumV(
            predicates::visibility(&w, &c, &o, &params()).map_err(fail(F))?,
        ))
    });
    scheme_fn!(m, "visibility-report", "world camera object", |a| {
        const F: &str = "visibility-report";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let o = name(F, "the object", &a[2])?;
        let r = predicates::visibility_report(&w, &c, &o, &params()).map_err(fail(F))?;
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
    });
    scheme_fn!(m, "visible-objects", "world camera", |a| {
        const F: &str = "visible-objects";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        Ok(symbols(
            &predicates::visible_objects(&w, &c, &params()).map_err(fail(F))?,
        ))
    });
    scheme_fn!(m, "occluders", "world camera object", |a| {
        const F: &str = "occluders";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let o = name(F, "the object", &a[2])?;
        Ok(symbols(
            &predicates::occluders(&w, &c, &o, &params()).map_err(fail(F))?,
        ))
    });
    scheme_fn!(m, "render-png", "world camera file", |a| {
        const F: &str = "render-png";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let p = path_arg(F, &a[2])?;
        scene_png(&w, &c, &p, params().backend).map_err(fail(F))?;
        Ok(SteelVal::StringV(p.to_string_lossy().to_string().into()))
    });
    scheme_fn!(m, "render-ids-png", "world camera file", |a| {
        const F: &str = "render-ids-png";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let p = path_arg(F, &a[2])?;
        let legend = ids_png(&w, &c, &p, params().backend).map_err(fail(F))?;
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
    });
    scheme_fn!(
        m,
        "render-visibility-pngs",
        "world camera object folder",
        |a| {
            const F: &str = "render-visibility-pngs";
            let w = world(F, &a[0])?;
            let c = camera_arg(F, &a[1])?;
            let e = entity_arg(F, &w, &a[2])?;
            let dir = path_arg(F, &a[3])?;
            let files =
                visibility_pictures(&w, &c, e, &dir).map_err(|m| error(format!("{F}: {m}")))?;
            Ok(make_list(
                files
                    .iter()
                    .map(|p| SteelVal::StringV(p.to_string_lossy().to_string().into()))
                    .collect(),
            ))
        }
    );
    scheme_fn!(m, "render-depth", "world camera", |a| {
        const F: &str = "render-depth";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let img = id_image(&w, &c, None, params().backend).map_err(fail(F))?;
        DepthValue {
            image: img,
            near: c.intrinsics.near,
            far: c.intrinsics.far,
        }
        .into_steelval()
    });
    scheme_fn!(m, "depth-image-size", "depth-image", |a| {
        let d = depth_arg("depth-image-size", &a[0])?;
        Ok(make_list(vec![
            SteelVal::IntV(d.image.width as isize),
            SteelVal::IntV(d.image.height as isize),
        ]))
    });
    scheme_fn!(m, "depth-image-ref", "depth-image u v", |a| {
        const F: &str = "depth-image-ref";
        let d = depth_arg(F, &a[0])?;
        let u = count(F, "u (column)", &a[1])?;
        let v = count(F, "v (row)", &a[2])?;
        if u >= d.image.width as u64 || v >= d.image.height as u64 {
            return Err(error(format!(
                "{F}: pixel ({u}, {v}) is outside the {}x{} image",
                d.image.width, d.image.height
            )));
        }
        let z = d.image.depth[(v * d.image.width as u64 + u) as usize];
        Ok(if z.is_finite() {
            SteelVal::NumV(z as f64)
        } else {
            SteelVal::BoolV(false)
        })
    });
    scheme_fn!(m, "depth->png", "depth-image file", |a| {
        const F: &str = "depth->png";
        let d = depth_arg(F, &a[0])?;
        let p = path_arg(F, &a[1])?;
        depth_png(&d.image, d.near, d.far, &p).map_err(fail(F))?;
        Ok(SteelVal::StringV(p.to_string_lossy().to_string().into()))
    });
    scheme_fn!(m, "expected-point-cloud", "world camera file", |a| {
        const F: &str = "expected-point-cloud";
        let w = world(F, &a[0])?;
        let c = camera_arg(F, &a[1])?;
        let p = path_arg(F, &a[2])?;
        let n = point_cloud_ply(&w, &c, &p, params().backend).map_err(fail(F))?;
        Ok(SteelVal::IntV(n as isize))
    });
    m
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
