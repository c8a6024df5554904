//! `Sampler` + `SamplerDesc`.

use std::sync::Arc;

use ash::vk;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerDesc {
    pub mag_filter: vk::Filter,
    pub min_filter: vk::Filter,
    /// `None`: sample only the base level.
    pub mipmap_mode: Option<vk::SamplerMipmapMode>,
    pub address_u: vk::SamplerAddressMode,
    pub address_v: vk::SamplerAddressMode,
    /// Maximum anisotropy (whole samples); 0 or 1 disables anisotropic filtering.
    pub max_anisotropy: u32,
    /// A depth-comparison sampler (`sampler*Shadow` in GLSL) with this operator.
    pub compare: Option<vk::CompareOp>,
}

impl SamplerDesc {
    pub fn nearest_clamp() -> Self {
        Self {
            mag_filter: vk::Filter::NEAREST,
            min_filter: vk::Filter::NEAREST,
            mipmap_mode: None,
            address_u: vk::SamplerAddressMode::CLAMP_TO_EDGE,
            address_v: vk::SamplerAddressMode::CLAMP_TO_EDGE,
            max_anisotropy: 0,
            compare: None,
        }
    }

    /// Bilinear within the base level, clamped.
    pub fn linear_clamp() -> Self {
        Self { mag_filter: vk::Filter::LINEAR, min_filter: vk::Filter::LINEAR, ..Self::nearest_clamp() }
    }

    /// Bilinear within the mip level nearest the LOD, clamped.
    pub fn nearest_level_clamp() -> Self {
        Self { mipmap_mode: Some(vk::SamplerMipmapMode::NEAREST), ..Self::linear_clamp() }
    }

    /// Trilinear across mip levels, clamped.
    pub fn trilinear_clamp() -> Self {
        Self { mipmap_mode: Some(vk::SamplerMipmapMode::LINEAR), ..Self::linear_clamp() }
    }
}

pub struct Sampler {
    pub(crate) raw: vk::Sampler,
    device: Arc<Device>,
}

impl Sampler {
    pub fn new(device: &Arc<Device>, desc: SamplerDesc, name: &str) -> Result<Self> {
        let anisotropy = desc.max_anisotropy > 1 && desc.mipmap_mode.is_some();
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(desc.mag_filter)
            .min_filter(desc.min_filter)
            .mipmap_mode(desc.mipmap_mode.unwrap_or(vk::SamplerMipmapMode::NEAREST))
            .address_mode_u(desc.address_u)
            .address_mode_v(desc.address_v)
            .address_mode_w(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .compare_enable(desc.compare.is_some())
            .compare_op(desc.compare.unwrap_or(vk::CompareOp::ALWAYS))
            .anisotropy_enable(anisotropy)
            .max_anisotropy(if anisotropy { desc.max_anisotropy as f32 } else { 1.0 })
            // Without mipmapping the sampler stays on level 0 (glTF NEAREST / LINEAR min filters).
            .max_lod(if desc.mipmap_mode.is_some() { vk::LOD_CLAMP_NONE } else { 0.0 });
        // SAFETY: valid device and create info.
        let raw = unsafe { device.raw.create_sampler(&info, None) }.context("vkCreateSampler")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::Sampler);
        Ok(Self { raw, device: device.clone() })
    }

    pub fn raw(&self) -> vk::Sampler {
        self.raw
    }
}

impl Drop for Sampler {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::Sampler, Garbage::Sampler(self.raw));
    }
}
