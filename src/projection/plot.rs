//! `spatula project --plot FILE.png`: the scene from above with the start of every object a
//! variation moved, a dot per world coloured by its outcome, and under it one chart per
//! varied quantity: the success rate in each of [`BINS`] bins of its range, a bar, with its
//! 95 % Wilson interval as a whisker.

use std::path::Path;

use super::outcome::{Outcome, Verdict};
use super::summary::{wilson, Summary};
use crate::render::{overhead_camera, put_dot, scene_rgb, write_png, Backend, RenderError};
use crate::world::World;

/// Bins per quantity.
pub const BINS: usize = 6;

const CHART_W: usize = 240;
const CHART_H: usize = 150;
const COLUMNS: usize = 3;
const WHITE: [u8; 3] = [255, 255, 255];
const INK: [u8; 3] = [30, 30, 30];
const GRID: [u8; 3] = [200, 200, 200];
const BAR: [u8; 3] = [90, 140, 210];

/// The colour of a world's dot.
fn colour(v: Verdict) -> [u8; 3] {
    match v {
        Verdict::Success => [40, 170, 60],
        Verdict::Failure => [220, 40, 30],
        Verdict::Error => [150, 60, 200],
        Verdict::InvalidWorld => [120, 120, 120],
    }
}

/// An RGB raster to draw on.
struct Canvas {
    w: usize,
    h: usize,
    px: Vec<u8>,
}

impl Canvas {
    fn new(w: usize, h: usize) -> Canvas {
        Canvas {
            w,
            h,
            px: WHITE.repeat(w * h),
        }
    }

    fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            let i = (y as usize * self.w + x as usize) * 3;
            self.px[i..i + 3].copy_from_slice(&c);
        }
    }

    fn rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: [u8; 3]) {
        for y in y0.min(y1)..=y0.max(y1) {
            for x in x0.min(x1)..=x0.max(x1) {
                self.put(x, y, c);
            }
        }
    }

    fn text(&mut self, x: i64, y: i64, s: &str, c: [u8; 3]) {
        for (k, ch) in s.chars().enumerate() {
            let glyph = font8x8::legacy::BASIC_LEGACY[(ch as usize).min(127)];
            for (dy, bits) in glyph.iter().enumerate() {
                for dx in 0..8 {
                    if bits & (1 << dx) != 0 {
                        self.put(x + 8 * k as i64 + dx, y + dy as i64, c);
                    }
                }
            }
        }
    }

    /// Pastes an RGB image of `w` × `h` at (x, y).
    fn paste(&mut self, x: usize, y: usize, w: usize, h: usize, rgb: &[u8]) {
        for r in 0..h {
            for col in 0..w {
                let i = (r * w + col) * 3;
                self.put(
                    (x + col) as i64,
                    (y + r) as i64,
                    [rgb[i], rgb[i + 1], rgb[i + 2]],
                );
            }
        }
    }
}

/// The quantities the outcomes vary, in first-seen order, with at least two values.
fn quantities(outcomes: &[Outcome]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for o in outcomes {
        for (n, _) in &o.varied.quantities {
            if !names.contains(n) {
                names.push(n.clone());
            }
        }
    }
    names.retain(|n| {
        let mut vs = outcomes.iter().flat_map(|o| {
            o.varied
                .quantities
                .iter()
                .filter(|(m, _)| m == n)
                .map(|(_, v)| *v)
        });
        let first = vs.next();
        vs.any(|v| Some(v) != first)
    });
    names
}

/// Successes and worlds per bin of `name`'s range, with the range.
pub fn binned(outcomes: &[Outcome], name: &str) -> (f64, f64, Vec<(usize, usize)>) {
    let values: Vec<(f64, bool)> = outcomes
        .iter()
        .filter(|o| o.verdict != Verdict::InvalidWorld)
        .flat_map(|o| {
            o.varied
                .quantities
                .iter()
                .filter(|(n, _)| n == name)
                .map(move |(_, v)| (*v, o.verdict == Verdict::Success))
        })
        .collect();
    let lo = values.iter().map(|v| v.0).fold(f64::INFINITY, f64::min);
    let hi = values.iter().map(|v| v.0).fold(f64::NEG_INFINITY, f64::max);
    let mut bins = vec![(0, 0); BINS];
    for (v, ok) in values {
        let k = if hi > lo {
            (((v - lo) / (hi - lo)) * BINS as f64).floor() as usize
        } else {
            0
        };
        let b = &mut bins[k.min(BINS - 1)];
        b.1 += 1;
        b.0 += ok as usize;
    }
    (lo, hi, bins)
}

