//! `GpuScene`: a `scene::Scene` uploaded into vertex/index buffers and a material table.

use std::sync::Arc;

use ash::vk;

use super::gpu_types::{DrawConstants, GpuMaterial, Vertex};
use crate::gpu::descriptors::{
    write_descriptors, DescriptorPool, DescriptorSetLayout, DescriptorWrite,
};
use crate::gpu::upload::Uploader;
use crate::gpu::{Buffer, Device, Result};
use crate::scene::{Aabb, Light, Material, Mesh, Scene};
use crate::shader_interface as si;

pub(crate) struct GpuMesh {
    pub vertices: Buffer,
    pub indices: Buffer,
    pub index_count: u32,
}

pub(crate) struct Draw {
    pub mesh: usize,
    pub constants: DrawConstants,
}

pub struct GpuScene {
    pub(crate) meshes: Vec<GpuMesh>,
    pub(crate) draws: Vec<Draw>,
    pub(crate) material_set: vk::DescriptorSet,
    /// The scene's own lights (the caller decides whether to use them).
    pub lights: Vec<Light>,
    pub bounds: Aabb,
    pub background: Option<glam::Vec3>,
    pub triangle_count: usize,
    _materials: Buffer,
    _pool: DescriptorPool,
}

impl GpuScene {
    pub(crate) fn upload(
        device: &Arc<Device>,
        scene: &Scene,
        material_layout: &DescriptorSetLayout,
    ) -> Result<Self> {
        let mut uploader = Uploader::new(device);
        let mut meshes = Vec::with_capacity(scene.meshes.len());
        for (i, mesh) in scene.meshes.iter().enumerate() {
            meshes.push(upload_mesh(&mut uploader, mesh, i)?);
        }
        let mut materials: Vec<GpuMaterial> =
            scene.materials.iter().map(GpuMaterial::from).collect();
        if materials.is_empty() {
            materials.push(GpuMaterial::from(&Material::default()));
        }
        let material_buffer = uploader.buffer(
            vk::BufferUsageFlags::STORAGE_BUFFER,
            bytemuck::cast_slice(&materials),
            "material table",
        )?;
        uploader.finish()?;

        let mut draws = Vec::with_capacity(scene.instances.len());
        for instance in &scene.instances {
            let in_range = instance.mesh < meshes.len() && instance.material < materials.len();
            if !in_range || meshes[instance.mesh].index_count == 0 {
                log::warn!(
                    "skipping an instance with mesh {} / material {}",
                    instance.mesh,
                    instance.material
                );
                continue;
            }
            draws.push(Draw {
                mesh: instance.mesh,
                constants: DrawConstants::new(instance.transform, instance.material as u32),
            });
        }

        let pool = DescriptorPool::new(
            device,
            1,
            &[(vk::DescriptorType::STORAGE_BUFFER, 1)],
            "scene descriptors",
        )?;
        let material_set = pool.allocate(material_layout, "scene material set")?;
        write_descriptors(
            device,
            material_set,
            &[DescriptorWrite::StorageBuffer {
                binding: si::BINDING_MATERIALS,
                buffer: &material_buffer,
                offset: 0,
                range: vk::WHOLE_SIZE,
            }],
        );
        Ok(Self {
            meshes,
            draws,
            material_set,
            lights: scene.lights.clone(),
            bounds: scene.bounds(),
            background: scene.background,
            triangle_count: scene.triangle_count(),
            _materials: material_buffer,
            _pool: pool,
        })
    }
}

fn upload_mesh(uploader: &mut Uploader, mesh: &Mesh, index: usize) -> Result<GpuMesh> {
    let vertices: Vec<Vertex> = (0..mesh.positions.len())
        .map(|i| Vertex {
            position: mesh.positions[i].to_array(),
            normal: mesh
                .normals
                .get(i)
                .copied()
                .unwrap_or(glam::Vec3::Z)
                .to_array(),
            uv0: mesh.uv0.get(i).copied().unwrap_or_default().to_array(),
        })
        .collect();
    let vertex_buffer = uploader.buffer(
        vk::BufferUsageFlags::VERTEX_BUFFER,
        bytemuck::cast_slice(&vertices),
        &format!("mesh {index} vertices"),
    )?;
    let index_buffer = uploader.buffer(
        vk::BufferUsageFlags::INDEX_BUFFER,
        bytemuck::cast_slice(&mesh.indices),
        &format!("mesh {index} indices"),
    )?;
    Ok(GpuMesh {
        vertices: vertex_buffer,
        indices: index_buffer,
        index_count: mesh.indices.len() as u32,
    })
}
