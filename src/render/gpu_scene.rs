//! `GpuScene`: a live scene on the GPU. Meshes, textures, materials, instances and lights are
//! added and removed through handles (`scene_assets.rs`, `scene_edit.rs`); uploading a glTF
//! `Scene` (`upload` below) is one client of those calls, batched into one transfer.

use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::sync::Arc;

use ash::vk;
use glam::{Mat4, Vec3};

use super::deform::{DeformBuffers, DeformJob};
use super::handles::{LightHandle, MaterialHandle, MeshHandle, TextureHandle};
use super::material_table::MaterialTable;
use super::material_variant::MaterialVariant;
use super::retired::Retired;
use super::texture_channels;
use super::texture_upload::{upload_images, ImageJob};
use super::textures::{GpuTexture, SceneImages, TextureStore};
use super::uploader::SceneUploader;
use crate::gpu::descriptors::GrowingDescriptorPool;
use crate::gpu::upload::Uploader;
use crate::gpu::{Buffer, Device, Result};
use crate::scene::{Aabb, Camera, Light, Material, Scene, TextureRef};
use crate::shader_interface as si;

pub(crate) struct GpuMesh {
    pub vertices: Buffer,
    pub indices: Buffer,
    pub index_count: u32,
    /// Object-space bounds, for culling and sorting its instances.
    pub bounds: Aabb,
    /// Skinned or morphed: each instance has its own posed copy (`DeformBuffers`).
    pub deformable: bool,
}

/// A material's descriptor set (its five textures) and what its instances' draws need to know.
pub(crate) struct MaterialSlot {
    pub set: vk::DescriptorSet,
    pub double_sided: bool,
    pub blend: bool,
    /// alphaMode MASK: casts shadows through the alpha test.
    pub alpha_masked: bool,
    /// The pipeline variant its draws use.
    pub variant: MaterialVariant,
    /// The texture indices its set binds (for `remove_texture`'s use check).
    pub textures: Vec<usize>,
}

pub(crate) struct Draw {
    pub mesh: usize,
    pub material: usize,
    /// World from object. The GPU record (with its normal matrix) is made when a frame draws
    /// it, so moving an instance the camera does not see costs no matrix inverse.
    pub transform: Mat4,
    pub double_sided: bool,
    /// A mirroring transform (negative determinant) reverses the winding.
    pub mirrored: bool,
    pub blend: bool,
    /// Its material is alphaMode MASK (shadow casters are alpha-tested).
    pub alpha_masked: bool,
    /// Its material's pipeline variant.
    pub variant: MaterialVariant,
    /// World-space centre of the draw's bounds, for back-to-front sorting of blended draws.
    pub center: Vec3,
    /// The mesh's bounds in world space (at rest for deformed draws), for frustum culling.
    pub world_bounds: Aabb,
    /// The `Scene::instances` entry (node of the rig) that places it; `usize::MAX` for added
    /// instances, which no pose moves.
    pub instance: usize,
    pub local_bounds: Aabb,
    /// Skinned or morphed: the posed vertex buffer and the current pose's inputs.
    pub deform: Option<DeformBuffers>,
    pub skin: Option<usize>,
    pub weights: Vec<f32>,
    /// Its `InstanceHandle` (index into `GpuScene::handles`).
    pub handle: u32,
}

impl Draw {
    /// Whether its material transmits (KHR_materials_transmission): drawn after the opaque
    /// draws, reading their colour.
    pub fn transmissive(&self) -> bool {
        self.variant.features & si::MATERIAL_FEATURE_TRANSMISSION != 0
    }
}

impl Draw {
    /// Places the draw at `transform` (world from object).
    pub fn place(&mut self, transform: Mat4) {
        self.transform = transform;
        self.mirrored = transform.determinant() < 0.0;
        self.world_bounds = self.local_bounds.transformed_affine(&transform);
        self.center = self.world_bounds.center();
    }
}

