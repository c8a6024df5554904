//! `SceneUploader`: uploads scenes for a `Renderer`, from any thread.

use std::sync::Arc;

use super::gpu_scene::GpuScene;
use super::mipmaps;
use super::textures::SceneImages;
use crate::gpu::descriptors::DescriptorSetLayout;
use crate::gpu::{Device, Result};
use crate::scene::Scene;

/// Uploads scenes for a `Renderer`; cloneable and `Send`, so a loader thread can upload while
/// the renderer keeps drawing (submissions share the device's locked queue).
#[derive(Clone)]
pub struct SceneUploader {
    pub(crate) scene_layout: Arc<DescriptorSetLayout>,
    /// Built on the first upload that has textures.
    pub(crate) mipgen: Arc<std::sync::Mutex<Option<Arc<mipmaps::MipGenerator>>>>,
    pub(crate) device: Arc<Device>,
}

impl SceneUploader {
    /// Uploads a scene (vertex/index buffers, textures, the material table); waits for it.
    pub fn upload(&self, scene: &Scene) -> Result<GpuScene> {
        self.upload_with(scene, SceneImages::Borrowed(&scene.images))
    }

    /// Like `upload`, but consumes the scene so each decoded image is freed as soon as it is on
    /// the GPU (lower peak memory for one-shot renders).
    pub fn upload_consuming(&self, mut scene: Scene) -> Result<GpuScene> {
        let mut images = std::mem::take(&mut scene.images);
        self.upload_with(&scene, SceneImages::Consumed(&mut images))
    }

    fn upload_with(&self, scene: &Scene, images: SceneImages<'_>) -> Result<GpuScene> {
        GpuScene::upload(self, scene, images)
    }

    /// The mip generator, built on first use.
    pub(crate) fn mipgen(&self) -> Result<Arc<mipmaps::MipGenerator>> {
        let mut slot = self.mipgen.lock().expect("mipgen mutex is never poisoned");
        if slot.is_none() {
            *slot = Some(Arc::new(mipmaps::MipGenerator::new(&self.device)?));
        }
        Ok(slot.clone().expect("set above"))
    }
}
