//! Shadow maps for the punctual lights: which lights get which layers of one D32 2D-array image
//! (`plan`), and the depth-only pass that renders every caster into them (`ShadowPass`). The
//! pass runs only when what the maps show changed (a light, the camera for cascades, a caster's
//! transform, material or pose); otherwise the last maps are sampled again.

pub(crate) mod views;

use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

use ash::vk;

use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::{write_descriptors, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::image::ImageView;
use crate::gpu::pipeline::{DepthOnly, DepthTest, GraphicsPipelineDesc, Pipeline, PipelineLayout, VertexLayout};
use crate::gpu::{Device, FrameSlot, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::gpu_scene::GpuScene;
use crate::render::gpu_types::{GpuInstance, GpuShadow};
use crate::render::shaders;
use crate::scene::bounds::Aabb;
use crate::scene::{Camera, Light, LightKind};
use crate::shader_interface as si;
use views::ShadowView;

pub(crate) const SHADOW_FORMAT: vk::Format = vk::Format::D32_SFLOAT;
/// Slope-scaled and constant depth bias of the casters (Vulkan depth-bias units).
const SLOPE_BIAS: f32 = 1.5;
const CONSTANT_BIAS: f32 = 1.0;
/// Fraction of a cascade blended into the next at its far end.
pub(crate) const CASCADE_BLEND: f32 = 0.1;

/// Which layers each light of a frame shadows with, and what each layer sees.
#[derive(Clone, Debug, Default)]
pub(crate) struct ShadowPlan {
    pub views: Vec<ShadowView>,
    /// Per light (in the frame's order): its first layer, or SHADOW_NONE.
    pub first_layer: Vec<u32>,
    /// View depth of each directional cascade's far end (the frame's last directional light's).
    pub splits: [f32; 4],
    pub cascades: u32,
    /// The contact-shadow ground: its plane (height, centre x, z, half extent) and the layer
    /// that sees the scene straight down onto it.
    pub ground: Option<([f32; 4], u32)>,
}

impl ShadowPlan {
    /// Layers for every light that casts (all of `lights` when `shadows`), in order, while
    /// MAX_SHADOW_LAYERS lasts, and with `ground` one for the contact shadow.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        lights: &[Light],
        shadows: bool,
        camera: &Camera,
        aspect: f32,
        scene: &Aabb,
        size: u32,
        ground: bool,
    ) -> Self {
        let mut plan = ShadowPlan::default();
        if scene.is_empty() {
            plan.first_layer = vec![si::SHADOW_NONE; lights.len()];
            return plan;
        }
        if ground {
            let (plane, view) = views::ground_view(scene, size);
            plan.ground = Some((plane, 0));
            plan.views.push(view);
        }
        for light in lights {
            if !shadows || !light.casts_shadows {
                plan.first_layer.push(si::SHADOW_NONE);
                continue;
            }
            let views: Vec<ShadowView> = match light.kind {
                LightKind::Directional => {
                    let (views, splits) = views::directional_cascades(light.direction, camera, aspect, scene, size);
                    plan.splits.copy_from_slice(&splits);
                    plan.cascades = si::SHADOW_CASCADES;
                    views
                }
                LightKind::Spot { .. } => vec![views::spot_view(light, scene, size)],
                LightKind::Point => views::point_views(light, scene, size).to_vec(),
            };
            if plan.views.len() + views.len() > si::MAX_SHADOW_LAYERS as usize {
                plan.first_layer.push(si::SHADOW_NONE);
                continue;
            }
            plan.first_layer.push(plan.views.len() as u32);
            plan.views.extend(views);
        }
        plan
    }

    /// The layers' GPU records (one zeroed record when there are none).
    pub fn records(&self) -> Vec<GpuShadow> {
        if self.views.is_empty() {
            return vec![GpuShadow { view_proj: [[0.0; 4]; 4], params: [0.0; 4] }];
        }
        self.views
            .iter()
            .map(|v| GpuShadow {
                view_proj: v.view_proj.to_cols_array_2d(),
                params: [v.texel, if v.perspective { 1.0 } else { 0.0 }, 0.0, 0.0],
            })
            .collect()
    }
}

/// The shadow-map image and a depth-attachment view of each of its layers.
pub(crate) struct ShadowMaps {
    image: Image,
    layers: Vec<ImageView>,
    size: u32,
}

pub(crate) struct ShadowPass {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    /// By alpha test.
    pipelines: HashMap<bool, Pipeline>,
    maps: Option<ShadowMaps>,
    /// Bound when a frame has no shadow maps: one layer at depth 1 (lit).
    placeholder: Image,
    pub sampler: Sampler,
    /// What the maps last rendered show.
    rendered: Option<u64>,
    device: Arc<Device>,
}

/// The vertex attributes depth-only passes read (position, and the alpha test's inputs).
pub(crate) fn vertex_layout() -> VertexLayout {
    use crate::render::gpu_types::Vertex;
    use std::mem::offset_of;
    VertexLayout {
        stride: std::mem::size_of::<Vertex>() as u32,
        attributes: vec![
            (si::LOCATION_POSITION, vk::Format::R32G32B32_SFLOAT, offset_of!(Vertex, position) as u32),
            (si::LOCATION_UV0, vk::Format::R32G32_SFLOAT, offset_of!(Vertex, uv0) as u32),
            (si::LOCATION_UV1, vk::Format::R32G32_SFLOAT, offset_of!(Vertex, uv1) as u32),
            (si::LOCATION_COLOR, vk::Format::R32G32B32A32_SFLOAT, offset_of!(Vertex, color) as u32),
        ],
        instance_stride: std::mem::size_of::<crate::render::gpu_types::GpuInstance>() as u32,
        instance_attributes: crate::render::gpu_types::instance_attributes(),
    }
}

impl ShadowPass {
    pub fn new(device: &Arc<Device>, material_layout: &DescriptorSetLayout) -> Result<Self> {
        let storage = vk::DescriptorType::STORAGE_BUFFER;
        let set_layout = DescriptorSetLayout::new(
            device,
            &[(si::BINDING_MATERIALS, storage, vk::ShaderStageFlags::FRAGMENT)],
            "shadow set layout",
        )?;
        let layout = PipelineLayout::new(
            device,
            &[&set_layout, material_layout],
            64,
            vk::ShaderStageFlags::VERTEX,
            "shadow layout",
        )?;
        let placeholder = Image::new(
            device,
            ImageDesc::d2_array(1, 1, 1, SHADOW_FORMAT)
                .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
            "no shadow map",
        )?;
        crate::gpu::upload::clear_depth(device, &placeholder, 1.0, Access::FRAGMENT_SAMPLED)?;
        let sampler = Sampler::new(
            device,
            SamplerDesc { compare: Some(vk::CompareOp::LESS_OR_EQUAL), ..SamplerDesc::linear_clamp() },
            "shadow sampler",
        )?;
        Ok(Self {
            set_layout,
            layout,
            pipelines: HashMap::new(),
            maps: None,
            placeholder,
            sampler,
            rendered: None,
            device: device.clone(),
        })
    }

    /// The shadow-map image, once a frame has needed one.
    pub fn maps_image(&self) -> Option<&Image> {
        self.maps.as_ref().map(|m| &m.image)
    }

    /// Forgets what the maps show, so that the next frame renders them.
    pub fn invalidate(&mut self) {
        self.rendered = None;
    }

    /// The image frames sample: the maps, or the lit placeholder.
    pub fn image(&self, in_use: bool) -> &Image {
        match (&self.maps, in_use) {
            (Some(maps), true) => &maps.image,
            _ => &self.placeholder,
        }
    }

    fn pipeline(&mut self, alpha_test: bool) -> Result<vk::Pipeline> {
        if let Some(p) = self.pipelines.get(&alpha_test) {
            return Ok(p.raw());
        }
        let desc = GraphicsPipelineDesc {
            vertex: shaders::SHADOW_VERT,
            fragment: shaders::SHADOW_FRAG,
            vertex_layout: Some(vertex_layout()),
            color_format: vk::Format::UNDEFINED,
            depth_format: Some(SHADOW_FORMAT),
            samples: vk::SampleCountFlags::TYPE_1,
            // Both faces cast: single-sided and open meshes still block the light.
            cull_mode: vk::CullModeFlags::NONE,
            dynamic_cull: false,
            blend: false,
            depth_test: DepthTest::Nearest,
            specialization: vec![(si::SPEC_SHADOW_ALPHA_TEST, alpha_test as u32)],
            depth_only: Some(DepthOnly::ShadowCaster),
        };
        let name = if alpha_test { "shadow caster (alpha test)" } else { "shadow caster" };
        let pipeline = Pipeline::graphics(&self.device, &desc, &self.layout, name)?;
        let raw = pipeline.raw();
        self.pipelines.insert(alpha_test, pipeline);
        Ok(raw)
    }

    /// Makes the maps the plan needs exist before the frame's sets point at them (re-created
    /// when too small or resized; the old image goes to `retire` for the frames still reading it).
    pub fn prepare(&mut self, plan: &ShadowPlan, size: u32, retire: &mut Vec<ShadowMaps>) -> Result<()> {
        if plan.views.is_empty() {
            return Ok(());
        }
        self.ensure_maps(plan.views.len() as u32, size, retire)
    }

    fn ensure_maps(&mut self, layers: u32, size: u32, retire: &mut Vec<ShadowMaps>) -> Result<()> {
        if self.maps.as_ref().is_some_and(|m| m.size == size && m.layers.len() as u32 >= layers) {
            return Ok(());
        }
        let count = layers.clamp(1, si::MAX_SHADOW_LAYERS);
        let desc = ImageDesc::d2_array(size, size, count, SHADOW_FORMAT).usage(
            vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT
                | vk::ImageUsageFlags::SAMPLED
                | vk::ImageUsageFlags::TRANSFER_SRC,
        );
        let image = Image::new(&self.device, desc, "shadow maps")?;
        let views = (0..count)
            .map(|i| ImageView::layer(&self.device, &image, i, &format!("shadow map layer {i}")))
            .collect::<Result<Vec<_>>>()?;
        // The old image and its views may still be read by frames in flight (also frames the
        // caller recorded and submitted): kept until this slot comes round again.
        if let Some(old) = self.maps.replace(ShadowMaps { image, layers: views, size }) {
            retire.push(old);
        }
        self.rendered = None;
        Ok(())
    }

    /// Renders the plan's layers (into the maps `prepare` made) unless they already show them
    /// (`key` unchanged); returns whether it rendered. Leaves the maps sampled by fragment shaders.
    pub fn record(
        &mut self,
        cmd: vk::CommandBuffer,
        slot: &mut FrameSlot,
        scene: &GpuScene,
        plan: &ShadowPlan,
        size: u32,
        key: u64,
    ) -> Result<bool> {
        if plan.views.is_empty() || self.maps.as_ref().is_none_or(|m| m.size != size) {
            return Ok(false);
        }
        if self.rendered == Some(key) {
            return Ok(false);
        }
        // Every draw casts except transmissive ones (light passes through them).
        let casters: Vec<usize> = (0..scene.draws.len()).filter(|&i| !scene.draws[i].transmissive()).collect();
        let record_size = std::mem::size_of::<GpuInstance>();
        let (offset, _, destination) = slot.ring.reserve(casters.len().max(1) * record_size)?;
        for (chunk, &i) in destination.chunks_exact_mut(record_size).zip(&casters) {
            let draw = &scene.draws[i];
            chunk.copy_from_slice(bytemuck::bytes_of(&GpuInstance::new(draw.transform, draw.material as u32)));
        }
        let set = slot.descriptors.allocate(&self.set_layout, "shadow set")?;
        write_descriptors(
            &self.device,
            set,
            &[DescriptorWrite::StorageBuffer {
                binding: si::BINDING_MATERIALS,
                buffer: scene.material_table.buffer(),
                offset: 0,
                range: vk::WHOLE_SIZE,
            }],
        );
        let opaque = self.pipeline(false)?;
        let alpha_tested = self.pipeline(true)?;
        let maps = self.maps.as_ref().expect("ensured above");
        let device = &self.device;
        image_barriers(device, cmd, &[ImageBarrier::new(&maps.image, Access::UNDEFINED, Access::DEPTH_ATTACHMENT)]);
        let extent = vk::Extent2D { width: size, height: size };
        let area = vk::Rect2D { offset: vk::Offset2D::default(), extent };
        for (layer, view) in plan.views.iter().enumerate() {
            let depth = vk::RenderingAttachmentInfo::default()
                .image_view(maps.layers[layer].raw())
                .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
                .load_op(vk::AttachmentLoadOp::CLEAR)
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(vk::ClearValue { depth_stencil: vk::ClearDepthStencilValue { depth: 1.0, stencil: 0 } });
            let rendering = vk::RenderingInfo::default().render_area(area).layer_count(1).depth_attachment(&depth);
            let viewport = vk::Viewport {
                x: 0.0,
                y: 0.0,
                width: size as f32,
                height: size as f32,
                min_depth: 0.0,
                max_depth: 1.0,
            };
            // SAFETY: cmd is recording; the maps, the ring, the scene's buffers and sets live
            // until the frame completes.
            unsafe {
                device.raw.cmd_begin_rendering(cmd, &rendering);
                device.raw.cmd_set_viewport(cmd, 0, &[viewport]);
                device.raw.cmd_set_scissor(cmd, 0, &[area]);
                // The casters' instance records, read per instance (`record` is the first).
                device.raw.cmd_bind_vertex_buffers(cmd, 1, &[slot.ring.buffer.raw()], &[offset]);
                let mut bound = vk::Pipeline::null();
                let (mut bound_material, mut bound_vertices) = (usize::MAX, vk::Buffer::null());
                for (record, &i) in casters.iter().enumerate() {
                    let draw = &scene.draws[i];
                    let pipeline = if draw.blend || draw.alpha_masked { alpha_tested } else { opaque };
                    if pipeline != bound {
                        device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline);
                        device.raw.cmd_bind_descriptor_sets(
                            cmd,
                            vk::PipelineBindPoint::GRAPHICS,
                            self.layout.raw(),
                            0,
                            &[set],
                            &[],
                        );
                        device.raw.cmd_set_depth_bias(cmd, CONSTANT_BIAS, 0.0, SLOPE_BIAS);
                        device.raw.cmd_push_constants(
                            cmd,
                            self.layout.raw(),
                            vk::ShaderStageFlags::VERTEX,
                            0,
                            bytemuck::bytes_of(&view.view_proj.to_cols_array()),
                        );
                        bound = pipeline;
                        bound_material = usize::MAX;
                    }
                    if draw.material != bound_material {
                        device.raw.cmd_bind_descriptor_sets(
                            cmd,
                            vk::PipelineBindPoint::GRAPHICS,
                            self.layout.raw(),
                            si::SET_MATERIAL,
                            &[scene.material_set(draw.material)],
                            &[],
                        );
                        bound_material = draw.material;
                    }
                    let mesh = scene.mesh(draw.mesh).expect("a drawn mesh is not removed");
                    let vertices = draw.deform.as_ref().map_or(mesh.vertices.raw(), |d| d.output.raw());
                    if vertices != bound_vertices {
                        device.raw.cmd_bind_vertex_buffers(cmd, 0, &[vertices], &[0]);
                        device.raw.cmd_bind_index_buffer(cmd, mesh.indices.raw(), 0, vk::IndexType::UINT32);
                        bound_vertices = vertices;
                    }
                    device.raw.cmd_draw_indexed(cmd, mesh.index_count, 1, 0, 0, record as u32);
                }
                device.raw.cmd_end_rendering(cmd);
            }
        }
        image_barriers(
            device,
            cmd,
            &[ImageBarrier::new(&maps.image, Access::DEPTH_ATTACHMENT, Access::FRAGMENT_SAMPLED)],
        );
        self.rendered = Some(key);
        Ok(true)
    }
}

/// What a view of the scene shows, as one number: which scene, its matrices (the shadow
/// layers', or the camera's), the target size and every draw's mesh, material and transform (a
/// pose or a material edit counts through `dirty`).
pub(crate) fn content_key(
    matrices: impl Iterator<Item = glam::Mat4>,
    size: u32,
    scene: &GpuScene,
    dirty: bool,
    frame: u64,
) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (scene.id, size).hash(&mut h);
    for m in matrices {
        for x in m.to_cols_array() {
            x.to_bits().hash(&mut h);
        }
    }
    for d in &scene.draws {
        (d.mesh, d.material, d.variant.features, d.alpha_masked).hash(&mut h);
        for x in d.transform.to_cols_array() {
            x.to_bits().hash(&mut h);
        }
    }
    if dirty {
        // Changed this frame in a way the draws do not show (pose, material rows).
        frame.hash(&mut h);
    }
    h.finish()
}
