//! `Sampler` + `SamplerDesc`.

use std::sync::Arc;

use ash::vk;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerDesc {
    pub filter: vk::Filter,
    pub address_mode: vk::SamplerAddressMode,
}

impl SamplerDesc {
    pub fn nearest_clamp() -> Self {
        Self {
            filter: vk::Filter::NEAREST,
            address_mode: vk::SamplerAddressMode::CLAMP_TO_EDGE,
        }
    }
}

pub struct Sampler {
    pub(crate) raw: vk::Sampler,
    device: Arc<Device>,
}

impl Sampler {
    pub fn new(device: &Arc<Device>, desc: SamplerDesc, name: &str) -> Result<Self> {
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(desc.filter)
            .min_filter(desc.filter)
            .mipmap_mode(vk::SamplerMipmapMode::NEAREST)
            .address_mode_u(desc.address_mode)
            .address_mode_v(desc.address_mode)
            .address_mode_w(desc.address_mode)
            .max_lod(vk::LOD_CLAMP_NONE);
        // SAFETY: valid device and create info.
        let raw = unsafe { device.raw.create_sampler(&info, None) }.context("vkCreateSampler")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::Sampler);
        Ok(Self {
            raw,
            device: device.clone(),
        })
    }

    pub fn raw(&self) -> vk::Sampler {
        self.raw
    }
}

impl Drop for Sampler {
    fn drop(&mut self) {
        self.device
            .defer_destroy(ObjectKind::Sampler, Garbage::Sampler(self.raw));
    }
}