fn chart(c: &mut Canvas, x0: i64, y0: i64, name: &str, outcomes: &[Outcome]) {
    let (lo, hi, bins) = binned(outcomes, name);
    c.text(x0 + 4, y0 + 4, name, INK);
    let (left, top, right, bottom) = (
        x0 + 30,
        y0 + 18,
        x0 + CHART_W as i64 - 8,
        y0 + CHART_H as i64 - 22,
    );
    for frac in [0.0, 0.5, 1.0] {
        let y = bottom - ((bottom - top) as f64 * frac) as i64;
        c.rect(left, y, right, y, GRID);
    }
    c.text(x0 + 2, top - 4, "1", INK);
    c.text(x0 + 2, bottom - 4, "0", INK);
    let width = (right - left) / BINS as i64;
    for (k, &(ok, n)) in bins.iter().enumerate() {
        if n == 0 {
            continue;
        }
        let bx = left + k as i64 * width;
        let rate = ok as f64 / n as f64;
        let y = |f: f64| bottom - ((bottom - top) as f64 * f) as i64;
        c.rect(bx + 3, y(rate), bx + width - 3, bottom, BAR);
        let (wlo, whi) = wilson(ok, n);
        let mid = bx + width / 2;
        c.rect(mid, y(whi), mid, y(wlo), INK);
        c.rect(mid - 3, y(whi), mid + 3, y(whi), INK);
        c.rect(mid - 3, y(wlo), mid + 3, y(wlo), INK);
    }
    c.text(left, bottom + 6, &format!("{lo:.3}"), INK);
    let label = format!("{hi:.3}");
    c.text(right - 8 * label.len() as i64, bottom + 6, &label, INK);
}

/// Writes the plot of `summary` to `path`: the scene `written` (the belief state as the
/// plan wrote it) from above with the dots, when given, and the charts under it.
pub fn write(summary: &Summary, written: Option<&World>, path: &Path) -> Result<(), RenderError> {
    let names = quantities(&summary.outcomes);
    let rows = names.len().div_ceil(COLUMNS);
    let width = CHART_W * COLUMNS;
    let map = match written {
        Some(w) => {
            let camera = overhead_camera(w, crate::pictures::picture_intrinsics())?;
            let (mw, mh, mut rgb) = scene_rgb(w, &camera, Backend::Cpu)?;
            let (mw, mh) = (mw as usize, mh as usize);
            for o in &summary.outcomes {
                for (obj, [x, y]) in &o.varied.placed {
                    let z = w
                        .object(obj)
                        .map(|ob| {
                            let (lo, hi) = ob.aabb();
                            (lo[2] + hi[2]) / 2.0
                        })
                        .unwrap_or(0.0);
                    if let Some((u, v, _)) = camera.project([*x, *y, z]) {
                        put_dot(&mut rgb, mw as u32, mh as u32, (u, v), 1, colour(o.verdict));
                    }
                }
            }
            Some((mw, mh, rgb))
        }
        None => None,
    };
    let map_h = map.as_ref().map_or(0, |m| m.1);
    let width = width.max(map.as_ref().map_or(0, |m| m.0));
    let legend_h = 14;
    let mut c = Canvas::new(width, map_h + legend_h + rows * CHART_H + 4);
    if let Some((mw, mh, rgb)) = &map {
        c.paste(0, 0, *mw, *mh, rgb);
    }
    let mut x = 4;
    let (n, ok) = summary.counts();
    let head = format!("{ok} of {n} succeeded  ");
    c.text(x, map_h as i64 + 3, &head, INK);
    x += 8 * head.len() as i64;
    for v in [
        Verdict::Success,
        Verdict::Failure,
        Verdict::Error,
        Verdict::InvalidWorld,
    ] {
        c.rect(x, map_h as i64 + 3, x + 7, map_h as i64 + 10, colour(v));
        c.text(x + 10, map_h as i64 + 3, v.name(), INK);
        x += 10 + 8 * v.name().len() as i64 + 12;
    }
    for (k, name) in names.iter().enumerate() {
        let (col, row) = (k % COLUMNS, k / COLUMNS);
        chart(
            &mut c,
            (col * CHART_W) as i64,
            (map_h + legend_h + row * CHART_H) as i64,
            name,
            &summary.outcomes,
        );
    }
    write_png(path, c.w as u32, c.h as u32, &c.px)
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::projection::variation::Varied;

    fn world(k: usize, v: f64, ok: bool) -> Outcome {
        Outcome {
            verdict: if ok {
                Verdict::Success
            } else {
                Verdict::Failure
            },
            varied: Varied {
                quantities: vec![("cup-1 dx".into(), v), ("fixed".into(), 1.0)],
                placed: vec![],
            },
            ..Outcome::new(k, k as u64)
        }
    }

    #[test]
    fn successes_are_binned_over_the_quantitys_range() {
        // Success below 0, failure above: the low bins all succeed, the high ones all fail.
        let outcomes: Vec<Outcome> = (0..60)
            .map(|k| {
                let v = -0.03 + 0.06 * k as f64 / 59.0;
                world(k, v, v < 0.0)
            })
            .collect();
        let (lo, hi, bins) = binned(&outcomes, "cup-1 dx");
        assert!((lo + 0.03).abs() < 1e-12 && (hi - 0.03).abs() < 1e-12);
        assert_eq!(bins.iter().map(|b| b.1).sum::<usize>(), 60);
        assert_eq!(bins[0].0, bins[0].1);
        assert_eq!(bins[BINS - 1].0, 0);
        // A quantity with one value is not charted.
        assert_eq!(quantities(&outcomes), vec!["cup-1 dx".to_string()]);
    }
}
