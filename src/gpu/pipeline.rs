//! Pipeline layouts and graphics pipelines (dynamic rendering), built from value descriptors.

use std::sync::Arc;

use ash::vk;

use super::deletion::Garbage;
use super::descriptors::DescriptorSetLayout;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};
use super::shader::{ShaderModule, ShaderSource};

pub struct PipelineLayout {
    pub(crate) raw: vk::PipelineLayout,
    device: Arc<Device>,
}

impl PipelineLayout {
    pub fn new(
        device: &Arc<Device>,
        set_layouts: &[&DescriptorSetLayout],
        push_constant_bytes: u32,
        push_constant_stages: vk::ShaderStageFlags,
        name: &str,
    ) -> Result<Self> {
        let sets: Vec<_> = set_layouts.iter().map(|l| l.raw).collect();
        let ranges = [vk::PushConstantRange::default().stage_flags(push_constant_stages).size(push_constant_bytes)];
        let ranges: &[vk::PushConstantRange] = if push_constant_bytes > 0 { &ranges } else { &[] };
        let info = vk::PipelineLayoutCreateInfo::default().set_layouts(&sets).push_constant_ranges(ranges);
        // SAFETY: valid device; the set layouts are alive.
        let raw = unsafe { device.raw.create_pipeline_layout(&info, None) }.context("vkCreatePipelineLayout")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::PipelineLayout);
        Ok(Self { raw, device: device.clone() })
    }

    pub fn raw(&self) -> vk::PipelineLayout {
        self.raw
    }
}

impl Drop for PipelineLayout {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::PipelineLayout, Garbage::PipelineLayout(self.raw));
    }
}

/// One interleaved vertex buffer at binding 0.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct VertexLayout {
    pub stride: u32,
    /// (location, format, byte offset)
    pub attributes: Vec<(u32, vk::Format, u32)>,
    /// Binding 1, advanced per instance: its stride (0: no such binding) and attributes.
    pub instance_stride: u32,
    pub instance_attributes: Vec<(u32, vk::Format, u32)>,
}

#[derive(Clone, Debug)]
pub struct GraphicsPipelineDesc {
    pub vertex: ShaderSource,
    pub fragment: ShaderSource,
    pub vertex_layout: Option<VertexLayout>,
    pub color_format: vk::Format,
    pub depth_format: Option<vk::Format>,
    pub samples: vk::SampleCountFlags,
    pub cull_mode: vk::CullModeFlags,
    /// Cull mode and front face are set per draw (Vulkan 1.3 dynamic state); `cull_mode` is then
    /// only the initial value.
    pub dynamic_cull: bool,
    /// Premultiplied-alpha "over" blending (ONE, ONE_MINUS_SRC_ALPHA) without depth writes.
    pub blend: bool,
    /// How the depth attachment (`depth_format`) is tested.
    pub depth_test: DepthTest,
    /// (constant_id, value) for both stages (an ID a stage does not declare leaves it as it is).
    pub specialization: Vec<(u32, u32)>,
    /// A pipeline without a colour attachment, and which depth convention it renders.
    pub depth_only: Option<DepthOnly>,
}

/// How a pipeline tests the depth attachment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthTest {
    /// Not tested or written (the skybox, full-screen passes).
    Off,
    /// The nearer fragment wins (GREATER in reverse-Z, LESS for shadow casters) and writes its
    /// depth, unless the pipeline blends.
    Nearest,
    /// Every fragment writes its depth (a full-screen pass writing `gl_FragDepth`).
    Always,
    /// A full-screen pass (its triangle at depth 0) over a read-only reverse-Z depth
    /// attachment: only pixels where a surface was drawn (depth above 0) are shaded. On
    /// llvmpipe a branch does not skip work, but a block of pixels failing the early depth test
    /// is not shaded at all.
    SurfacesOnly,
}

/// What a depth-only pipeline renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthOnly {
    /// A shadow map: conventional depth (LESS, cleared to 1) with a dynamic depth bias.
    ShadowCaster,
    /// The camera's depth before shading (reverse-Z like the forward pass: GREATER, cleared
    /// to 0), no bias.
    Prepass,
    /// A depth image written by a full-screen pass (`DepthTest::Always`), no bias.
    Copy,
}

pub struct Pipeline {
    pub(crate) raw: vk::Pipeline,
    device: Arc<Device>,
}

