//! `GpuScene`: a `scene::Scene` uploaded into vertex/index buffers, textures, a material table
//! and one descriptor set per material.

use std::sync::Arc;

use ash::vk;
use glam::Vec3;

use super::deform::{DeformBuffers, DeformJob};
use super::gpu_types::{GpuInstance, GpuMaterial, Vertex};
use super::mipmaps::MipGenerator;
use super::textures::{Fallback, GpuTextures, SceneImages};
use crate::gpu::descriptors::{write_descriptors, DescriptorPool, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::upload::Uploader;
use crate::gpu::{Buffer, Device, Result};
use crate::scene::{Aabb, AlphaMode, Camera, Light, Material, Mesh, Scene};
use crate::shader_interface as si;

pub(crate) struct GpuMesh {
    pub vertices: Buffer,
    pub indices: Buffer,
    pub index_count: u32,
}

pub(crate) struct Draw {
    pub mesh: usize,
    pub material: usize,
    pub gpu_instance: GpuInstance,
    pub double_sided: bool,
    /// A mirroring transform (negative determinant) reverses the winding.
    pub mirrored: bool,
    pub blend: bool,
    /// World-space centre of the draw's bounds, for back-to-front sorting of blended draws.
    pub center: Vec3,
    /// The mesh's bounds in world space (at rest for deformed draws), for frustum culling.
    pub world_bounds: Aabb,
    /// The `Scene::instances` entry it draws, and its mesh's local bounds (for posing).
    pub instance: usize,
    pub local_bounds: Aabb,
    /// Skinned or morphed: the posed vertex buffer and the current pose's inputs.
    pub deform: Option<DeformBuffers>,
    pub skin: Option<usize>,
    pub weights: Vec<f32>,
    /// Its `InstanceHandle` (index into `GpuScene::handles`).
    pub handle: u32,
}

pub struct GpuScene {
    pub(crate) meshes: Vec<GpuMesh>,
    pub(crate) draws: Vec<Draw>,
    pub(crate) material_sets: Vec<vk::DescriptorSet>,
    /// The scene's own lights (the caller decides whether to use them).
    pub lights: Vec<Light>,
    pub cameras: Vec<Camera>,
    pub bounds: Aabb,
    pub background: Option<Vec3>,
    pub triangle_count: usize,
    /// Problems found while uploading (downscaled textures, skipped instances).
    pub warnings: Vec<String>,
    /// The node hierarchy and animations that pose the draws (`pose`).
    pub rig: crate::scene::animation::Rig,
    pub animations: Vec<crate::scene::animation::Animation>,
    /// Per skin, the current pose's joint matrices.
    joint_matrices: Vec<Vec<glam::Mat4>>,
    /// The pose last applied, and whether the deformed vertex buffers still have to be
    /// brought up to it (the pre-pass then runs once, not every frame).
    posed: Option<Option<(usize, f32)>>,
    deform_pending: std::cell::Cell<bool>,
    /// Live editing (`scene_edit.rs`): per handle id, the draw it names (None once removed);
    /// per material, (double-sided, blended); per mesh, its bounds and whether it deforms.
    pub(crate) handles: Vec<Option<usize>>,
    pub(crate) material_states: Vec<(bool, bool)>,
    pub(crate) mesh_info: Vec<(Aabb, bool)>,
    /// The material table as on the GPU, and whether an edit has to be copied there by the
    /// next frame.
    pub(crate) material_table: Vec<GpuMaterial>,
    pub(crate) materials_dirty: std::cell::Cell<bool>,
    _textures: GpuTextures,
    pub(crate) material_buffer: Buffer,
    _pool: DescriptorPool,
}

impl GpuScene {
    pub(crate) fn upload(
        device: &Arc<Device>,
        scene: &Scene,
        mut images: SceneImages<'_>,
        material_layout: &DescriptorSetLayout,
        mipgen: &dyn Fn() -> Result<Arc<MipGenerator>>,
    ) -> Result<Self> {
        let mut uploader = Uploader::new(device);
        let mut meshes = Vec::with_capacity(scene.meshes.len());
        for (i, mesh) in scene.meshes.iter().enumerate() {
            meshes.push(upload_mesh(&mut uploader, mesh, i)?);
        }
        let mut materials: Vec<Material> = scene.materials.clone();
        if materials.is_empty() {
            materials.push(Material::default());
        }
        let gpu_materials: Vec<GpuMaterial> = materials.iter().map(GpuMaterial::from).collect();
        let material_buffer = uploader.buffer(
            vk::BufferUsageFlags::STORAGE_BUFFER,
            bytemuck::cast_slice(&gpu_materials),
            "material table",
        )?;
        let textures = GpuTextures::upload(device, scene, &mut images, &mut uploader, mipgen)?;
        let mut warnings = textures.warnings.clone();

        let mut draws = Vec::with_capacity(scene.instances.len());
        for (instance_index, instance) in scene.instances.iter().enumerate() {
            let in_range = instance.mesh < meshes.len() && instance.material < materials.len();
            if !in_range || meshes[instance.mesh].index_count == 0 {
                warnings
                    .push(format!("skipped an instance of mesh {} / material {}", instance.mesh, instance.material));
                continue;
            }
            let material = &materials[instance.material];
            draws.push(Draw {
                mesh: instance.mesh,
                material: instance.material,
                gpu_instance: GpuInstance::new(instance.transform, instance.material as u32),
                double_sided: material.double_sided,
                mirrored: instance.transform.determinant() < 0.0,
                blend: material.alpha_mode == AlphaMode::Blend,
                center: scene.meshes[instance.mesh].bounds().transformed(&instance.transform).center(),
                world_bounds: scene.meshes[instance.mesh].bounds().transformed(&instance.transform),
                instance: instance_index,
                local_bounds: scene.meshes[instance.mesh].bounds(),
                deform: None,
                skin: scene.rig.instance_skins.get(instance_index).copied().flatten(),
                weights: Vec::new(),
                handle: draws.len() as u32,
            });
            let mesh = &scene.meshes[instance.mesh];
            if mesh.is_deformable() {
                let name = format!("draw {} (mesh {})", draws.len() - 1, instance.mesh);
                let buffers = DeformBuffers::new(&mut uploader, device, mesh, &name)?;
                draws.last_mut().expect("pushed above").deform = Some(buffers);
            }
        }
        uploader.finish()?;

        let count = materials.len() as u32;
        let pool = DescriptorPool::new(
            device,
            count,
            &[(vk::DescriptorType::STORAGE_BUFFER, count), (vk::DescriptorType::COMBINED_IMAGE_SAMPLER, 5 * count)],
            "material descriptors",
        )?;
        let mut material_sets = Vec::with_capacity(materials.len());
        for (i, m) in materials.iter().enumerate() {
            let set = pool.allocate(material_layout, &format!("material set {i} '{}'", m.name))?;
            let slots = [
                (si::BINDING_BASE_COLOR_TEXTURE, m.base_color_texture, true, Fallback::White),
                (si::BINDING_METALLIC_ROUGHNESS_TEXTURE, m.metallic_roughness_texture, false, Fallback::White),
                (si::BINDING_NORMAL_TEXTURE, m.normal_texture, false, Fallback::FlatNormal),
                (si::BINDING_OCCLUSION_TEXTURE, m.occlusion_texture, false, Fallback::White),
                (si::BINDING_EMISSIVE_TEXTURE, m.emissive_texture, true, Fallback::White),
            ];
            let mut writes = vec![DescriptorWrite::StorageBuffer {
                binding: si::BINDING_MATERIALS,
                buffer: &material_buffer,
                offset: 0,
                range: vk::WHOLE_SIZE,
            }];
            for (binding, slot, srgb, fallback) in slots {
                let (image, sampler) = textures.resolve(scene, slot, srgb, fallback);
                writes.push(DescriptorWrite::SampledImage { binding, image, sampler });
            }
            write_descriptors(device, set, &writes);
            material_sets.push(set);
        }
        let handles = (0..draws.len()).map(Some).collect();
        let material_states = materials.iter().map(|m| (m.double_sided, m.alpha_mode == AlphaMode::Blend)).collect();
        let mesh_info = scene.meshes.iter().map(|m| (m.bounds(), m.is_deformable())).collect();
        let mut gpu_scene = Self {
            handles,
            material_states,
            mesh_info,
            material_table: gpu_materials,
            materials_dirty: std::cell::Cell::new(false),
            meshes,
            draws,
            material_sets,
            lights: scene.lights.clone(),
            cameras: scene.cameras.clone(),
            bounds: scene.bounds(),
            background: scene.background,
            triangle_count: scene.triangle_count(),
            warnings,
            rig: scene.rig.clone(),
            animations: scene.animations.clone(),
            joint_matrices: Vec::new(),
            posed: None,
            deform_pending: std::cell::Cell::new(true),
            _textures: textures,
            material_buffer,
            _pool: pool,
        };
        gpu_scene.pose(None);
        Ok(gpu_scene)
    }
}

impl GpuScene {
    /// Poses the draws: animation `index` at `time` seconds, or the rest pose with `None`.
    /// Only CPU-side draw constants change (they are pushed per draw), so this is cheap.
    pub fn pose(&mut self, animation: Option<(usize, f32)>) {
        if self.rig.instance_nodes.is_empty() || self.posed == Some(animation) {
            return; // built in code (no hierarchy), or already in this pose
        }
        self.posed = Some(animation);
        self.deform_pending.set(true);
        let animation = animation.and_then(|(i, t)| self.animations.get(i).map(|a| (a, t)));
        let pose = self.rig.pose(animation);
        for draw in &mut self.draws {
            let Some(transform) = pose.transforms.get(draw.instance) else { continue };
            draw.gpu_instance = GpuInstance::new(*transform, draw.gpu_instance.material_index);
            draw.mirrored = transform.determinant() < 0.0;
            draw.world_bounds = draw.local_bounds.transformed(transform);
            draw.center = draw.world_bounds.center();
            if let Some(deform) = &draw.deform {
                let mut weights = pose.weights.get(draw.instance).cloned().unwrap_or_default();
                weights.resize(deform.target_count as usize, 0.0);
                draw.weights = weights;
            }
        }
        self.joint_matrices = pose.joint_matrices;
    }

    /// This frame's deformation work: one job per skinned or morphed draw, or none when the
    /// posed vertex buffers already hold the current pose. Taking the jobs marks them done.
    pub(crate) fn take_deform_jobs(&self) -> Vec<DeformJob<'_>> {
        if !self.deform_pending.replace(false) {
            return Vec::new();
        }
        self.draws
            .iter()
            .filter_map(|draw| {
                let buffers = draw.deform.as_ref()?;
                Some(DeformJob {
                    rest: &self.meshes[draw.mesh].vertices,
                    buffers,
                    joints: draw.skin.and_then(|s| self.joint_matrices.get(s)).map(Vec::as_slice),
                    weights: &draw.weights,
                })
            })
            .collect()
    }

    /// The `Scene::instances` index of every deformed draw, in draw order.
    pub fn deformed_instances(&self) -> Vec<usize> {
        self.draws.iter().filter(|d| d.deform.is_some()).map(|d| d.instance).collect()
    }

    /// Reads back the posed vertex positions of the `k`-th deformed draw (what the last
    /// rendered frame rasterized). For tests; waits for the GPU.
    pub fn read_back_deformed_positions(&self, device: &Arc<Device>, k: usize) -> Result<Vec<Vec3>> {
        let Some(deform) = self.draws.iter().filter_map(|d| d.deform.as_ref()).nth(k) else {
            return Ok(Vec::new());
        };
        let bytes = crate::gpu::upload::read_back_buffer(device, &deform.output)?;
        let floats: &[f32] = bytemuck::cast_slice(&bytes);
        Ok(floats.chunks_exact(si::VERTEX_FLOATS as usize).map(|v| Vec3::new(v[0], v[1], v[2])).collect())
    }
}

