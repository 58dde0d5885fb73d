//! Choosing a backend and running the paper's three renders with it.
//!
//! `auto` uses a real GPU adapter when there is one (not a software rasterizer), else CPU
//! ray casting: on a machine without a GPU, casting only the needed pixels is faster than
//! rasterizing whole images in software. `cpu` and `gpu` force one.

use super::camera::Camera;
use super::gpu::{GpuRenderer, GpuRequest};
use super::image::IdImage;
use super::raster::rasterize;
use super::raycast::{leaves_in_view, render_pixels_among, render_rect};
use super::scene::RenderScene;
use super::RenderError;
use crate::world::{Entity, World};

/// Which renderer answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// A real GPU if there is one, else CPU ray casting.
    Auto,
    /// CPU ray casting.
    Cpu,
    /// wgpu (any adapter, software ones included).
    Gpu,
}

impl Backend {
    /// From a name: `auto`, `cpu` or `gpu`.
    pub fn parse(s: &str) -> Option<Backend> {
        match s {
            "auto" => Some(Backend::Auto),
            "cpu" => Some(Backend::Cpu),
            "gpu" => Some(Backend::Gpu),
            _ => None,
        }
    }

    /// `$SPATULA_RENDER_BACKEND`, or `auto`.
    pub fn from_env() -> Backend {
        std::env::var("SPATULA_RENDER_BACKEND")
            .ok()
            .and_then(|s| Backend::parse(&s))
            .unwrap_or(Backend::Auto)
    }

    /// `"auto"`, `"cpu"` or `"gpu"`.
    pub fn name(&self) -> &'static str {
        match self {
            Backend::Auto => "auto",
            Backend::Cpu => "cpu",
            Backend::Gpu => "gpu",
        }
    }

    /// The GPU renderer this choice uses, or `None` for ray casting.
    fn gpu(&self) -> Result<Option<&'static GpuRenderer>, RenderError> {
        match self {
            Backend::Cpu => Ok(None),
            Backend::Gpu => GpuRenderer::shared().map(Some),
            Backend::Auto => Ok(GpuRenderer::shared().ok().filter(|g| g.is_hardware())),
        }
    }
}

/// What the GPU backend found, in words: the adapter, or why there is none.
pub fn gpu_status() -> String {
    match GpuRenderer::shared() {
        Ok(g) => g.describe(),
        Err(e) => e.to_string(),
    }
}

/// The paper's three renders, counted.
#[derive(Clone, Debug, PartialEq)]
pub struct ThreeRenders {
    /// Render 1: pixels of the object alone, camera re-aimed at its centre.
    pub expected: usize,
    /// Render 2: the object alone from the real camera: its pixels (row-major indices).
    pub mask: Vec<u32>,
    /// Render 3: the whole scene from the real camera, at each mask pixel: the render part
    /// seen there.
    pub seen: Vec<Option<usize>>,
}