impl Pipeline {
    pub fn graphics(
        device: &Arc<Device>,
        desc: &GraphicsPipelineDesc,
        layout: &PipelineLayout,
        name: &str,
    ) -> Result<Self> {
        let vertex = ShaderModule::new(device, desc.vertex)?;
        let fragment = ShaderModule::new(device, desc.fragment)?;

        let spec_entries: Vec<_> = desc
            .specialization
            .iter()
            .enumerate()
            .map(|(i, &(id, _))| vk::SpecializationMapEntry { constant_id: id, offset: 4 * i as u32, size: 4 })
            .collect();
        let spec_data: Vec<u8> = desc.specialization.iter().flat_map(|&(_, value)| value.to_ne_bytes()).collect();
        let specialization = vk::SpecializationInfo::default().map_entries(&spec_entries).data(&spec_data);
        let stages = [
            vk::PipelineShaderStageCreateInfo::default()
                .stage(vk::ShaderStageFlags::VERTEX)
                .module(vertex.raw)
                .name(c"main")
                .specialization_info(&specialization),
            vk::PipelineShaderStageCreateInfo::default()
                .stage(vk::ShaderStageFlags::FRAGMENT)
                .module(fragment.raw)
                .name(c"main")
                .specialization_info(&specialization),
        ];

        let (bindings, attributes) = match &desc.vertex_layout {
            Some(layout) => {
                let mut bindings = vec![vk::VertexInputBindingDescription {
                    binding: 0,
                    stride: layout.stride,
                    input_rate: vk::VertexInputRate::VERTEX,
                }];
                if layout.instance_stride > 0 {
                    bindings.push(vk::VertexInputBindingDescription {
                        binding: 1,
                        stride: layout.instance_stride,
                        input_rate: vk::VertexInputRate::INSTANCE,
                    });
                }
                let per_vertex = layout.attributes.iter().map(|&a| (0, a));
                let per_instance = layout.instance_attributes.iter().map(|&a| (1, a));
                let attributes = per_vertex
                    .chain(per_instance)
                    .map(|(binding, (location, format, offset))| vk::VertexInputAttributeDescription {
                        location,
                        binding,
                        format,
                        offset,
                    })
                    .collect();
                (bindings, attributes)
            }
            None => (vec![], vec![]),
        };
        let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
            .vertex_binding_descriptions(&bindings)
            .vertex_attribute_descriptions(&attributes);
        let input_assembly =
            vk::PipelineInputAssemblyStateCreateInfo::default().topology(vk::PrimitiveTopology::TRIANGLE_LIST);
        let viewport = vk::PipelineViewportStateCreateInfo::default().viewport_count(1).scissor_count(1);
        // Counter-clockwise front faces as in glTF; the viewport is flipped (negative height)
        // so that clip-space +Y is up, which keeps CCW meaning the same as in OpenGL.
        let shadow_caster = desc.depth_only == Some(DepthOnly::ShadowCaster);
        let rasterization = vk::PipelineRasterizationStateCreateInfo::default()
            .polygon_mode(vk::PolygonMode::FILL)
            .cull_mode(desc.cull_mode)
            .front_face(vk::FrontFace::COUNTER_CLOCKWISE)
            .depth_bias_enable(shadow_caster)
            .line_width(1.0);
        let multisample = vk::PipelineMultisampleStateCreateInfo::default().rasterization_samples(desc.samples);
        // Reverse-Z: depth cleared to 0, nearer fragments have larger depth.
        let tested = desc.depth_format.is_some() && desc.depth_test != DepthTest::Off;
        let depth = vk::PipelineDepthStencilStateCreateInfo::default()
            .depth_test_enable(tested)
            .depth_write_enable(match desc.depth_test {
                DepthTest::Nearest => tested && !desc.blend,
                DepthTest::Always => tested,
                DepthTest::Off | DepthTest::SurfacesOnly => false,
            })
            .depth_compare_op(match desc.depth_test {
                DepthTest::Always => vk::CompareOp::ALWAYS,
                DepthTest::SurfacesOnly => vk::CompareOp::LESS,
                _ if shadow_caster => vk::CompareOp::LESS,
                _ => vk::CompareOp::GREATER,
            });
        let blend_attachments = [if desc.blend {
            vk::PipelineColorBlendAttachmentState::default()
                .blend_enable(true)
                .src_color_blend_factor(vk::BlendFactor::ONE)
                .dst_color_blend_factor(vk::BlendFactor::ONE_MINUS_SRC_ALPHA)
                .color_blend_op(vk::BlendOp::ADD)
                .src_alpha_blend_factor(vk::BlendFactor::ONE)
                .dst_alpha_blend_factor(vk::BlendFactor::ONE_MINUS_SRC_ALPHA)
                .alpha_blend_op(vk::BlendOp::ADD)
                .color_write_mask(vk::ColorComponentFlags::RGBA)
        } else {
            vk::PipelineColorBlendAttachmentState::default().color_write_mask(vk::ColorComponentFlags::RGBA)
        }];
        let color_count = if desc.depth_only.is_some() { 0 } else { 1 };
        let blend = vk::PipelineColorBlendStateCreateInfo::default().attachments(&blend_attachments[..color_count]);
        let mut dynamic_states = vec![vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR];
        if shadow_caster {
            dynamic_states.push(vk::DynamicState::DEPTH_BIAS);
        }
        if desc.dynamic_cull {
            dynamic_states.extend([vk::DynamicState::CULL_MODE, vk::DynamicState::FRONT_FACE]);
        }
        let dynamic = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dynamic_states);
        let color_formats = [desc.color_format];
        let mut rendering = vk::PipelineRenderingCreateInfo::default()
            .color_attachment_formats(&color_formats[..color_count])
            .depth_attachment_format(desc.depth_format.unwrap_or(vk::Format::UNDEFINED));

