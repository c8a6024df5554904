//! Editing a live scene between frames: instances are added, removed and moved (kajiya's
//! `add_instance` / `set_instance_transform`), material factors and lights changed.
//!
//! Instance and light edits change CPU-side records only: each frame writes its visible
//! instances' records and its lights into its own ring (the visible set changes with the
//! camera anyway), so an edit costs no GPU transfer and cannot race a frame in flight. Material
//! factors live in a persistent table: the next frame copies the changed rows.

use glam::{Mat4, Vec3, Vec4};

use super::gpu_scene::{Draw, GpuScene};
use super::handles::{InstanceHandle, LightHandle, MaterialHandle, MeshHandle};
use crate::gpu::{Error, Result};
use crate::scene::Light;

/// The factors of a metallic-roughness material that can change after upload (they multiply
/// its textures, glTF 2.0 §3.9.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialFactors {
    /// Linear RGBA base colour factor (`baseColorFactor`).
    pub base_color: Vec4,
    /// Metalness factor, 0 (dielectric) to 1 (metal).
    pub metallic: f32,
    /// Perceptual roughness factor (the GGX α is its square).
    pub roughness: f32,
    /// Emitted radiance (emissiveFactor × KHR_materials_emissive_strength).
    pub emissive: Vec3,
}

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

    /// Adds an instance of `mesh` with `material`, drawn after every existing one. Skinned or
    /// morphed meshes cannot be instanced again (their posed vertex buffers belong to the
    /// instances they were uploaded for).
    pub fn add_instance(
        &mut self,
        mesh: MeshHandle,
        material: MaterialHandle,
        transform: Mat4,
    ) -> Result<InstanceHandle> {
        self.push_draw(mesh, material, transform, usize::MAX)
    }

    /// Adds a draw placed by rig node `instance` (`usize::MAX`: none).
    pub(crate) fn push_draw(
        &mut self,
        mesh: MeshHandle,
        material: MaterialHandle,
        transform: Mat4,
        instance: usize,
    ) -> Result<InstanceHandle> {
        let gpu_mesh = self.mesh(mesh.index()).ok_or(Error::InvalidHandle { kind: "mesh" })?;
        let (local_bounds, deformable) = (gpu_mesh.bounds, gpu_mesh.deformable);
        let slot = self
            .materials
            .get(material.index())
            .and_then(Option::as_ref)
            .ok_or(Error::InvalidHandle { kind: "material" })?;
        if deformable && instance == usize::MAX {
            return Err(Error::Unsupported(format!(
                "mesh {} is skinned or morphed and cannot be instanced again",
                mesh.index()
            )));
        }
        let handle = self.handles.len() as u32;
        let world_bounds = local_bounds.transformed(&transform);
        self.draws.push(Draw {
            mesh: mesh.index(),
            material: material.index(),
            transform,
            double_sided: slot.double_sided,
            mirrored: transform.determinant() < 0.0,
            blend: slot.blend,
            alpha_masked: slot.alpha_masked,
            variant: slot.variant,
            center: world_bounds.center(),
            world_bounds,
            instance,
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
        let removed = self.draws.remove(index);
        if let Some(deform) = removed.deform {
            self.retired.get_mut().retire(deform);
        }
        for draw in &self.draws[index..] {
            if let Some(slot) = self.handles[draw.handle as usize].as_mut() {
                *slot -= 1;
            }
        }
        true
    }

    /// Changes a material's factors (its textures stay). The next frame copies its row of the
    /// material table to the GPU inside its own command buffer, after every earlier frame's
    /// reads, so frames in flight keep the old values.
    pub fn set_material_factors(&mut self, material: MaterialHandle, factors: MaterialFactors) -> Result<()> {
        if self.materials.get(material.index()).is_none_or(Option::is_none) {
            return Err(Error::InvalidHandle { kind: "material" });
        }
        let entry = self.material_table.get_mut(material.index()).expect("every material has a table row");
        entry.base_color = factors.base_color.to_array();
        entry.metallic = factors.metallic;
        entry.roughness = factors.roughness;
        entry.emissive = factors.emissive.to_array();
        Ok(())
    }

    /// Moves an instance. An instance placed by an animated node is moved again by the next
    /// `pose` that changes. Returns false for a removed handle.
    pub fn set_instance_transform(&mut self, handle: InstanceHandle, transform: Mat4) -> bool {
        let Some(&Some(index)) = self.handles.get(handle.0 as usize) else {
            return false;
        };
        self.draws[index].place(transform);
        true
    }

    /// Draws an instance with another material (a KHR_materials_variants switch, a selection
    /// highlight). Skinned and morphed instances can change material too.
    pub fn set_instance_material(&mut self, handle: InstanceHandle, material: MaterialHandle) -> Result<()> {
        let Some(&Some(index)) = self.handles.get(handle.0 as usize) else {
            return Err(Error::InvalidHandle { kind: "instance" });
        };
        let slot = self
            .materials
            .get(material.index())
            .and_then(Option::as_ref)
            .ok_or(Error::InvalidHandle { kind: "material" })?;
        let (double_sided, blend, alpha_masked, variant) =
            (slot.double_sided, slot.blend, slot.alpha_masked, slot.variant);
        let draw = &mut self.draws[index];
        draw.material = material.index();
        draw.double_sided = double_sided;
        draw.blend = blend;
        draw.alpha_masked = alpha_masked;
        draw.variant = variant;
        Ok(())
    }

    /// The mesh an instance draws (`None` for a removed handle).
    pub fn instance_mesh(&self, handle: InstanceHandle) -> Option<MeshHandle> {
        let index = (*self.handles.get(handle.0 as usize)?)?;
        Some(MeshHandle(self.draws[index].mesh as u32))
    }

    /// The scene's lights, in the order they were added (a glTF file's first); pass them, or
    /// any other list, as a frame's `FrameView::lights`.
    pub fn lights(&self) -> &[Light] {
        &self.lights
    }

    /// Adds a light after the others.
    pub fn add_light(&mut self, light: Light) -> LightHandle {
        let id = self.next_light_id;
        self.next_light_id += 1;
        self.lights.push(light);
        self.light_ids.push(id);
        LightHandle(id)
    }

    /// Changes a light (colour, intensity, position, kind). Returns false for a removed handle.
    pub fn set_light(&mut self, handle: LightHandle, light: Light) -> bool {
        let Some(i) = self.light_ids.iter().position(|&id| id == handle.0) else { return false };
        self.lights[i] = light;
        true
    }

    /// Removes a light; the others keep their order. Returns false for a removed handle.
    pub fn remove_light(&mut self, handle: LightHandle) -> bool {
        let Some(i) = self.light_ids.iter().position(|&id| id == handle.0) else { return false };
        self.lights.remove(i);
        self.light_ids.remove(i);
        true
    }
}
