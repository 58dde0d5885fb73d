//! The CPU backend: ray casting with parry against the exact shapes and meshes, over the
//! render scene's BVH, in parallel over rows (rayon). Only the pixels asked for are cast:
//! an object's screen box for renders 1 and 2, the object's mask for render 3.

use parry3d::math::Vector as PVec;
use parry3d::query::Ray;
use rayon::prelude::*;

use super::camera::Camera;
use super::image::IdImage;
use super::scene::RenderScene;

/// The focal length of a camera, remembered for the last camera asked (a render asks for
/// the same one at every pixel, and `tan` shows in profiles).
fn focal_of(camera: &Camera) -> f64 {
    thread_local! {
        static LAST: std::cell::Cell<(f64, u32, f64)> = const { std::cell::Cell::new((f64::NAN, 0, 0.0)) };
    }
    let (hfov, w) = (camera.intrinsics.hfov, camera.intrinsics.width);
    LAST.with(|c| {
        let (h, wd, f) = c.get();
        if h == hfov && wd == w {
            f
        } else {
            let f = camera.intrinsics.focal();
            c.set((hfov, w, f));
            f
        }
    })
}

/// What a ray hit: the part, the depth along the optical axis and the headlight shade.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Render part index.
    pub part: usize,
    /// Depth along the optical axis, metres.
    pub depth: f32,
    /// Lambert shade for a light at the camera, 0..1.
    pub shade: f32,
}

/// The first hit of the ray through pixel centre `(u + 0.5, v + 0.5)`, among all parts or
/// only `only`. Geometry nearer than the near plane is clipped (the ray starts there, as a
/// rasterizer clips it); hits beyond the far plane do not count.
pub fn cast_pixel(
    scene: &RenderScene,
    camera: &Camera,
    u: u32,
    v: u32,
    only: Option<&[usize]>,
) -> Option<Hit> {
    cast_pixel_until(scene, camera, u, v, only, camera.intrinsics.far, &[])
}

/// The ray through a pixel centre, from the near plane to a depth limit.
struct PixelRay {
    ray: Ray,
    /// Distance along the ray from the camera origin to its start (the near plane).
    start: f64,
    /// Cosine between the ray and the optical axis (depth = distance × cos).
    cos: f64,
    /// Longest distance along the ray that counts.
    max: f64,
}

impl PixelRay {
    /// The ray through `(u + 0.5, v + 0.5)` looking no farther than depth `until` (at
    /// most the far plane); `None` when that is not beyond the near plane.
    fn new(camera: &Camera, u: u32, v: u32, until: f64) -> Option<PixelRay> {
        let d = camera.ray_direction_with(focal_of(camera), u as f64 + 0.5, v as f64 + 0.5);
        let axis = camera.pose.isometry().rotation * nalgebra::Vector3::z();
        let cos = d[0] * axis.x + d[1] * axis.y + d[2] * axis.z;
        let (near, far) = (camera.intrinsics.near, until.min(camera.intrinsics.far));
        if far <= near {
            return None;
        }
        let start = near / cos;
        let o = camera.origin();
        let ray = Ray::new(
            PVec::new(
                (o[0] + d[0] * start) as f32,
                (o[1] + d[1] * start) as f32,
                (o[2] + d[2] * start) as f32,
            ),
            PVec::new(d[0] as f32, d[1] as f32, d[2] as f32),
        );
        Some(PixelRay {
            ray,
            start,
            cos,
            max: (far - near) / cos,
        })
    }

    /// Where the ray meets shape `shape` of `part` before `best`: the time of impact
    /// and the headlight shade.
    fn hit(&self, scene: &RenderScene, part: usize, shape: usize, best: f32) -> Option<(f32, f32)> {
        let ray = &self.ray;
        if let Some(planes) = &scene.parts[part].planes[shape] {
            let (t, n) = super::scene::ray_convex(planes, ray.origin, ray.dir, best)?;
            return Some((t, n.dot(ray.dir).abs()));
        }
        let (s, at) = &scene.parts[part].shapes[shape];
        let h = s.cast_ray_and_get_normal(at, ray, best, false)?;
        let n = h.normal;
        let shade = (n.x * ray.dir.x + n.y * ray.dir.y + n.z * ray.dir.z).abs();
        Some((h.time_of_impact, shade))
    }

