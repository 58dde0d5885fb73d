//! Costmap pictures (the paper's Fig. 6): the scene seen from straight above, each part in
//! its colour and shaded by height, the costmap as a heatmap over it and, optionally,
//! samples drawn as dots. x runs right, y up.

use std::path::Path;
use std::sync::Arc;

use super::map::{scene_outline, Costmap};
use super::raster::top_view;
use super::{CostmapError, Grid, Region};
use crate::physics::CollisionScene;
use crate::render::{legend_strip, palette_color, write_png};
use crate::world::World;

/// Options of a costmap picture. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PictureOptions {
    /// Width in pixels (480).
    pub width: u32,
    /// Samples drawn as dots (0).
    pub samples: usize,
    /// Seed of those samples (0).
    pub seed: u64,
}

impl Default for PictureOptions {
    fn default() -> Self {
        PictureOptions {
            width: 480,
            samples: 0,
            seed: 0,
        }
    }
}

const BACKGROUND: [f64; 3] = [236.0, 236.0, 240.0];

/// Writes the picture of `map` in `world` to `path` (PNG). Returns the picture's size.
pub fn costmap_png(
    world: &World,
    map: &Arc<Costmap>,
    path: &Path,
    options: &PictureOptions,
) -> Result<(u32, u32), CostmapError> {
    if !(16..=8192).contains(&options.width) {
        return Err(CostmapError::BadParameter(format!(
            "the picture width is {} pixels; it must be 16 to 8192",
            options.width
        )));
    }
    let grid = map.grid();
    let scene = CollisionScene::of(world);
    // Floors are left out: they would hide nothing and darken everything.
    let parts: Vec<usize> = (0..scene.len())
        .filter(|&p| scene.aabb(p).maxs.z > 0.02)
        .collect();
    let outline = parts
        .iter()
        .map(|&p| {
            let b = scene.aabb(p);
            Region::new(
                b.mins.x as f64,
                b.mins.y as f64,
                b.maxs.x as f64,
                b.maxs.y as f64,
            )
        })
        .reduce(|a, b| a.union(&b))
        .or_else(|| scene_outline(world))
        .map_or(grid.region(), |r| r.union(&grid.region()))
        .grown(0.1);
    let px = (outline.x.1 - outline.x.0) / options.width as f64;
    let pixels = Grid::new(&outline, px)?;
    let (w, h) = (pixels.nx(), pixels.ny().min(4 * options.width as usize));
    let (heights, ids) = top_view(world, &parts, &pixels);
    let (zmin, zmax) = heights
        .iter()
        .filter(|z| z.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(*z), b.max(*z))
        });
    let colors: Vec<[f64; 3]> = parts
        .iter()
        .map(|&p| {
            let e = scene.part_entity(p);
            let o = world.objects().nth(e.object()).expect("a part's object");
            palette_color(o.type_name()).map(|c| c as f64 * 255.0)
        })
        .collect();
    let peak = grid.max();
    let stride = pixels.nx() + 1;
    let mut rgb = vec![0u8; w * h * 3];
    for row in 0..h {
        // Row 0 is the top of the picture: the largest y.
        let j = pixels.ny() - 1 - row;
        for i in 0..w {
            let k = j * stride + i;
            let mut c = match ids[k] {
                0 => BACKGROUND,
                id => {
                    let t = if zmax > zmin {
                        (heights[k] - zmin) / (zmax - zmin)
                    } else {
                        1.0
                    };
                    colors[id as usize - 1].map(|v| v * (0.55 + 0.45 * t))
                }
            };
            let (x, y) = pixels.center(i, j);
            let v = map.value(x, y);
            if v > 0.0 && peak > 0.0 {
                let t = v / peak;
                let heat = heat(t);
                let a = 0.45 + 0.45 * t;
                c = [0, 1, 2].map(|n| c[n] * (1.0 - a) + heat[n] * a);
            } else if grid.region().contains(x, y) {
                c = c.map(|v| v * 0.85);
            }
            let o = (row * w + i) * 3;
            for n in 0..3 {
                rgb[o + n] = c[n].round().clamp(0.0, 255.0) as u8;
            }
        }
    }
    let mut dot = |x: f64, y: f64| {
        let ci = ((x - outline.x.0) / px).floor() as isize;
        let cr = (pixels.ny() as isize - 1) - ((y - pixels.corner(0, 0).1) / px).floor() as isize;
        for dr in -3isize..=3 {
            for di in -3isize..=3 {
                let d2 = di * di + dr * dr;
                let (c, r) = (ci + di, cr + dr);
                if d2 > 9 || c < 0 || r < 0 || c >= w as isize || r >= h as isize {
                    continue;
                }
                let o = (r as usize * w + c as usize) * 3;
                let v = if d2 <= 3 { 255 } else { 0 };
                rgb[o..o + 3].copy_from_slice(&[v, v, v]);
            }
        }
    };
    for pose in map.sampler(options.seed).take(options.samples) {
        let [x, y, _] = pose.xyz();
        dot(x, y);
    }
    // What the colours mean, which way is which, how large a metre is, and what was
    // multiplied (text only: a constraint has no colour of its own).
    let swatch = |t: f64| heat(t).map(|v| v.round() as u8);
    let text = [255, 255, 255];
    let mut legend: Vec<(String, [u8; 3])> = vec![
        ("least likely".to_string(), swatch(0.0)),
        ("most likely".to_string(), swatch(1.0)),
    ];
    if options.samples > 0 {
        legend.push((
            format!("{} samples (white dots)", options.samples),
            [40, 40, 40],
        ));
    }
    legend.push((format!("x right, y up; 1 m = {:.0} px", 1.0 / px), text));
    legend.extend(map.constraints().iter().map(|c| (c.describe(), text)));
    let strip = legend_strip(&legend, w as u32);
    let strip_h = strip.len() / (w * 3);
    rgb.extend(strip);
    write_png(path, w as u32, (h + strip_h) as u32, &rgb)?;
    Ok((w as u32, (h + strip_h) as u32))
}

/// A heat colour for `t` in 0..1: dark purple, red, yellow.
fn heat(t: f64) -> [f64; 3] {
    let stops = [
        [60.0, 10.0, 110.0],
        [215.0, 50.0, 40.0],
        [255.0, 225.0, 40.0],
    ];
    let s = t.clamp(0.0, 1.0) * 2.0;
    let (a, b, f) = if s < 1.0 {
        (stops[0], stops[1], s)
    } else {
        (stops[1], stops[2], s - 1.0)
    };
    [0, 1, 2].map(|n| a[n] + (b[n] - a[n]) * f)
}