/// A scene on the GPU, edited through handles between frames. Drawn by one `Renderer`; it must
/// outlive the frames that draw it.
pub struct GpuScene {
    /// By `MeshHandle` / `MaterialHandle` index; `None` once removed.
    pub(crate) meshes: Vec<Option<GpuMesh>>,
    pub(crate) materials: Vec<Option<MaterialSlot>>,
    pub(crate) textures: TextureStore,
    pub(crate) material_table: MaterialTable,
    pub(crate) material_sets: GrowingDescriptorPool,
    /// The `MATERIAL_FEATURE_*` bits of every material ever added.
    pub(crate) features_used: u32,
    /// Drawn instances in drawing order, and per `InstanceHandle` the draw it names.
    pub(crate) draws: Vec<Draw>,
    pub(crate) handles: Vec<Option<usize>>,
    /// The scene's punctual lights and, in the same order, their handles' numbers.
    pub(crate) lights: Vec<Light>,
    pub(crate) light_ids: Vec<u32>,
    pub(crate) next_light_id: u32,
    /// The glTF file's cameras (the caller picks one, or frames the bounds).
    pub cameras: Vec<Camera>,
    /// The background the file asks for (linear radiance), if any.
    pub background: Option<Vec3>,
    /// Problems found while uploading (downscaled textures, skipped instances).
    pub warnings: Vec<String>,
    /// The node hierarchy and animations that pose the uploaded instances (`pose`).
    pub rig: crate::scene::animation::Rig,
    /// The file's animations, by index as `pose` takes them.
    pub animations: Vec<crate::scene::animation::Animation>,
    /// Per skin, the current pose's joint matrices.
    joint_matrices: Vec<Vec<glam::Mat4>>,
    /// The pose last applied, and whether the deformed vertex buffers still have to be
    /// brought up to it (the pre-pass then runs once, not every frame).
    posed: Option<Option<(usize, f32)>>,
    deform_pending: Cell<bool>,
    /// Replaced and removed resources, kept until no frame in flight can read them.
    pub(crate) retired: RefCell<Retired>,
    pub(crate) uploader: SceneUploader,
    /// Unique among the process's scenes: what a renderer caches (shadow maps, ambient
    /// occlusion) belongs to one scene, even where two scenes' draws look alike.
    pub(crate) id: u64,
}

impl GpuScene {
    /// A scene with nothing in it, to be filled through handles.
    pub(crate) fn empty(uploader: &SceneUploader) -> Result<Self> {
        let device = &uploader.device;
        let sampled = (vk::DescriptorType::COMBINED_IMAGE_SAMPLER, si::MATERIAL_TEXTURE_COUNT);
        Ok(Self {
            meshes: Vec::new(),
            materials: Vec::new(),
            textures: TextureStore::new(device)?,
            material_table: MaterialTable::new(device)?,
            material_sets: GrowingDescriptorPool::new(device, 64, &[sampled], "material descriptors"),
            features_used: 0,
            draws: Vec::new(),
            handles: Vec::new(),
            lights: Vec::new(),
            light_ids: Vec::new(),
            next_light_id: 0,
            cameras: Vec::new(),
            background: None,
            warnings: Vec::new(),
            rig: Default::default(),
            animations: Vec::new(),
            joint_matrices: Vec::new(),
            posed: None,
            deform_pending: Cell::new(true),
            retired: Default::default(),
            uploader: uploader.clone(),
            id: {
                static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
                NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
            },
        })
    }

