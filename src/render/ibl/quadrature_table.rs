//! The quadrature table (`shaders/ibl/quadrature_table.comp`): one environment level with
//! size² faces as (L·Ω, Ω) per texel, which the irradiance and rough-prefilter bakes sum over.

use std::sync::Arc;

use ash::vk;

use super::bake_pass::{BakeConstants, BakeIo, BakePass, BakeSource};
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::DescriptorPool;
use crate::gpu::image::ImageView;
use crate::gpu::{Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::shaders;
use crate::shader_interface as si;

/// One layer of (L·Ω, Ω) per cube face.
const LAYERS: u32 = 6;
const FORMAT: vk::Format = vk::Format::R32G32B32A32_SFLOAT;

pub struct QuadratureTable {
    // The view goes before its image (fields drop in order).
    storage: ImageView,
    pass: BakePass,
    /// Nearest, clamped: the table is read with texel fetches, and RGBA32F need not filter.
    sampler: Sampler,
    image: Image,
}

impl QuadratureTable {
    /// An unfilled table of the environment level with `size`² faces.
    pub fn new(device: &Arc<Device>, size: u32) -> Result<Self> {
        let image = Image::new(
            device,
            ImageDesc::d2_array(size, size, LAYERS, FORMAT)
                .usage(vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED),
            "quadrature table",
        )?;
        let storage = ImageView::new(device, &image, FORMAT, (0, 1), vk::ImageUsageFlags::STORAGE, "quadrature table")?;
        let pass = BakePass::new(device, shaders::QUADRATURE_TABLE_COMP, &[])?;
        let sampler = Sampler::new(device, SamplerDesc::nearest_clamp(), "quadrature table sampler")?;
        Ok(Self { storage, pass, sampler, image })
    }

    /// A dispatch that reads the table (as a 2D array of the six faces) and writes `destination`.
    pub fn io<'a>(&'a self, destination: &'a ImageView) -> BakeIo<'a> {
        BakeIo { source: BakeSource::Image(&self.image), sampler: &self.sampler, destination }
    }

    /// Records filling the table from `environment` (a cube with mips, readable in compute)
    /// and the barrier that makes it readable by the next compute dispatch. Takes one set from
    /// `pool`.
    pub fn record(
        &self,
        device: &Device,
        cmd: vk::CommandBuffer,
        pool: &DescriptorPool,
        environment: &Image,
        sampler: &Sampler,
    ) -> Result<()> {
        image_barriers(device, cmd, &[ImageBarrier::new(&self.image, Access::UNDEFINED, Access::COMPUTE_WRITE)]);
        let size = self.image.extent().width;
        let groups = [size.div_ceil(si::COMPUTE_TILE), size.div_ceil(si::COMPUTE_TILE), 6];
        let io = BakeIo { source: BakeSource::Image(environment), sampler, destination: &self.storage };
        self.pass.record(cmd, pool, io, BakeConstants::default(), groups)?;
        image_barriers(device, cmd, &[ImageBarrier::new(&self.image, Access::COMPUTE_WRITE, Access::COMPUTE_SAMPLED)]);
        Ok(())
    }
}
