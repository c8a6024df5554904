//! Adding and removing a live scene's meshes, textures and materials. Each addition uploads
//! only its own data (and waits for that transfer); a removal is refused while something still
//! uses the object, and otherwise keeps its GPU memory until no frame in flight can read it.

use ash::vk;

use super::gpu_scene::{GpuMesh, GpuScene, MaterialSlot};
use super::gpu_types::{GpuMaterial, Vertex};
use super::handles::{ColorSpace, MaterialHandle, MeshHandle, TextureHandle};
use super::material_variant::MaterialShading;
use super::texture_channels;
use super::textures::{slot_binding, slot_fallback, upload_image, GpuTexture};
use crate::gpu::descriptors::{write_descriptors, DescriptorWrite};
use crate::gpu::upload::Uploader;
use crate::gpu::{Error, Result};
use crate::scene::texture::SamplerInfo;
use crate::scene::{Image as SceneImage, Material, Mesh};

impl GpuScene {
    /// Uploads a static mesh (positions, normals, tangents, UVs, colours, indices); waits for
    /// the transfer. Skinned and morphed meshes come with the rig that poses them, so they are
    /// uploaded as part of a `Scene` (`Renderer::upload`), not on their own.
    pub fn add_mesh(&mut self, mesh: &Mesh) -> Result<MeshHandle> {
        if mesh.is_deformable() {
            return Err(Error::Unsupported(
                "a skinned or morphed mesh is uploaded with the scene whose rig poses it".into(),
            ));
        }
        let mut uploader = Uploader::new(self.device());
        let handle = self.push_mesh(&mut uploader, mesh, &format!("mesh {}", self.meshes.len()))?;
        uploader.finish()?;
        Ok(handle)
    }

    /// Records a mesh's upload into `uploader` (valid once it finishes).
    pub(crate) fn push_mesh(&mut self, uploader: &mut Uploader, mesh: &Mesh, name: &str) -> Result<MeshHandle> {
        let vertex = |i: usize| Vertex {
            position: mesh.positions[i].to_array(),
            normal: mesh.normals.get(i).copied().unwrap_or(glam::Vec3::Z).to_array(),
            tangent: mesh.tangents.get(i).copied().unwrap_or(glam::Vec4::ZERO).to_array(),
            uv0: mesh.uv0.get(i).copied().unwrap_or_default().to_array(),
            uv1: mesh.uv1.get(i).copied().unwrap_or_default().to_array(),
            color: mesh.colors.get(i).copied().unwrap_or(glam::Vec4::ONE).to_array(),
        };
        // Interleaved straight into staging memory, a chunk at a time: no CPU copy of the whole
        // vertex buffer (a 1.44 M-vertex mesh's is 115 MB).
        let stride = std::mem::size_of::<Vertex>();
        let mut write_vertices = |offset: usize, out: &mut [u8]| {
            for (k, record) in out.chunks_exact_mut(stride).enumerate() {
                record.copy_from_slice(bytemuck::bytes_of(&vertex(offset / stride + k)));
            }
        };
        // STORAGE: the deformation pre-pass reads skinned and morphed meshes' rest vertices.
        let vertex_usage = vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER;
        let vertex_name = format!("{name} vertices");
        // Vulkan buffers cannot be empty; an empty mesh keeps a placeholder and draws nothing.
        let vertices = if mesh.positions.is_empty() {
            uploader.buffer(vertex_usage, &[0; 4], &vertex_name)?
        } else {
            uploader.buffer_from(
                vertex_usage,
                (mesh.positions.len() * stride, stride),
                &mut write_vertices,
                &vertex_name,
            )?
        };
        let index_bytes: &[u8] = if mesh.indices.is_empty() { &[0; 4] } else { bytemuck::cast_slice(&mesh.indices) };
        let gpu_mesh = GpuMesh {
            vertices,
            indices: uploader.buffer(vk::BufferUsageFlags::INDEX_BUFFER, index_bytes, &format!("{name} indices"))?,
            index_count: mesh.indices.len() as u32,
            bounds: mesh.bounds(),
            deformable: mesh.is_deformable(),
        };
        self.meshes.push(Some(gpu_mesh));
        Ok(MeshHandle(self.meshes.len() as u32 - 1))
    }

    /// Removes a mesh no instance uses any more.
    pub fn remove_mesh(&mut self, mesh: MeshHandle) -> Result<()> {
        if self.mesh(mesh.index()).is_none() {
            return Err(Error::InvalidHandle { kind: "mesh" });
        }
        let users = self.draws.iter().filter(|d| d.mesh == mesh.index()).count();
        if users > 0 {
            return Err(Error::InUse { kind: "mesh", users, user_kind: "instance" });
        }
        let removed = self.meshes[mesh.index()].take();
        self.retired.get_mut().retire(removed);
        Ok(())
    }