    /// Uploads a `Scene` through the live-scene calls: its textures (one per texture and colour
    /// space its materials use), materials, meshes, instances and lights, in that order, so
    /// that mesh `i` of the scene gets `MeshHandle` index `i`, and likewise materials and
    /// instances. Vertex and index data go in as few transfers as the uploader's staging budget
    /// allows (large buffers streamed on their own).
    pub(crate) fn upload(uploader: &SceneUploader, scene: &Scene, images: SceneImages<'_>) -> Result<Self> {
        let device = uploader.device.clone();
        let mut gpu = Self::empty(uploader)?;

        // Textures, in image order so each decoded image is freed after its last upload.
        // (image, sRGB, texture), and the channels any material reads of each (image, colour
        // space): what its upload keeps.
        let mut wanted: Vec<(usize, bool, usize)> = Vec::new();
        let mut channels: HashMap<(usize, bool), u8> = HashMap::new();
        for m in &scene.materials {
            for (slot, reference) in m.texture_slots() {
                if let Some(r) = reference.filter(|r| r.texture < scene.textures.len()) {
                    let key = (scene.textures[r.texture].image, slot.is_srgb());
                    wanted.push((key.0, key.1, r.texture));
                    *channels.entry(key).or_default() |= texture_channels::slot_channels(slot);
                }
            }
        }
        wanted.sort_unstable();
        wanted.dedup();
        // One job per image, with the colour spaces it is read in; uploaded side by side.
        let mut jobs: Vec<ImageJob> = Vec::new();
        for &(image, srgb, _) in &wanted {
            if jobs.last().is_none_or(|job| job.image != image) {
                jobs.push(ImageJob { image, copies: Vec::new() });
            }
            let job = jobs.last_mut().expect("pushed above");
            if job.copies.last().is_none_or(|&(s, _)| s != srgb) {
                job.copies.push((srgb, channels[&(image, srgb)]));
            }
        }
        let uploaded = upload_images(&device, images, &jobs, &|| uploader.mipgen())?;
        let mut by_texture: HashMap<(usize, bool), usize> = HashMap::new();
        let mut made: HashMap<(usize, bool), (Arc<crate::gpu::Image>, u8)> = HashMap::new();
        for (job, copies) in jobs.iter().zip(uploaded) {
            for (&(srgb, _), (image, held, warning)) in job.copies.iter().zip(copies.into_iter().flatten()) {
                gpu.warnings.extend(warning);
                made.insert((job.image, srgb), (Arc::new(image), held));
            }
        }
        for &(image_index, srgb, texture) in &wanted {
            let Some((image, held)) = made.get(&(image_index, srgb)) else { continue };
            let sampler = gpu.textures.sampler(&device, scene.textures[texture].sampler)?;
            let texture_record = GpuTexture { image: image.clone(), sampler, srgb, channels: *held };
            by_texture.insert((texture, srgb), gpu.textures.push(texture_record));
        }

        let default_material = [Material::default()];
        let materials = if scene.materials.is_empty() { &default_material[..] } else { &scene.materials };
        gpu.material_table.reserve(materials.len(), &mut gpu.retired.borrow_mut())?;
        gpu.material_sets.reserve(materials.len() as u32)?;
        for m in materials {
            // Texture references re-pointed from the scene's textures to the handles made above.
            let mut live = m.clone();
            for (slot, _) in m.texture_slots() {
                let Some(reference) = live.texture_slot_mut(slot) else { continue };
                *reference = reference.and_then(|r| {
                    let texture = *by_texture.get(&(r.texture, slot.is_srgb()))?;
                    Some(TextureRef { texture, ..r })
                });
            }
            gpu.add_material(&live)?;
        }

        let mut batch = Uploader::new(&device);
        for (i, mesh) in scene.meshes.iter().enumerate() {
            gpu.push_mesh(&mut batch, mesh, &format!("mesh {i}"))?;
        }
        for (instance_index, instance) in scene.instances.iter().enumerate() {
            let mesh = MeshHandle(instance.mesh as u32);
            let material = MaterialHandle(instance.material as u32);
            let usable = gpu.mesh(instance.mesh).is_some_and(|m| m.index_count > 0)
                && gpu.materials.get(instance.material).is_some();
            if !usable {
                gpu.warnings
                    .push(format!("skipped an instance of mesh {} / material {}", instance.mesh, instance.material));
                continue;
            }
            let handle = gpu.push_draw(mesh, material, instance.transform, instance_index)?;
            let draw_index = gpu.handles[handle.index()].expect("just added");
            let source = &scene.meshes[instance.mesh];
            if source.is_deformable() {
                let name = format!("draw {draw_index} (mesh {})", instance.mesh);
                let draw = &mut gpu.draws[draw_index];
                draw.deform = Some(DeformBuffers::new(&mut batch, &device, source, &name)?);
                draw.skin = scene.rig.instance_skins.get(instance_index).copied().flatten();
            }
        }
        batch.finish()?;
        gpu.material_table.upload_all(gpu.retired.get_mut())?;

        for light in &scene.lights {
            gpu.add_light(*light);
        }
        gpu.cameras = scene.cameras.clone();
        gpu.background = scene.background;
        gpu.rig = scene.rig.clone();
        gpu.animations = scene.animations.clone();
        gpu.pose(None);
        Ok(gpu)
    }

