//! Set 0 of the forward pass, one per frame: the frame's constants, lights and instance records
//! (ranges of its ring), the scene's material table and the environment's IBL images.

use std::sync::Arc;

use ash::vk;

use super::Environment;
use crate::gpu::descriptors::{write_descriptors, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::{Buffer, Device, Image, Result};
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

/// The frame set's layout (bindings as in shaders/include/bindings.glsl).
pub(crate) fn layout(device: &Arc<Device>) -> Result<DescriptorSetLayout> {
    let fragment = vk::ShaderStageFlags::FRAGMENT;
    let sampled = vk::DescriptorType::COMBINED_IMAGE_SAMPLER;
    let storage = vk::DescriptorType::STORAGE_BUFFER;
    DescriptorSetLayout::new(
        device,
        &[
            (si::BINDING_FRAME_UNIFORMS, vk::DescriptorType::UNIFORM_BUFFER, vk::ShaderStageFlags::VERTEX | fragment),
            (si::BINDING_LIGHTS, vk::DescriptorType::UNIFORM_BUFFER, fragment),
            (si::BINDING_IRRADIANCE, sampled, fragment),
            (si::BINDING_PREFILTERED, sampled, fragment),
            (si::BINDING_BRDF_LUT, sampled, fragment),
            // The whole table, for the depth pre-pass's alpha test.
            (si::BINDING_MATERIALS, storage, fragment),
            // The drawn material's row (its dynamic offset is bound per draw).
            (
                si::BINDING_MATERIAL_UNIFORMS,
                vk::DescriptorType::UNIFORM_BUFFER_DYNAMIC,
                vk::ShaderStageFlags::VERTEX | fragment,
            ),
            (si::BINDING_SHEEN_PREFILTERED, sampled, fragment),
            (si::BINDING_SHEEN_LUT, sampled, fragment),
            (si::BINDING_SCENE_COLOR, sampled, fragment),
            (si::BINDING_SHADOW_MAPS, sampled, fragment),
            (si::BINDING_SHADOWS, vk::DescriptorType::UNIFORM_BUFFER, fragment),
            (si::BINDING_AMBIENT_OCCLUSION, sampled, fragment),
        ],
        "frame set layout",
    )
}

/// What one frame's set points at; (offset, size) ranges are in `ring`.
pub(crate) struct FrameSetData<'a> {
    pub ring: &'a Buffer,
    pub uniforms: (u64, u64),
    pub lights: (u64, u64),
    pub materials: &'a Buffer,
    pub environment: &'a Environment,
    pub brdf: BrdfVariant,
    pub sheen_lut: &'a Image,
    /// The opaque draws' colour (KHR_materials_transmission), or a 1×1 placeholder.
    pub scene_color: &'a Image,
    pub scene_color_sampler: &'a crate::gpu::sampler::Sampler,
    /// Every shadow-map layer (or a lit placeholder) and each layer's matrix (in `ring`).
    pub shadow_maps: &'a Image,
    pub shadow_sampler: &'a crate::gpu::sampler::Sampler,
    pub shadows: (u64, u64),
    /// The screen-space ambient occlusion (or a placeholder the shaders do not read), sampled
    /// at each pixel.
    pub ambient_occlusion: &'a Image,
    pub ambient_occlusion_sampler: &'a crate::gpu::sampler::Sampler,
}

pub(crate) fn write(device: &Device, set: vk::DescriptorSet, data: &FrameSetData<'_>) {
    let env = data.environment;
    let uniforms =
        |binding, (offset, range)| DescriptorWrite::UniformBuffer { binding, buffer: data.ring, offset, range };
    write_descriptors(
        device,
        set,
        &[
            DescriptorWrite::UniformBuffer {
                binding: si::BINDING_FRAME_UNIFORMS,
                buffer: data.ring,
                offset: data.uniforms.0,
                range: data.uniforms.1,
            },
            uniforms(si::BINDING_LIGHTS, data.lights),
            DescriptorWrite::StorageBuffer {
                binding: si::BINDING_MATERIALS,
                buffer: data.materials,
                offset: 0,
                range: vk::WHOLE_SIZE,
            },
            DescriptorWrite::DynamicUniformBuffer {
                binding: si::BINDING_MATERIAL_UNIFORMS,
                buffer: data.materials,
                offset: 0,
                range: si::MATERIAL_ENTRY_BYTES as u64,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_IRRADIANCE,
                image: &env.irradiance,
                sampler: &env.cube_sampler,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_PREFILTERED,
                image: &env.prefiltered,
                sampler: &env.cube_sampler,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_BRDF_LUT,
                image: env.lut(data.brdf),
                sampler: &env.lut_sampler,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_SHEEN_PREFILTERED,
                image: &env.sheen,
                sampler: &env.cube_sampler,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_SHEEN_LUT,
                image: data.sheen_lut,
                sampler: &env.lut_sampler,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_SCENE_COLOR,
                image: data.scene_color,
                sampler: data.scene_color_sampler,
            },
            DescriptorWrite::SampledImage {
                binding: si::BINDING_SHADOW_MAPS,
                image: data.shadow_maps,
                sampler: data.shadow_sampler,
            },
            uniforms(si::BINDING_SHADOWS, data.shadows),
            DescriptorWrite::SampledImage {
                binding: si::BINDING_AMBIENT_OCCLUSION,
                image: data.ambient_occlusion,
                sampler: data.ambient_occlusion_sampler,
            },
        ],
    );
}
