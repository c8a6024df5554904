//! The device's pipeline cache kept between runs, next to the IBL bake cache:
//! `pipelines-<driver UUID>-<shaders hash>.bin`, read when a command starts and written back
//! (through a temporary file, `cache_file`) when it ends, if pipelines were added. A missing, foreign or damaged
//! file only means compiling again.

use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glint::gpu::Device;

/// Loads the stored cache into `device` on creation and stores it again on drop.
pub struct PipelineCacheFile {
    device: Arc<Device>,
    path: PathBuf,
    loaded: usize,
}

/// A hash of every embedded shader: a new build with other shaders starts a new file rather than
/// growing the old one with pipelines nothing creates any more.
fn shaders_hash() -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for shader in glint::render::shaders::ALL {
        shader.spirv.hash(&mut h);
    }
    h.finish()
}

impl PipelineCacheFile {
    /// `None` without a cache directory (--no-cache).
    pub fn open(device: &Arc<Device>, cache_dir: Option<&Path>) -> Option<Self> {
        let dir = cache_dir?;
        let path = dir.join(format!("pipelines-{}-{:016x}.bin", device.pipeline_cache_key(), shaders_hash()));
        let mut loaded = 0;
        if let Ok(bytes) = std::fs::read(&path) {
            match device.load_pipeline_cache(&bytes) {
                Ok(()) => {
                    loaded = device.pipeline_cache_data().map_or(0, |d| d.len());
                    log::info!("pipeline cache read from {} ({} bytes)", path.display(), bytes.len());
                }
                Err(e) => log::warn!("'{}': not a usable pipeline cache ({e}); compiling again", path.display()),
            }
        }
        Some(Self { device: device.clone(), path, loaded })
    }

    fn store(&self) -> std::io::Result<bool> {
        let data = self.device.pipeline_cache_data().map_err(std::io::Error::other)?;
        if data.len() == self.loaded {
            return Ok(false);
        }
        glint::cache_file::write_atomically(&self.path, &[&data])?;
        Ok(true)
    }
}

impl Drop for PipelineCacheFile {
    fn drop(&mut self) {
        match self.store() {
            Ok(true) => log::info!("pipeline cache written to {}", self.path.display()),
            Ok(false) => {}
            Err(e) => log::warn!("cannot write the pipeline cache '{}': {e}", self.path.display()),
        }
    }
}