    /// Whether the ray meets the box before time `limit` (slab test).
    fn meets_box(&self, b: &parry3d::bounding_volume::Aabb, limit: f32) -> bool {
        let (o, d) = (self.ray.origin, self.ray.dir);
        let (mut t0, mut t1) = (0.0f32, limit);
        for (lo, hi, o, d) in [
            (b.mins.x, b.maxs.x, o.x, d.x),
            (b.mins.y, b.maxs.y, o.y, d.y),
            (b.mins.z, b.maxs.z, o.z, d.z),
        ] {
            if d.abs() < 1e-12 {
                if o < lo || o > hi {
                    return false;
                }
                continue;
            }
            let (a, c) = ((lo - o) / d, (hi - o) / d);
            let (near, far) = if a < c { (a, c) } else { (c, a) };
            t0 = t0.max(near);
            t1 = t1.min(far);
            if t0 > t1 {
                return false;
            }
        }
        true
    }

    fn hit_at(&self, part: usize, t: f32, shade: f32) -> Hit {
        Hit {
            part,
            depth: ((self.start + t as f64) * self.cos) as f32,
            shade,
        }
    }
}

/// As [`cast_pixel`], ignoring everything farther than `until` along the optical axis
/// (at most the far plane) and the parts in `skip`: "is anything else in front of this
/// depth?" prunes most of the scene.
pub fn cast_pixel_until(
    scene: &RenderScene,
    camera: &Camera,
    u: u32,
    v: u32,
    only: Option<&[usize]>,
    until: f64,
    skip: &[usize],
) -> Option<Hit> {
    let r = PixelRay::new(camera, u, v, until)?;
    let mut best: Option<(usize, f32, f32)> = None;
    match only {
        Some(parts) => {
            for &p in parts {
                for k in 0..scene.parts[p].shapes.len() {
                    let limit = best.map_or(r.max as f32, |b| b.1);
                    if let Some((t, sh)) = r.hit(scene, p, k, limit) {
                        if t < limit {
                            best = Some((p, t, sh));
                        }
                    }
                }
            }
        }
        None => {
            let shades = std::cell::Cell::new(0.0f32);
            let found = scene.bvh().cast_ray(&r.ray, r.max as f32, |leaf, limit| {
                let (p, k) = scene.leaves[leaf as usize];
                if skip.contains(&p) {
                    return None;
                }
                let (t, sh) = r.hit(scene, p, k, limit)?;
                shades.set(sh);
                Some(t)
            });
            if let Some((leaf, t)) = found {
                let (p, k) = scene.leaves[leaf as usize];
                // The shade of the winning leaf (the closure may have seen others after it).
                let shade = r.hit(scene, p, k, t + 1e-4).map_or(shades.get(), |h| h.1);
                best = Some((p, t, shade));
            }
        }
    }
    best.map(|(part, t, shade)| r.hit_at(part, t, shade))
}

/// A leaf of a render scene's BVH (a part's shape) and the pixel rectangle
/// `(u0, v0, u1, v1)` its box covers.
pub type LeafInView = (usize, (u32, u32, u32, u32));

/// The scene's leaves (shapes) that can show in `rect` nearer than depth `until`, each
/// with the pixel rectangle (within `rect`) that its bounding box covers; the parts in
/// `skip` left out. A ray through a pixel outside a leaf's rectangle cannot hit it, so
/// casting against this list is casting against the whole scene.
pub fn leaves_in_view(
    scene: &RenderScene,
    camera: &Camera,
    rect: (u32, u32, u32, u32),
    until: f64,
    skip: &[usize],
) -> Vec<LeafInView> {
    let (u0, v0, u1, v1) = rect;
    let depths = (camera.intrinsics.near, until.min(camera.intrinsics.far));
    scene
        .leaves
        .iter()
        .enumerate()
        .filter(|(_, (p, _))| !skip.contains(p))
        .filter_map(|(leaf, &(p, k))| {
            let b = &scene.parts[p].boxes[k];
            let bounds = (
                [b.mins.x, b.mins.y, b.mins.z].map(f64::from),
                [b.maxs.x, b.maxs.y, b.maxs.z].map(f64::from),
            );
            if !camera.box_may_show_in(bounds, rect, depths) {
                return None;
            }
            // Its own rectangle where the box is wholly in front of the camera; a box that
            // straddles the camera plane may show anywhere in `rect`.
            let (r, _) = camera.screen_box_and_depth(bounds)?;
            let r = (r.0.max(u0), r.1.max(v0), r.2.min(u1), r.3.min(v1));
            (r.0 < r.2 && r.1 < r.3).then_some((leaf, r))
        })
        .collect()
}

