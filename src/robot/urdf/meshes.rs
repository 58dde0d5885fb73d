//! Finding the mesh files a URDF names, and reading each once per process.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use super::{environment_package_path, UrdfOptions};
use crate::geometry::{mesh_shapes, GeometryError, MeshMode, Shape};
use crate::robot::RobotError;

/// Where a mesh named in a URDF lives; see the `urdf` module's docs for the search order.
pub fn resolve_mesh(
    filename: &str,
    link: &str,
    base_dir: Option<&Path>,
    options: &UrdfOptions,
) -> Result<PathBuf, RobotError> {
    let mut tried = Vec::new();
    // Under the readable directories: resolved, or (a missing file) as written. Checked
    // before whether the file exists, so that the answer says nothing of paths outside.
    let allowed = |p: &Path| match &options.readable {
        None => true,
        Some(dirs) => match p.canonicalize() {
            Ok(real) => dirs.iter().any(|d| real.starts_with(d)),
            Err(_) => {
                p.is_absolute()
                    && !p.components().any(|c| c == std::path::Component::ParentDir)
                    && dirs.iter().any(|d| p.starts_with(d))
            }
        },
    };
    let found = |p: PathBuf, tried: &mut Vec<String>| {
        if !allowed(&p) {
            tried.push(format!(
                "{} (outside the directories it may read)",
                p.display()
            ));
            None
        } else if !p.is_file() {
            tried.push(p.display().to_string());
            None
        } else {
            Some(p)
        }
    };
    if let Some(rest) = filename.strip_prefix("package://") {
        let mut dirs: Vec<PathBuf> = options.package_path.clone();
        if options.readable.is_none() {
            dirs.extend(environment_package_path());
        }
        // The URDF's folder and every folder above it, as PyBullet does: a package path
        // that names no installed package is often a folder beside the file
        // (`package://meshes/...` next to `franka_panda/panda.urdf`).
        if let Some(mut d) = base_dir.map(Path::to_path_buf) {
            loop {
                dirs.push(d.clone());
                if !d.pop() {
                    break;
                }
            }
        }
        for d in dirs {
            if let Some(p) = found(d.join(rest), &mut tried) {
                return Ok(p);
            }
        }
    } else if let Some(abs) = filename.strip_prefix("file://") {
        if let Some(p) = found(PathBuf::from(abs), &mut tried) {
            return Ok(p);
        }
    } else {
        let p = match base_dir {
            Some(d) => d.join(filename),
            None => PathBuf::from(filename),
        };
        if let Some(p) = found(p, &mut tried) {
            return Ok(p);
        }
    }
    Err(RobotError::MissingMesh {
        filename: filename.to_string(),
        link: link.to_string(),
        searched: tried,
    })
}

type MeshCache = Mutex<HashMap<(PathBuf, MeshMode, [u64; 3]), Arc<Vec<Shape>>>>;

/// Mesh shapes, read once per file, mode and scale for the whole process.
pub fn cached_mesh(
    path: &Path,
    mode: MeshMode,
    scale: [f64; 3],
    use_cache: bool,
) -> Result<Arc<Vec<Shape>>, GeometryError> {
    if !use_cache {
        return Ok(Arc::new(mesh_shapes(path, mode, scale)?));
    }
    static CACHE: OnceLock<MeshCache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = (path.to_path_buf(), mode, scale.map(f64::to_bits));
    if let Some(s) = cache.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
        return Ok(s.clone());
    }
    let shapes = Arc::new(mesh_shapes(path, mode, scale)?);
    cache
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(key, shapes.clone());
    Ok(shapes)
}
