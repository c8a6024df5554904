//! Handles of a live `GpuScene`'s objects. A handle stays valid until its object is removed,
//! whatever else is added or removed; it is never reused for another object of the scene.

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name(pub(crate) u32);

        impl $name {
            /// The handle's number in its scene: for objects uploaded from a `Scene`, the index of
            /// the object there (textures aside: see `TextureHandle`).
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }
    };
}

handle!(
    /// A mesh's vertex and index buffers.
    MeshHandle
);
handle!(
    /// A material: its factors in the material table and its textures' descriptor set.
    MaterialHandle
);
handle!(
    /// An image on the GPU in one colour space, with a sampler. A `Material` given to
    /// `GpuScene::add_material` names its textures by `TextureRef::texture = handle.index()`.
    TextureHandle
);
handle!(
    /// One drawn instance of a mesh with a material, at a transform.
    InstanceHandle
);
handle!(
    /// A punctual light of the scene (`GpuScene::lights`).
    LightHandle
);

/// How a texture's texels are decoded: colour (base colour, emissive) is sRGB-encoded in
/// glTF (§3.9.2), data (metallic-roughness, normal, occlusion) is linear.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorSpace {
    /// sRGB-encoded 8-bit texels, decoded to linear by the sampler.
    Srgb,
    /// Texels used as stored.
    Linear,
}
