//! ID images: for each pixel, which part is nearest (or none) and how far.

/// An ID image, row-major from the top-left pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct IdImage {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Per pixel: 0 for nothing, else the render part's index + 1.
    pub ids: Vec<u32>,
    /// Per pixel: depth along the optical axis, metres (infinite where nothing was hit).
    pub depth: Vec<f32>,
    /// Per pixel: how bright a headlight makes the surface, 0..1 (for pictures).
    pub shade: Vec<f32>,
}

impl IdImage {
    /// An image with nothing in it.
    pub fn empty(width: u32, height: u32) -> IdImage {
        let n = (width * height) as usize;
        IdImage {
            width,
            height,
            ids: vec![0; n],
            depth: vec![f32::INFINITY; n],
            shade: vec![0.0; n],
        }
    }

    /// The part seen at pixel `(u, v)`, if any.
    pub fn part_at(&self, u: u32, v: u32) -> Option<usize> {
        let id = self.ids[(v * self.width + u) as usize];
        (id > 0).then(|| id as usize - 1)
    }

    /// How many pixels show one of `parts`.
    pub fn count(&self, parts: &[usize]) -> usize {
        self.ids
            .iter()
            .filter(|&&id| id > 0 && parts.contains(&(id as usize - 1)))
            .count()
    }
}
