//! Reading a renderer's results back for tests and tools: the last frame's HDR image, and the
//! tone-map pass run alone over given pixels.

use ash::vk;

use super::passes::FrameCtx;
use super::{OffscreenTarget, Renderer};
use crate::gpu::upload::{read_back_image, read_back_subresource, Uploader};
use crate::gpu::{Access, Error, Image, ImageDesc, Result};
use crate::settings::Tonemap;

impl Renderer {
    /// The last frame's HDR image (radiance × exposure, premultiplied alpha = coverage) as
    /// RGBA f32, rows top to bottom.
    pub fn read_back_hdr(&mut self) -> Result<Vec<[f32; 4]>> {
        self.finish()?;
        let targets = self.targets.as_ref().ok_or_else(|| Error::Unsupported("no frame was rendered yet".into()))?;
        let bytes = read_back_image(&self.device, &targets.hdr, Access::FRAGMENT_SAMPLED)?;
        Ok(bytes
            .chunks_exact(8)
            .map(|t| std::array::from_fn(|c| half::f16::from_le_bytes([t[2 * c], t[2 * c + 1]]).to_f32()))
            .collect())
    }

    /// One layer of the shadow maps the last frame sampled: its edge and its depths (0 near,
    /// 1 far), rows in map order. For tests.
    #[doc(hidden)]
    pub fn read_back_shadow_layer(&mut self, layer: u32) -> Result<(u32, Vec<f32>)> {
        self.finish()?;
        let image = self.shadows.maps_image().ok_or_else(|| Error::Unsupported("no shadow maps yet".into()))?;
        let bytes = read_back_subresource(&self.device, image, layer, 0, Access::FRAGMENT_SAMPLED)?;
        let depths = bytes.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
        Ok((image.extent().width, depths))
    }

    /// Runs only the tone-map pass over caller-supplied linear RGBA pixels (premultiplied
    /// alpha, rows top to bottom), returning RGBA8. For tests and tools.
    pub fn tonemap_pixels(&mut self, pixels: &[[f32; 4]], width: u32, height: u32, op: Tonemap) -> Result<Vec<u8>> {
        assert_eq!(pixels.len(), (width * height) as usize, "tonemap_pixels: pixel count matches size");
        let source = Image::new(
            &self.device,
            ImageDesc::d2(width, height, vk::Format::R32G32B32A32_SFLOAT)
                .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
            "tonemap test source",
        )?;
        let mut uploader = Uploader::new(&self.device);
        uploader.image(&source, bytemuck::cast_slice(pixels), Access::FRAGMENT_SAMPLED, "tonemap test source")?;
        uploader.finish()?;
        let output = OffscreenTarget::new(&self.device, width, height)?;

        let (slot_index, cmd) = self.begin_slot()?;
        let slot = &mut self.slots[slot_index];
        let ctx = FrameCtx { cmd, descriptors: &slot.descriptors, extent: output.image.extent(), instances: None };
        self.tonemap.record(&ctx, &source, &output.target(), op)?;
        self.submit_slot(slot_index, &[], &[])?;
        self.finish()?;
        output.read_back(&self.device)
    }
}
