//! Pictures: shaded scenes, ID images with a legend, depth images and labelled point
//! clouds, written as PNG and PLY files.

use std::io::Write;
use std::path::Path;

use super::backend::{id_image, Backend};
use super::camera::Camera;
use super::image::IdImage;
use super::scene::RenderScene;
use super::RenderError;
use crate::world::{Entity, World};

fn io_error(path: &Path, e: impl std::fmt::Display) -> RenderError {
    RenderError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// Checks that `path`'s folder exists (the message says which is missing).
fn check_folder(path: &Path) -> Result<(), RenderError> {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() && !d.is_dir() => Err(io_error(
            path,
            format!("the folder {} does not exist; create it first", d.display()),
        )),
        _ => Ok(()),
    }
}

/// Writes an RGB image (row-major, 3 bytes a pixel) as PNG.
pub fn write_png(path: &Path, width: u32, height: u32, rgb: &[u8]) -> Result<(), RenderError> {
    check_folder(path)?;
    let file = std::fs::File::create(path).map_err(|e| io_error(path, e))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()
        .and_then(|mut w| w.write_image_data(rgb))
        .map_err(|e| io_error(path, e))
}

const BACKGROUND: [u8; 3] = [236, 236, 240];

fn to_bytes(c: [f32; 3], shade: f32) -> [u8; 3] {
    c.map(|x| ((x * shade).clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// The shaded scene as RGB bytes, with its width and height (what [`scene_png`] writes).
pub fn scene_rgb(
    world: &World,
    camera: &Camera,
    backend: Backend,
) -> Result<(u32, u32, Vec<u8>), RenderError> {
    let img = id_image(world, camera, None, backend)?;
    let scene = RenderScene::of(world);
    Ok((img.width, img.height, shaded(&img, &scene, None)))
}

/// The shaded scene: each part in its colour, lit by a light at the camera.
pub fn scene_png(
    world: &World,
    camera: &Camera,
    path: &Path,
    backend: Backend,
) -> Result<(), RenderError> {
    let img = id_image(world, camera, None, backend)?;
    let scene = RenderScene::of(world);
    let rgb = shaded(&img, &scene, None);
    write_png(path, img.width, img.height, &rgb)
}

/// The shaded scene with a polyline through world points drawn over it (a base path, 3
/// pixels wide, red, a dot at each corner).
pub fn scene_with_line_png(
    world: &World,
    camera: &Camera,
    points: &[[f64; 3]],
    path: &Path,
    backend: Backend,
) -> Result<(), RenderError> {
    let img = id_image(world, camera, None, backend)?;
    let scene = RenderScene::of(world);
    let mut rgb = shaded(&img, &scene, None);
    let (w, h) = (img.width, img.height);
    let mut dot = |u: f64, v: f64, r: i64| put_dot(&mut rgb, w, h, (u, v), r, PATH_COLOR);
    let screen: Vec<Option<(f64, f64, f64)>> = points.iter().map(|&p| camera.project(p)).collect();
    for leg in screen.windows(2) {
        if let (Some(a), Some(b)) = (leg[0], leg[1]) {
            let n = ((b.0 - a.0).hypot(b.1 - a.1).ceil() as usize).max(1);
            for k in 0..=n {
                let t = k as f64 / n as f64;
                dot(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1), 1);
            }
        }
    }
    for (u, v, _) in screen.into_iter().flatten() {
        dot(u, v, 3);
    }
    write_png(path, img.width, img.height, &rgb)
}

const PATH_COLOR: [u8; 3] = [220, 30, 30];

/// Paints a square of half-width `r` pixels centred on the image point `at` (u, v) of
/// the `width` × `height` RGB bytes `rgb`, clipped to the image.
pub fn put_dot(rgb: &mut [u8], width: u32, height: u32, at: (f64, f64), r: i64, colour: [u8; 3]) {
    let (w, h) = (width as i64, height as i64);
    let (cu, cv) = (at.0.round() as i64, at.1.round() as i64);
    for dv in -r..=r {
        for du in -r..=r {
            let (x, y) = (cu + du, cv + dv);
            if x >= 0 && y >= 0 && x < w && y < h {
                let k = ((y * w + x) * 3) as usize;
                rgb[k..k + 3].copy_from_slice(&colour);
            }
        }
    }
}

/// RGB bytes of an ID image: parts in their colours (or `ids`' distinct colours), shaded.
fn shaded(img: &IdImage, scene: &RenderScene, flat: Option<&[[u8; 3]]>) -> Vec<u8> {
    let mut rgb = Vec::with_capacity(img.ids.len() * 3);
    for i in 0..img.ids.len() {
        let px = match img.ids[i] {
            0 => BACKGROUND,
            id => match flat {
                Some(colors) => colors[id as usize - 1],
                None => to_bytes(scene.parts[id as usize - 1].color, 0.3 + 0.7 * img.shade[i]),
            },
        };
        rgb.extend(px);
    }
    rgb
}

/// A distinct colour per entity (golden-angle hues), for ID images.
fn id_color(k: usize) -> [u8; 3] {
    let h = (k as f32 * 137.508).rem_euclid(360.0) / 60.0;
    let (s, v) = (0.65f32, 0.9f32);
    let c = v * s;
    let x = c * (1.0 - (h % 2.0 - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = v - c;
    [r, g, b].map(|t| ((t + m) * 255.0).round() as u8)
}

/// The ID image: one flat colour per object or link seen, and a legend strip under the
/// image naming each colour. Returns the legend: (name, colour), in world order.
pub fn ids_png(
    world: &World,
    camera: &Camera,
    path: &Path,
    backend: Backend,
) -> Result<Vec<(String, [u8; 3])>, RenderError> {
    let img = id_image(world, camera, None, backend)?;
    let scene = RenderScene::of(world);
    // Colour by entity, so an object's links share nothing but each link is told apart.
    let mut seen: Vec<Entity> = img
        .ids
        .iter()
        .filter(|&&id| id > 0)
        .map(|&id| scene.parts[id as usize - 1].entity)
        .collect();
    seen.sort();
    seen.dedup();
    let colors: Vec<[u8; 3]> = scene
        .parts
        .iter()
        .map(|p| id_color(seen.iter().position(|e| *e == p.entity).unwrap_or(0)))
        .collect();
    let legend: Vec<(String, [u8; 3])> = seen
        .iter()
        .enumerate()
        .map(|(k, e)| (world.entity_name(*e), id_color(k)))
        .collect();
    let mut rgb = shaded(&img, &scene, Some(&colors));
    let (w, h) = (img.width, img.height);
    let strip = legend_strip(&legend, w);
    let strip_h = strip.len() as u32 / (w * 3);
    rgb.extend(strip);
    write_png(path, w, h + strip_h, &rgb)?;
    Ok(legend)
}

/// Rows of `width` pixels listing `(name, colour)` as a swatch and the name in an 8x8 font.
pub(crate) fn legend_strip(legend: &[(String, [u8; 3])], width: u32) -> Vec<u8> {
    const ROW: u32 = 10;
    let w = width as usize;
    let mut rows: Vec<Vec<(String, [u8; 3])>> = vec![Vec::new()];
    let mut used = 0usize;
    for (name, c) in legend {
        let need = 12 + 8 * name.chars().count() + 8;
        if used + need > w && !rows.last().is_some_and(|r| r.is_empty()) {
            rows.push(Vec::new());
            used = 0;
        }
        rows.last_mut().expect("a row").push((name.clone(), *c));
        used += need;
    }
    let height = ROW as usize * rows.len();
    let mut px = vec![255u8; w * height * 3];
    let mut put = |x: usize, y: usize, c: [u8; 3]| {
        if x < w && y < height {
            let i = (y * w + x) * 3;
            px[i..i + 3].copy_from_slice(&c);
        }
    };
    for (r, row) in rows.iter().enumerate() {
        let y0 = r * ROW as usize + 1;
        let mut x = 1usize;
        for (name, c) in row {
            for dy in 0..8 {
                for dx in 0..8 {
                    put(x + dx, y0 + dy, *c);
                }
            }
            x += 11;
            for ch in name.chars() {
                let glyph = font8x8::legacy::BASIC_LEGACY[(ch as usize).min(127)];
                for (dy, bits) in glyph.iter().enumerate() {
                    for dx in 0..8 {
                        if bits & (1 << dx) != 0 {
                            put(x + dx, y0 + dy, [20, 20, 20]);
                        }
                    }
                }
                x += 8;
            }
            x += 9;
        }
    }
    px
}

/// The depth image as a grey PNG: near white, far black, nothing background.
pub fn depth_png(img: &IdImage, near: f64, far: f64, path: &Path) -> Result<(), RenderError> {
    let mut rgb = Vec::with_capacity(img.depth.len() * 3);
    for &d in &img.depth {
        if d.is_finite() {
            let t = ((d as f64 - near) / (far - near)).clamp(0.0, 1.0);
            let g = (255.0 * (1.0 - t).powf(0.5)).round() as u8;
            rgb.extend([g, g, g]);
        } else {
            rgb.extend([0, 0, 40]);
        }
    }
    write_png(path, img.width, img.height, &rgb)
}

/// The point cloud the camera should see, as ASCII PLY: one point per pixel that sees
/// something (world frame, metres), each with the index of its object or link in the
/// header's `comment label` lines. Returns the number of points.
pub fn point_cloud_ply(
    world: &World,
    camera: &Camera,
    path: &Path,
    backend: Backend,
) -> Result<usize, RenderError> {
    check_folder(path)?;
    let img = id_image(world, camera, None, backend)?;
    let scene = RenderScene::of(world);
    let mut labels: Vec<Entity> = Vec::new();
    let axis = camera.pose.isometry().rotation * nalgebra::Vector3::z();
    let o = camera.origin();
    let mut points = Vec::new();
    for v in 0..img.height {
        for u in 0..img.width {
            let i = (v * img.width + u) as usize;
            if img.ids[i] == 0 {
                continue;
            }
            let e = scene.parts[img.ids[i] as usize - 1].entity;
            let label = match labels.iter().position(|x| *x == e) {
                Some(k) => k,
                None => {
                    labels.push(e);
                    labels.len() - 1
                }
            };
            let d = camera.ray_direction(u as f64 + 0.5, v as f64 + 0.5);
            let cos = d[0] * axis.x + d[1] * axis.y + d[2] * axis.z;
            let t = img.depth[i] as f64 / cos;
            points.push(([o[0] + d[0] * t, o[1] + d[1] * t, o[2] + d[2] * t], label));
        }
    }
    let file = std::fs::File::create(path).map_err(|e| io_error(path, e))?;
    let mut out = std::io::BufWriter::new(file);
    let mut text = String::from(
        "ply\nformat ascii 1.0\ncomment spatula expected point cloud (world frame, metres)\n",
    );
    for (k, e) in labels.iter().enumerate() {
        text.push_str(&format!("comment label {k} {}\n", world.entity_name(*e)));
    }
    text.push_str(&format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty int label\nend_header\n",
        points.len()
    ));
    for (p, l) in &points {
        text.push_str(&format!("{:.5} {:.5} {:.5} {l}\n", p[0], p[1], p[2]));
    }
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .map_err(|e| io_error(path, e))?;
    Ok(points.len())
}
