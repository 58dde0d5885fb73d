//! A small CPU rasterizer for a few parts at a time: the object-alone renders (1 and 2) of
//! visibility, where a few hundred triangles cover a few hundred pixels and rasterizing
//! them beats casting a ray per pixel. Pixels are sampled at their centres, as the ray
//! caster and the GPU do, so all three agree on which pixels an object covers.

use nalgebra::Point3;

use super::camera::Camera;
use super::image::IdImage;
use super::scene::{tessellate, RenderScene};

/// A vertex in camera space: (x, y, z) with z along the optical axis.
type CamPoint = [f64; 3];

/// Renders `parts` (render part indices) alone into an ID image, only inside `rect`
/// (`u0, v0, u1, v1`). Depth is the distance along the optical axis; no shading.
pub fn rasterize(
    scene: &RenderScene,
    camera: &Camera,
    parts: &[usize],
    rect: (u32, u32, u32, u32),
) -> IdImage {
    let i = &camera.intrinsics;
    let mut img = IdImage::empty(i.width, i.height);
    let focal = i.focal();
    let to_cam = camera.pose.isometry().inverse();
    for &p in parts {
        let part = &scene.parts[p];
        for (k, (shape, at)) in part.shapes.iter().enumerate() {
            let made;
            let (vs, ts): (&[glam::Vec3], &[[u32; 3]]) = match shape.as_trimesh() {
                Some(t) => (t.vertices(), t.indices()),
                None => {
                    made = tessellate(shape.0.as_ref());
                    (&made.0, &made.1)
                }
            };
            let cam: Vec<CamPoint> = vs
                .iter()
                .map(|v| {
                    let w = at * *v;
                    let c = to_cam * Point3::new(w.x as f64, w.y as f64, w.z as f64);
                    [c.x, c.y, c.z]
                })
                .collect();
            // A convex shape hides its far side behind its near side: only triangles facing
            // the camera need filling. Their outward side is away from the shape's centre.
            let centre = part.convex[k].then(|| {
                let n = cam.len() as f64;
                let mut c = [0.0; 3];
                for p in &cam {
                    for d in 0..3 {
                        c[d] += p[d] / n;
                    }
                }
                c
            });
            for t in ts {
                let tri = [cam[t[0] as usize], cam[t[1] as usize], cam[t[2] as usize]];
                if let Some(c) = centre {
                    if faces_away(&tri, c) {
                        continue;
                    }
                }
                let (clipped, n) = clip_near(tri, i.near);
                for t in &clipped[..n] {
                    fill(&mut img, camera, focal, *t, p as u32 + 1, rect);
                }
            }
        }
    }
    img
}

/// Whether a triangle of a convex shape with centre `c` (camera frame) faces away from the
/// camera at the origin.
fn faces_away(t: &[CamPoint; 3], c: [f64; 3]) -> bool {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let (e1, e2) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let mut n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    // Orient the normal outwards, away from the centre.
    if dot(n, sub(t[0], c)) < 0.0 {
        n = [-n[0], -n[1], -n[2]];
    }
    // Facing away when the camera (origin) is behind the plane of the triangle.
    dot(n, t[0]) > 0.0
}

/// The parts of a triangle in front of the near plane: up to two triangles (the first
/// `n` of the array), without allocating.
fn clip_near(tri: [CamPoint; 3], near: f64) -> ([[CamPoint; 3]; 2], usize) {
    let inside = tri.map(|p| p[2] >= near);
    let n = inside.iter().filter(|&&b| b).count();
    if n == 3 {
        return ([tri, tri], 1);
    }
    if n == 0 {
        return ([tri, tri], 0);
    }
    // Sutherland–Hodgman against z = near: a triangle (one vertex inside) or a quad (two).
    let mut poly = [[0.0; 3]; 4];
    let mut len = 0;
    for k in 0..3 {
        let (a, b) = (tri[k], tri[(k + 1) % 3]);
        let (ia, ib) = (inside[k], inside[(k + 1) % 3]);
        if ia {
            poly[len] = a;
            len += 1;
        }
        if ia != ib {
            let t = (near - a[2]) / (b[2] - a[2]);
            poly[len] = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), near];
            len += 1;
        }
    }
    (
        [[poly[0], poly[1], poly[2]], [poly[0], poly[2], poly[3]]],
        len - 2,
    )
}

/// Fills the pixels whose centres the triangle covers, keeping the nearest depth. Each
/// row is cut to the span where all three edge functions are non-negative.
fn fill(
    img: &mut IdImage,
    camera: &Camera,
    f: f64,
    tri: [CamPoint; 3],
    id: u32,
    rect: (u32, u32, u32, u32),
) {
    let i = &camera.intrinsics;
    let (cx, cy) = (i.width as f64 / 2.0, i.height as f64 / 2.0);
    let s: [(f64, f64, f64); 3] =
        tri.map(|p| (cx + f * p[0] / p[2], cy + f * p[1] / p[2], 1.0 / p[2]));
    let area = (s[1].0 - s[0].0) * (s[2].1 - s[0].1) - (s[2].0 - s[0].0) * (s[1].1 - s[0].1);
    if area.abs() < 1e-12 {
        return;
    }
    // Edge k (opposite vertex k) as w_k(x, y) = (a x + b y + c) / area >= 0.
    let edge = |p: (f64, f64, f64), q: (f64, f64, f64)| {
        let a = (p.1 - q.1) / area;
        let b = (q.0 - p.0) / area;
        let c = (p.0 * q.1 - q.0 * p.1) / area;
        (a, b, c)
    };
    let e = [edge(s[1], s[2]), edge(s[2], s[0]), edge(s[0], s[1])];
    let (u0, v0, u1, v1) = rect;
    let min_v = s
        .iter()
        .map(|p| p.1)
        .fold(f64::INFINITY, f64::min)
        .floor()
        .max(v0 as f64) as i64;
    let max_v = s
        .iter()
        .map(|p| p.1)
        .fold(f64::NEG_INFINITY, f64::max)
        .ceil()
        .min(v1 as f64) as i64;
    for v in min_v..max_v {
        let y = v as f64 + 0.5;
        // Each edge bounds x from one side: a x + (b y + c) >= 0.
        let (mut lo, mut hi) = (u0 as f64 - 0.5, u1 as f64 - 0.5);
        let mut empty = false;
        for (a, b, c) in e {
            let k = b * y + c;
            if a > 1e-15 {
                lo = lo.max(-k / a);
            } else if a < -1e-15 {
                hi = hi.min(-k / a);
            } else if k < 0.0 {
                empty = true;
            }
        }
        if empty || lo > hi {
            continue;
        }
        // Pixel centres x = u + 0.5 in [lo, hi].
        let first = (lo - 0.5).ceil().max(u0 as f64) as i64;
        let last = (hi - 0.5).floor().min(u1 as f64 - 1.0) as i64;
        for u in first..=last {
            let x = u as f64 + 0.5;
            let w0 = e[0].0 * x + e[0].1 * y + e[0].2;
            let w1 = e[1].0 * x + e[1].1 * y + e[1].2;
            let w2 = 1.0 - w0 - w1;
            let depth = 1.0 / (w0 * s[0].2 + w1 * s[1].2 + w2 * s[2].2);
            if depth > i.far {
                continue;
            }
            let k = (v as u32 * i.width + u as u32) as usize;
            if (depth as f32) < img.depth[k] {
                img.depth[k] = depth as f32;
                img.ids[k] = id;
            }
        }
    }
}
