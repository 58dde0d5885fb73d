//! Rendering: cameras, ID images by ray casting (CPU) or rasterization (wgpu), and the
//! paper's three renders for visibility.
//!
//! Both backends give the same semantics: every visual part of the world gets an id; a
//! pixel shows the nearest part between the near and far planes along the ray through the
//! pixel's centre. The CPU backend casts only the pixels a question needs; the GPU backend
//! renders whole images and counts them after reading them back.

mod backend;
mod camera;
mod error;
mod gpu;
mod image;
mod picture;
mod raster;
mod raycast;
mod scene;
mod views;

pub use backend::{gpu_status, id_image, three_renders, Backend, ThreeRenders};
pub use camera::{Camera, Intrinsics};
pub use error::RenderError;
pub use image::IdImage;
pub(crate) use picture::legend_strip;
pub use picture::{
    depth_png, ids_png, point_cloud_ply, put_dot, scene_png, scene_rgb, scene_with_line_png,
    write_png,
};
pub use raster::rasterize;
pub use raycast::{
    cast_pixel, cast_pixel_until, leaves_in_view, render_pixels, render_pixels_among, render_rect,
    Hit, LeafInView,
};
pub(crate) use scene::tessellate;
pub use scene::{palette_color, RenderPart, RenderScene};
pub use views::{framed_bounds, overhead_camera};