    /// Uploads an image with its full mip chain (generated on the GPU), decoded as `color`
    /// says, sampled as `sampler` says; waits for the transfer.
    pub fn add_texture(
        &mut self,
        image: &SceneImage,
        sampler: SamplerInfo,
        color: ColorSpace,
    ) -> Result<TextureHandle> {
        let srgb = color == ColorSpace::Srgb;
        let uploader = self.uploader.clone();
        // Any slot of its colour space may read it: every channel is kept.
        let all = texture_channels::RGBA;
        let (gpu_image, channels, warning) = upload_image(self.device(), image, srgb, all, &|| uploader.mipgen())?;
        if let Some(warning) = warning {
            log::warn!("{warning}");
            self.warnings.push(warning);
        }
        let sampler = self.textures.sampler(&uploader.device, sampler)?;
        let index = self.textures.push(GpuTexture { image: std::sync::Arc::new(gpu_image), sampler, srgb, channels });
        Ok(TextureHandle(index as u32))
    }

    /// Removes a texture no material uses any more.
    pub fn remove_texture(&mut self, texture: TextureHandle) -> Result<()> {
        if self.textures.textures.get(texture.index()).is_none_or(Option::is_none) {
            return Err(Error::InvalidHandle { kind: "texture" });
        }
        let users = self.materials.iter().flatten().filter(|m| m.textures.contains(&texture.index())).count();
        if users > 0 {
            return Err(Error::InUse { kind: "texture", users, user_kind: "material" });
        }
        let removed = self.textures.textures[texture.index()].take();
        self.retired.get_mut().retire(removed);
        Ok(())
    }

    /// Adds a material. Its `TextureRef::texture`s are texture handles' indices
    /// (`TextureHandle::index`); base colour and emissive textures must be sRGB, the others
    /// linear. Its factors reach the GPU with the next frame.
    pub fn add_material(&mut self, material: &Material) -> Result<MaterialHandle> {
        let mut used = Vec::new();
        for (slot, reference) in material.texture_slots() {
            let Some(r) = reference else { continue };
            let Some(texture) = self.textures.textures.get(r.texture).and_then(Option::as_ref) else {
                return Err(Error::InvalidHandle { kind: "texture" });
            };
            if texture.srgb != slot.is_srgb() {
                let (has, wants) = if slot.is_srgb() { ("linear", "sRGB") } else { ("sRGB", "linear") };
                return Err(Error::Unsupported(format!(
                    "material '{}': its {} texture is {has}, and that slot is read as {wants}",
                    material.name,
                    slot.label()
                )));
            }
            let missing = texture_channels::slot_channels(slot) & !texture.channels;
            if missing != 0 {
                return Err(Error::Unsupported(format!(
                    "material '{}': its {} texture was uploaded with its scene holding only the channels that \
                     scene's materials read, and this slot reads others (add the image again with add_texture)",
                    material.name,
                    slot.label()
                )));
            }
            used.push(r.texture);
        }
        let index = self.materials.len();
        let layout = self.uploader.scene_layout.clone();
        let set = self.material_sets.allocate(&layout, &format!("material set {index} '{}'", material.name))?;
        let writes: Vec<DescriptorWrite<'_>> = material
            .texture_slots()
            .into_iter()
            .enumerate()
            .map(|(i, (slot, reference))| {
                let (image, sampler) = self.textures.resolve(reference.map(|r| r.texture), slot_fallback(slot));
                DescriptorWrite::SampledImage { binding: slot_binding(i), image, sampler }
            })
            .collect();
        write_descriptors(self.device(), set, &writes);
        let row = self.material_table.push(GpuMaterial::from(material), &mut self.retired.borrow_mut())?;
        debug_assert_eq!(row, index, "material slots and table rows stay in step");
        let MaterialShading { variant, blend, alpha_masked } = MaterialShading::of(material);
        self.features_used |= variant.features;
        self.materials.push(Some(MaterialSlot {
            set,
            double_sided: material.double_sided,
            blend,
            alpha_masked,
            variant,
            textures: used,
        }));
        Ok(MaterialHandle(index as u32))
    }

    /// Removes a material no instance uses any more. Its descriptor set stays allocated (in
    /// the scene's pool) until the scene is dropped.
    pub fn remove_material(&mut self, material: MaterialHandle) -> Result<()> {
        if self.materials.get(material.index()).is_none_or(Option::is_none) {
            return Err(Error::InvalidHandle { kind: "material" });
        }
        let users = self.draws.iter().filter(|d| d.material == material.index()).count();
        if users > 0 {
            return Err(Error::InUse { kind: "material", users, user_kind: "instance" });
        }
        self.materials[material.index()] = None;
        Ok(())
    }

    /// The handle of material `index` (`MaterialHandle::index`), if it is in the scene.
    pub fn material_handle(&self, index: usize) -> Option<MaterialHandle> {
        self.materials.get(index).and_then(Option::as_ref).map(|_| MaterialHandle(index as u32))
    }

    /// The handles of the meshes, in `Scene::meshes` order for an uploaded scene.
    pub fn mesh_handles(&self) -> Vec<MeshHandle> {
        (0..self.meshes.len()).filter(|&i| self.meshes[i].is_some()).map(|i| MeshHandle(i as u32)).collect()
    }

    /// The handles of the materials, in `Scene::materials` order for an uploaded scene (one
    /// default material when the scene has none).
    pub fn material_handles(&self) -> Vec<MaterialHandle> {
        (0..self.materials.len()).filter(|&i| self.materials[i].is_some()).map(|i| MaterialHandle(i as u32)).collect()
    }
}