/// The three renders for `target` seen by `camera`.
pub fn three_renders(
    world: &World,
    target: Entity,
    camera: &Camera,
    backend: Backend,
) -> Result<ThreeRenders, RenderError> {
    camera.intrinsics.validate()?;
    let scene = RenderScene::of(world);
    let parts = scene.entity_parts(target);
    let Some(bounds) = scene.bounds_of(&parts) else {
        return Ok(ThreeRenders {
            expected: 0,
            mask: Vec::new(),
            seen: Vec::new(),
        });
    };
    let centre = [
        (bounds.0[0] + bounds.1[0]) / 2.0,
        (bounds.0[1] + bounds.1[1]) / 2.0,
        (bounds.0[2] + bounds.1[2]) / 2.0,
    ];
    let aimed = camera.looking_at(centre);
    if let Some(gpu) = backend.gpu()? {
        let imgs = gpu.render(
            &scene,
            &[
                GpuRequest {
                    camera: aimed,
                    only: Some(&parts),
                },
                GpuRequest {
                    camera: *camera,
                    only: Some(&parts),
                },
                GpuRequest {
                    camera: *camera,
                    only: None,
                },
            ],
        )?;
        let expected = imgs[0].count(&parts);
        let mask: Vec<u32> = (0..imgs[1].ids.len() as u32)
            .filter(|&i| imgs[1].ids[i as usize] > 0)
            .collect();
        let seen = mask
            .iter()
            .map(|&i| {
                let i = i as usize;
                let id = imgs[2].ids[i];
                let hit = (id > 0).then(|| (id as usize - 1, imgs[2].depth[i]));
                settle_tie(hit, imgs[1].ids[i] as usize - 1, imgs[1].depth[i])
            })
            .collect();
        return Ok(ThreeRenders {
            expected,
            mask,
            seen,
        });
    }
    // The object alone: rasterized. The scene at the object's pixels: ray cast.
    let expected = match aimed.screen_box(bounds) {
        Some(rect) => rasterize(&scene, &aimed, &parts, rect).count(&parts),
        None => 0,
    };
    let rect = camera.screen_box(bounds);
    let alone = rect.map(|rect| rasterize(&scene, camera, &parts, rect));
    // The object's pixels, row-major; nothing outside its screen box is drawn.
    let mask: Vec<u32> = match (&alone, rect) {
        (Some(img), Some((u0, v0, u1, v1))) => (v0..v1)
            .flat_map(|v| (u0..u1).map(move |u| v * img.width + u))
            .filter(|&i| img.ids[i as usize] > 0)
            .collect(),
        _ => Vec::new(),
    };
    // Only what lies in front of the object matters: look no farther than just past it,
    // and not at the object itself (rasterized above).
    let until: Vec<f64> = match &alone {
        Some(img) => mask
            .iter()
            .map(|&i| {
                let d = img.depth[i as usize] as f64;
                d + 2e-3 + 2e-4 * d
            })
            .collect(),
        None => Vec::new(),
    };
    // Only leaves whose boxes cover the object's screen box in front of it can cover it.
    let in_view = match rect {
        Some(rect) => {
            let deepest = until.iter().copied().fold(0.0, f64::max);
            leaves_in_view(&scene, camera, rect, deepest, &parts)
        }
        None => Vec::new(),
    };
    let seen = render_pixels_among(&scene, camera, &mask, &until, &in_view)
        .into_iter()
        .zip(&mask)
        .map(|(h, &i)| {
            let img = alone.as_ref().expect("a mask comes from an image");
            let i = i as usize;
            settle_tie(
                h.map(|h| (h.part, h.depth)),
                img.ids[i] as usize - 1,
                img.depth[i],
            )
        })
        .collect();
    Ok(ThreeRenders {
        expected,
        mask,
        seen,
    })
}

/// At one of the object's pixels the scene shows `hit`. Something clearly nearer than the
/// object (by more than 1 mm, plus 0.01 % of the distance) covers it; anything else — the
/// object itself, a part that touches it there (a mug on its counter, decided only by float
/// rounding), or a ray that grazed past its edge — shows the object.
fn settle_tie(hit: Option<(usize, f32)>, own: usize, own_depth: f32) -> Option<usize> {
    let tolerance = 1e-3 + 1e-4 * own_depth;
    match hit {
        Some((p, d)) if d < own_depth - tolerance => Some(p),
        _ => Some(own),
    }
}

/// A whole ID image of the world (or of `only` an entity) seen by `camera`.
pub fn id_image(
    world: &World,
    camera: &Camera,
    only: Option<Entity>,
    backend: Backend,
) -> Result<IdImage, RenderError> {
    camera.intrinsics.validate()?;
    let scene = RenderScene::of(world);
    let parts = only.map(|e| scene.entity_parts(e));
    if let Some(gpu) = backend.gpu()? {
        let mut imgs = gpu.render(
            &scene,
            &[GpuRequest {
                camera: *camera,
                only: parts.as_deref(),
            }],
        )?;
        return Ok(imgs.remove(0));
    }
    let rect = (0, 0, camera.intrinsics.width, camera.intrinsics.height);
    Ok(render_rect(&scene, camera, rect, parts.as_deref()))
}
