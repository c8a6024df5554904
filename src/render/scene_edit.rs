//! Editing an uploaded scene through handles: instances of its meshes with its materials are
//! added, removed and moved between frames (kajiya's `add_instance` / `set_instance_transform`).
//! Only CPU-side draw records change; each frame writes the visible instances' records into
//! its ring anyway, so an edit costs no GPU upload and cannot race a frame in flight.

use ash::vk;
use glam::{Mat4, Vec3, Vec4};

use super::gpu_scene::{Draw, GpuScene};
use super::gpu_types::GpuInstance;
use crate::gpu::barrier::memory_barrier;
use crate::gpu::frame::FrameRing;
use crate::gpu::{Device, Error, Result};

/// The factors of a metallic-roughness material that can change after upload (they multiply
/// its textures, glTF 2.0 §3.9.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialFactors {
    pub base_color: Vec4,
    pub metallic: f32,
    pub roughness: f32,
    /// Emitted radiance (emissiveFactor × KHR_materials_emissive_strength).
    pub emissive: Vec3,
}

/// One instance of a `GpuScene`: stable across other instances' additions and removals.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct InstanceHandle(u32);

impl GpuScene {
    /// The handles of the instances as uploaded, in `Scene::instances` order (instances the
    /// upload skipped have none).
    pub fn instance_handles(&self) -> Vec<InstanceHandle> {
        self.draws.iter().map(|d| InstanceHandle(d.handle)).collect()
    }

    /// Instances drawn, added ones included.
    pub fn instance_count(&self) -> usize {
        self.draws.len()
    }

    /// Adds an instance of mesh `mesh` with material `material` (indices of the uploaded
    /// `Scene`), drawn after every existing one. Skinned or morphed meshes cannot be added
    /// (their deformed vertex buffers belong to the instances they were uploaded for).
    pub fn add_instance(&mut self, mesh: usize, material: usize, transform: Mat4) -> Result<InstanceHandle> {
        let Some(&(local_bounds, deformable)) = self.mesh_info.get(mesh) else {
            return Err(Error::Unsupported(format!(
                "mesh {mesh} is not in the scene ({} meshes)",
                self.mesh_info.len()
            )));
        };
        let Some(&(double_sided, blend)) = self.material_states.get(material) else {
            return Err(Error::Unsupported(format!(
                "material {material} is not in the scene ({} materials)",
                self.material_states.len()
            )));
        };
        if deformable {
            return Err(Error::Unsupported(format!("mesh {mesh} is skinned or morphed and cannot be instanced again")));
        }
        let handle = self.handles.len() as u32;
        let world_bounds = local_bounds.transformed(&transform);
        self.draws.push(Draw {
            mesh,
            material,
            gpu_instance: GpuInstance::new(transform, material as u32),
            double_sided,
            mirrored: transform.determinant() < 0.0,
            blend,
            center: world_bounds.center(),
            world_bounds,
            // Not a node of the rig: posing leaves it where it is put.
            instance: usize::MAX,
            local_bounds,
            deform: None,
            skin: None,
            weights: Vec::new(),
            handle,
        });
        self.handles.push(Some(self.draws.len() - 1));
        Ok(InstanceHandle(handle))
    }

    /// Removes an instance; the others keep their drawing order. Returns false for a handle
    /// already removed. O(instances).
    pub fn remove_instance(&mut self, handle: InstanceHandle) -> bool {
        let Some(index) = self.handles.get_mut(handle.0 as usize).and_then(Option::take) else {
            return false;
        };
        self.draws.remove(index);
        for draw in &self.draws[index..] {
            if let Some(slot) = self.handles[draw.handle as usize].as_mut() {
                *slot -= 1;
            }
        }
        true
    }

    /// Changes material `material`'s factors (its textures stay). The next frame copies the
    /// material table to the GPU inside its own command buffer, after every earlier frame's
    /// reads (a pipeline barrier), so frames in flight keep the old values.
    pub fn set_material_factors(&mut self, material: usize, factors: MaterialFactors) -> Result<()> {
        let count = self.material_table.len();
        let entry = self.material_table.get_mut(material).ok_or_else(|| {
            Error::Unsupported(format!("material {material} is not in the scene ({count} materials)"))
        })?;
        entry.base_color = factors.base_color.to_array();
        entry.metallic = factors.metallic;
        entry.roughness = factors.roughness;
        entry.emissive = factors.emissive.to_array();
        self.materials_dirty.set(true);
        Ok(())
    }

    /// Records the copy of an edited material table (`set_material_factors`) into the frame's
    /// `cmd`: the whole table, a few hundred bytes per material, from the frame's ring. The
    /// first barrier orders the copy after every earlier frame's fragment reads on the queue,
    /// the second makes it visible to this frame's.
    pub(crate) fn record_material_update(
        &self,
        device: &Device,
        cmd: vk::CommandBuffer,
        ring: &mut FrameRing,
    ) -> Result<()> {
        if !self.materials_dirty.replace(false) {
            return Ok(());
        }
        let table: &[u8] = bytemuck::cast_slice(&self.material_table);
        let (offset, _) = ring.push(table)?;
        let copy = vk::BufferCopy { src_offset: offset, dst_offset: 0, size: table.len() as u64 };
        let fragment_read = (vk::PipelineStageFlags2::FRAGMENT_SHADER, vk::AccessFlags2::SHADER_STORAGE_READ);
        let copy_write = (vk::PipelineStageFlags2::COPY, vk::AccessFlags2::TRANSFER_WRITE);
        memory_barrier(device, cmd, fragment_read, copy_write);
        // SAFETY: cmd is recording; both buffers outlive the frame (the scene by the caller's
        // contract, the ring by its slot).
        unsafe { device.raw.cmd_copy_buffer(cmd, ring.buffer.raw(), self.material_buffer.raw(), &[copy]) };
        memory_barrier(device, cmd, copy_write, fragment_read);
        Ok(())
    }

    /// Moves an instance. An instance placed by an animated node is moved again by the next
    /// `pose` that changes. Returns false for a removed handle.
    pub fn set_instance_transform(&mut self, handle: InstanceHandle, transform: Mat4) -> bool {
        let Some(&Some(index)) = self.handles.get(handle.0 as usize) else {
            return false;
        };
        let draw = &mut self.draws[index];
        draw.gpu_instance = GpuInstance::new(transform, draw.gpu_instance.material_index);
        draw.mirrored = transform.determinant() < 0.0;
        draw.world_bounds = draw.local_bounds.transformed(&transform);
        draw.center = draw.world_bounds.center();
        true
    }
}