        let info = vk::GraphicsPipelineCreateInfo::default()
            .stages(&stages)
            .vertex_input_state(&vertex_input)
            .input_assembly_state(&input_assembly)
            .viewport_state(&viewport)
            .rasterization_state(&rasterization)
            .multisample_state(&multisample)
            .depth_stencil_state(&depth)
            .color_blend_state(&blend)
            .dynamic_state(&dynamic)
            .layout(layout.raw)
            .push_next(&mut rendering);
        // SAFETY: every pointer in `info` refers to locals alive across the call; the shader
        // modules outlive pipeline creation.
        let started = std::time::Instant::now();
        let raw = unsafe { device.raw.create_graphics_pipelines(device.pipeline_cache, &[info], None) }
            .map_err(|(_, result)| result)
            .context("vkCreateGraphicsPipelines")?[0];
        device.record_pipeline_creation(name, started.elapsed());
        device.set_name(raw, name);
        device.count_created(ObjectKind::Pipeline);
        Ok(Self { raw, device: device.clone() })
    }

    pub fn raw(&self) -> vk::Pipeline {
        self.raw
    }
}

impl Pipeline {
    /// A compute pipeline; `specialization`: (constant_id, value) pairs.
    pub fn compute(
        device: &Arc<Device>,
        shader: ShaderSource,
        specialization: &[(u32, u32)],
        layout: &PipelineLayout,
        name: &str,
    ) -> Result<Self> {
        let module = ShaderModule::new(device, shader)?;
        let entries: Vec<_> = specialization
            .iter()
            .enumerate()
            .map(|(i, &(id, _))| vk::SpecializationMapEntry { constant_id: id, offset: 4 * i as u32, size: 4 })
            .collect();
        let data: Vec<u8> = specialization.iter().flat_map(|&(_, v)| v.to_ne_bytes()).collect();
        let spec = vk::SpecializationInfo::default().map_entries(&entries).data(&data);
        let stage = vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::COMPUTE)
            .module(module.raw)
            .name(c"main")
            .specialization_info(&spec);
        let info = vk::ComputePipelineCreateInfo::default().stage(stage).layout(layout.raw);
        // SAFETY: `info` points at locals alive across the call; the module outlives creation.
        let started = std::time::Instant::now();
        let raw = unsafe { device.raw.create_compute_pipelines(device.pipeline_cache, &[info], None) }
            .map_err(|(_, result)| result)
            .context("vkCreateComputePipelines")?[0];
        device.record_pipeline_creation(name, started.elapsed());
        device.set_name(raw, name);
        device.count_created(ObjectKind::Pipeline);
        Ok(Self { raw, device: device.clone() })
    }
}

impl Drop for Pipeline {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::Pipeline, Garbage::Pipeline(self.raw));
    }
}
