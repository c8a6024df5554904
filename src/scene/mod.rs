//! The CPU scene: meshes, materials, instances, lights and cameras. Never imports `ash`, so a
//! scene can be built and inspected in tests without a GPU.

pub mod animation;
pub mod bounds;
pub mod camera;
pub mod demo;
pub mod environment;
pub mod frustum;
pub mod gltf;
pub mod image_cache;
pub mod ktx2;
pub mod light;
pub mod material;
mod material_transport;
pub mod mesh;
pub mod orbit;
pub mod pick;
pub mod tangents;
pub mod texture;
pub mod variants;

use glam::{Mat4, Vec3};

pub use bounds::Aabb;
pub use camera::Camera;
pub use light::{Light, LightKind};
pub use material::Material;
pub use material::{
    AlphaMode, Anisotropy, Clearcoat, DiffuseTransmission, Iridescence, Sheen, Specular, TextureRef, TextureSlot,
    Transmission, UvTransform, Volume,
};
pub use mesh::Mesh;
pub use texture::{Image, ImageData, SamplerInfo, Texture};

/// One draw: a mesh placed in the world with a material (a glTF node's primitive).
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// Index into `Scene::meshes`.
    pub mesh: usize,
    /// Index into `Scene::materials`.
    pub material: usize,
    /// Mesh-to-world transform: the node's world matrix at rest.
    pub transform: Mat4,
}

/// Everything a render draws, imported from glTF or built in code (see `demo`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Triangle meshes, one per imported glTF primitive; `Instance::mesh` indexes them.
    pub meshes: Vec<Mesh>,
    /// Materials, indexed by `Instance::material`; an import appends glTF's default material last.
    pub materials: Vec<Material>,
    /// The draws: each places a mesh with a material.
    pub instances: Vec<Instance>,
    /// KHR_materials_variants: the file's named material alternatives (`select_variant`).
    pub variants: variants::MaterialVariants,
    /// Punctual lights in world space (KHR_lights_punctual).
    pub lights: Vec<Light>,
    /// Textures (an image and a sampler each), indexed by `TextureRef::texture`.
    pub textures: Vec<Texture>,
    /// Decoded images, indexed by `Texture::image`.
    pub images: Vec<Image>,
    /// The scene's cameras (glTF cameras placed by their nodes), in document order.
    pub cameras: Vec<Camera>,
    /// A background the scene asks for when the user gives none (linear radiance).
    pub background: Option<Vec3>,
    /// The node hierarchy behind `instances` (glTF scenes), which animations pose.
    pub rig: animation::Rig,
    /// The file's animations, which pose `rig` (glTF 2.0 §3.11); empty for scenes built in code.
    pub animations: Vec<animation::Animation>,
}

impl Scene {
    /// World-space bounds of every instance (an instance naming no mesh adds nothing, as its
    /// upload skips it).
    pub fn bounds(&self) -> Aabb {
        self.instances.iter().fold(Aabb::EMPTY, |b, instance| match self.meshes.get(instance.mesh) {
            Some(mesh) => b.union(&mesh.bounds().transformed(&instance.transform)),
            None => b,
        })
    }

    /// Triangles drawn: each instance's mesh counted once per instance.
    pub fn triangle_count(&self) -> usize {
        self.instances.iter().map(|i| self.meshes[i.mesh].triangle_count()).sum()
    }
}