/// As [`render_pixels`] with no part skipped but those left out of `leaves` (from
/// [`leaves_in_view`] over a rectangle holding every pixel): each pixel's ray is tested
/// only against the leaves whose rectangle holds it, nearest first wins.
pub fn render_pixels_among(
    scene: &RenderScene,
    camera: &Camera,
    pixels: &[u32],
    until: &[f64],
    leaves: &[LeafInView],
) -> Vec<Option<Hit>> {
    let w = camera.intrinsics.width;
    pixels
        .par_iter()
        .with_min_len(64)
        .enumerate()
        .map(|(k, &i)| {
            let (u, v) = (i % w, i / w);
            let mut ray: Option<Option<PixelRay>> = None;
            let mut best: Option<(usize, f32, f32)> = None;
            for &(leaf, (u0, v0, u1, v1)) in leaves {
                if !(u0 <= u && u < u1 && v0 <= v && v < v1) {
                    continue;
                }
                let Some(r) = ray.get_or_insert_with(|| PixelRay::new(camera, u, v, until[k]))
                else {
                    break;
                };
                let (p, s) = scene.leaves[leaf];
                let limit = best.map_or(r.max as f32, |b| b.1);
                // The box first: most rays through a box's rectangle still miss it.
                if !r.meets_box(&scene.parts[p].boxes[s], limit) {
                    continue;
                }
                if let Some((t, sh)) = r.hit(scene, p, s, limit) {
                    if t < limit {
                        best = Some((p, t, sh));
                    }
                }
            }
            let r = ray.flatten()?;
            best.map(|(part, t, shade)| r.hit_at(part, t, shade))
        })
        .collect()
}

/// An ID image of the pixels in `rect` (`u0, v0, u1, v1`), the rest empty.
pub fn render_rect(
    scene: &RenderScene,
    camera: &Camera,
    rect: (u32, u32, u32, u32),
    only: Option<&[usize]>,
) -> IdImage {
    let (w, h) = (camera.intrinsics.width, camera.intrinsics.height);
    let mut img = IdImage::empty(w, h);
    let (u0, v0, u1, v1) = rect;
    let rows: Vec<(u32, Vec<Option<Hit>>)> = (v0..v1)
        .into_par_iter()
        .map(|v| {
            (
                v,
                (u0..u1)
                    .map(|u| cast_pixel(scene, camera, u, v, only))
                    .collect(),
            )
        })
        .collect();
    for (v, hits) in rows {
        for (k, hit) in hits.into_iter().enumerate() {
            if let Some(hit) = hit {
                let i = (v * w + u0 + k as u32) as usize;
                img.ids[i] = hit.part as u32 + 1;
                img.depth[i] = hit.depth;
                img.shade[i] = hit.shade;
            }
        }
    }
    img
}

/// The first hit at each of `pixels` (pixel indices, row-major), looking no farther than
/// the matching depth of `until` (or the far plane), ignoring the parts in `skip`.
pub fn render_pixels(
    scene: &RenderScene,
    camera: &Camera,
    pixels: &[u32],
    until: Option<&[f64]>,
    skip: &[usize],
) -> Vec<Option<Hit>> {
    let w = camera.intrinsics.width;
    let far = camera.intrinsics.far;
    pixels
        .par_iter()
        .enumerate()
        .map(|(k, &i)| {
            let limit = until.map_or(far, |d| d[k]);
            cast_pixel_until(scene, camera, i % w, i / w, None, limit, skip)
        })
        .collect()
}
