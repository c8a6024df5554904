//! SPIR-V → VkShaderModule, alive only while pipelines are built from it.

use ash::vk;

use super::device::Device;
use super::error::{Error, Result, VkContext};

/// Embedded SPIR-V with the name used in errors and debug labels.
#[derive(Clone, Copy, Debug)]
pub struct ShaderSource {
    pub name: &'static str,
    pub spirv: &'static [u8],
}

pub(crate) struct ShaderModule<'a> {
    pub(crate) raw: vk::ShaderModule,
    device: &'a Device,
}

impl<'a> ShaderModule<'a> {
    pub(crate) fn new(device: &'a Device, source: ShaderSource) -> Result<Self> {
        let words = ash::util::read_spv(&mut std::io::Cursor::new(source.spirv))
            .map_err(|_| Error::InvalidShader(source.name))?;
        let info = vk::ShaderModuleCreateInfo::default().code(&words);
        // SAFETY: valid device; `words` is SPIR-V produced by build.rs.
        let raw = unsafe { device.raw.create_shader_module(&info, None) }.context("vkCreateShaderModule")?;
        device.set_name(raw, source.name);
        Ok(Self { raw, device })
    }
}

impl Drop for ShaderModule<'_> {
    fn drop(&mut self) {
        // SAFETY: modules may be destroyed as soon as the pipelines using them are created;
        // no GPU work ever references a module.
        unsafe { self.device.raw.destroy_shader_module(self.raw, None) };
    }
}
