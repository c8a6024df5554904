//! The forward pass's pipeline variants: what selects one (`PipelineKey`, turned into
//! specialization constants) and their creation, several at a time. On llvmpipe each forward
//! variant compiles through LLVM in ~80–100 ms, and a scene with several materials needs
//! several, so they are created on all cores instead of one after another.

use std::sync::Arc;

use ash::vk;

use crate::gpu::pipeline::{DepthTest, GraphicsPipelineDesc, Pipeline, PipelineLayout, VertexLayout};
use crate::gpu::{Device, Result};
use crate::render::frame_targets::{DEPTH_FORMAT, HDR_FORMAT};
use crate::render::gpu_types::{instance_attributes, GpuInstance, Vertex};
use crate::render::material_variant::MaterialVariant;
use crate::render::shaders;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

/// What selects a forward-pass pipeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct PipelineKey {
    pub samples: vk::SampleCountFlags,
    pub brdf: BrdfVariant,
    pub blend: bool,
    pub skybox: bool,
    /// The contact-shadow ground (a full-screen pass), not a scene pipeline.
    pub ground: bool,
    pub ibl: bool,
    pub shadows: bool,
    pub ssao: bool,
    /// The material's part (default for the skybox and ground).
    pub material: MaterialVariant,
    /// alphaMode MASK: the variant with the alpha test's `discard`.
    pub alpha_test: bool,
    /// The light kinds it loops over (`SPEC_LIGHT_KINDS`).
    pub light_kinds: u32,
    /// Whether it contains the debug views' switch (`SPEC_DEBUG_VIEWS`).
    pub debug_views: bool,
}

fn vertex_layout() -> VertexLayout {
    use std::mem::offset_of;
    let f = vk::Format::R32G32B32_SFLOAT;
    VertexLayout {
        stride: std::mem::size_of::<Vertex>() as u32,
        attributes: vec![
            (si::LOCATION_POSITION, f, offset_of!(Vertex, position) as u32),
            (si::LOCATION_NORMAL, f, offset_of!(Vertex, normal) as u32),
            (si::LOCATION_TANGENT, vk::Format::R32G32B32A32_SFLOAT, offset_of!(Vertex, tangent) as u32),
            (si::LOCATION_UV0, vk::Format::R32G32_SFLOAT, offset_of!(Vertex, uv0) as u32),
            (si::LOCATION_UV1, vk::Format::R32G32_SFLOAT, offset_of!(Vertex, uv1) as u32),
            (si::LOCATION_COLOR, vk::Format::R32G32B32A32_SFLOAT, offset_of!(Vertex, color) as u32),
        ],
        instance_stride: std::mem::size_of::<GpuInstance>() as u32,
        instance_attributes: instance_attributes(),
    }
}

/// Creates the pipeline of `key`.
fn create(device: &Arc<Device>, layout: &PipelineLayout, key: PipelineKey) -> Result<Pipeline> {
    let (vertex, fragment, vertices) = if key.ground {
        (shaders::SKYBOX_VERT, shaders::GROUND_FRAG, None)
    } else if key.skybox {
        (shaders::SKYBOX_VERT, shaders::SKYBOX_FRAG, None)
    } else {
        (shaders::PBR_FORWARD_VERT, shaders::PBR_FORWARD_FRAG, Some(vertex_layout()))
    };
    let desc = GraphicsPipelineDesc {
        vertex,
        fragment,
        vertex_layout: vertices,
        color_format: HDR_FORMAT,
        depth_format: Some(DEPTH_FORMAT),
        samples: key.samples,
        cull_mode: if key.skybox || key.ground { vk::CullModeFlags::NONE } else { vk::CullModeFlags::BACK },
        dynamic_cull: !key.skybox && !key.ground,
        blend: key.blend || key.ground,
        depth_test: if key.skybox { DepthTest::Off } else { DepthTest::Nearest },
        specialization: vec![
            (si::SPEC_BRDF_VARIANT, key.brdf.shader_id()),
            (si::SPEC_IBL, key.ibl as u32),
            (si::SPEC_SHADOWS, key.shadows as u32),
            (si::SPEC_SSAO, key.ssao as u32),
            (si::SPEC_MATERIAL_FEATURES, key.material.features),
            (si::SPEC_TEXTURED_SLOTS, key.material.textured),
            (si::SPEC_ALPHA_TEST, key.alpha_test as u32),
            (si::SPEC_PLAIN_UV_SLOTS, key.material.plain_uv),
            (si::SPEC_UV_CHANNEL_A_SLOTS, key.material.uv_channels[0]),
            (si::SPEC_UV_CHANNEL_B_SLOTS, key.material.uv_channels[1]),
            (si::SPEC_OCCLUSION_IN_METALLIC_ROUGHNESS, key.material.occlusion_in_metallic_roughness as u32),
            (si::SPEC_LIGHT_KINDS, key.light_kinds),
            (si::SPEC_DEBUG_VIEWS, key.debug_views as u32),
        ],
        depth_only: None,
    };
    let name = format!(
        "pbr_forward {:?} x{}{}{} features {:#x} textures {:#x}{} plain uv {:#x} uv channels {:#x} {:#x} lights {:#x}{}",
        key.brdf,
        key.samples.as_raw(),
        if key.blend { " blend" } else { "" },
        if key.alpha_test { " mask" } else { "" },
        key.material.features,
        key.material.textured,
        if key.material.occlusion_in_metallic_roughness { " (orm)" } else { "" },
        key.material.plain_uv,
        key.material.uv_channels[0],
        key.material.uv_channels[1],
        key.light_kinds,
        if key.debug_views { " debug views" } else { "" }
    );
    Pipeline::graphics(device, &desc, layout, &name)
}

/// Creates the pipelines of `keys`, in order, on up to as many threads as the CPU has cores
/// (driver compilers run independently; the device's pipeline cache is internally synchronised).
pub(super) fn create_all(device: &Arc<Device>, layout: &PipelineLayout, keys: &[PipelineKey]) -> Result<Vec<Pipeline>> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(keys.len());
    if threads <= 1 {
        return keys.iter().map(|&key| create(device, layout, key)).collect();
    }
    let chunk = keys.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let workers: Vec<_> = keys
            .chunks(chunk)
            .map(|part| scope.spawn(move || part.iter().map(|&key| create(device, layout, key)).collect::<Vec<_>>()))
            .collect();
        let mut created = Vec::with_capacity(keys.len());
        for worker in workers {
            created.extend(worker.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)));
        }
        created.into_iter().collect()
    })
}