fn upload_mesh(uploader: &mut Uploader, mesh: &Mesh, index: usize) -> Result<GpuMesh> {
    let vertices: Vec<Vertex> = (0..mesh.positions.len())
        .map(|i| Vertex {
            position: mesh.positions[i].to_array(),
            normal: mesh.normals.get(i).copied().unwrap_or(Vec3::Z).to_array(),
            tangent: mesh.tangents.get(i).copied().unwrap_or(glam::Vec4::ZERO).to_array(),
            uv0: mesh.uv0.get(i).copied().unwrap_or_default().to_array(),
            uv1: mesh.uv1.get(i).copied().unwrap_or_default().to_array(),
            color: mesh.colors.get(i).copied().unwrap_or(glam::Vec4::ONE).to_array(),
        })
        .collect();
    let vertex_buffer = uploader.buffer(
        // STORAGE: the deformation pre-pass reads skinned and morphed meshes' rest vertices.
        vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER,
        bytemuck::cast_slice(&vertices),
        &format!("mesh {index} vertices"),
    )?;
    let index_buffer = uploader.buffer(
        vk::BufferUsageFlags::INDEX_BUFFER,
        bytemuck::cast_slice(&mesh.indices),
        &format!("mesh {index} indices"),
    )?;
    Ok(GpuMesh { vertices: vertex_buffer, indices: index_buffer, index_count: mesh.indices.len() as u32 })
}