    pub(crate) fn mesh(&self, index: usize) -> Option<&GpuMesh> {
        self.meshes.get(index).and_then(Option::as_ref)
    }

    /// The descriptor set of a material some draw uses (so not removed).
    pub(crate) fn material_set(&self, index: usize) -> vk::DescriptorSet {
        self.materials[index].as_ref().expect("a drawn material is not removed").set
    }

    pub(crate) fn device(&self) -> &Arc<Device> {
        &self.uploader.device
    }

    /// A frame is being recorded with frame slot `slot`: resources retired before frames that
    /// have now finished are released.
    pub(crate) fn begin_frame(&self, slot: usize) {
        self.retired.borrow_mut().begin_frame(slot);
    }

    /// Whether any material added so far uses one of the `MATERIAL_FEATURE_*` bits in `features`
    /// (checked per frame: a bit mask kept by `add_material`, not a scan).
    pub(crate) fn uses_features(&self, features: u32) -> bool {
        self.features_used & features != 0
    }

    /// World-space bounds of everything drawn (at rest for skinned and morphed instances).
    pub fn bounds(&self) -> Aabb {
        self.draws.iter().fold(Aabb::EMPTY, |b, d| b.union(&d.world_bounds))
    }

    /// Triangles of one frame (every instance counted).
    pub fn triangle_count(&self) -> usize {
        self.draws.iter().map(|d| self.meshes[d.mesh].as_ref().map_or(0, |m| m.index_count as usize / 3)).sum()
    }
}

impl GpuScene {
    /// Poses the uploaded instances: animation `index` at `time` seconds, or the rest pose with
    /// `None`. The animated nodes move their instances as `set_instance_transform` does.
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
            draw.place(*transform);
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
                    rest: &self.mesh(draw.mesh)?.vertices,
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
    pub fn read_back_deformed_positions(&self, k: usize) -> Result<Vec<Vec3>> {
        let Some(deform) = self.draws.iter().filter_map(|d| d.deform.as_ref()).nth(k) else {
            return Ok(Vec::new());
        };
        let bytes = crate::gpu::upload::read_back_buffer(self.device(), &deform.output)?;
        let floats: &[f32] = bytemuck::cast_slice(&bytes);
        Ok(floats.chunks_exact(si::VERTEX_FLOATS as usize).map(|v| Vec3::new(v[0], v[1], v[2])).collect())
    }

    /// The handles of the lights, in `lights()` order.
    pub fn light_handles(&self) -> Vec<LightHandle> {
        self.light_ids.iter().map(|&id| LightHandle(id)).collect()
    }

    /// The handles of the textures (uploaded ones: one per texture and colour space in use).
    pub fn texture_handles(&self) -> Vec<TextureHandle> {
        (0..self.textures.textures.len())
            .filter(|&i| self.textures.textures[i].is_some())
            .map(|i| TextureHandle(i as u32))
            .collect()
    }
}

impl GpuScene {
    /// Bytes the next frame copies to the GPU for this scene's edits (the changed rows of the
    /// material table); 0 when nothing changed.
    pub fn pending_update_bytes(&self) -> usize {
        self.material_table.pending_bytes()
    }

    /// Removed or replaced GPU resources kept alive for frames that may still read them.
    pub fn retired_resources(&self) -> usize {
        self.retired.borrow().pending()
    }
}
