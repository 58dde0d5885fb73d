//! Errors of rendering.

use thiserror::Error;

/// Why a render could not be made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RenderError {
    /// Bad intrinsics or pose; the message names the value.
    #[error("bad camera: {0}")]
    BadCamera(String),
    /// The GPU backend was asked for and no adapter exists.
    #[error("no GPU adapter for the `gpu` render backend (tried: {tried}); install a driver (e.g. `apt-get install mesa-vulkan-drivers` for Vulkan, or Mesa's GL/EGL), set WGPU_BACKEND=gl|vulkan, or use the `cpu` backend")]
    NoAdapter {
        /// What was tried.
        tried: String,
    },
    /// The GPU failed while rendering.
    #[error("GPU rendering failed: {0}")]
    Gpu(String),
    /// A file could not be written.
    #[error("cannot write {path}: {reason}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        reason: String,
    },
}
