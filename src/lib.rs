//! Glint: a physically based glTF 2.0 renderer on raw Vulkan.
//!
//! Layers (dependencies point one way): `gpu` (everything that calls ash) and `scene` (CPU
//! scene, no ash) are used by `render` (the Renderer and its passes); `reference` is the f64
//! CPU oracle the tests compare against. Built with `default-features = false`, the library
//! depends on none of the `glint` program's crates (command line, window, UI).

pub mod gpu;
pub mod reference;
pub mod render;
pub mod scene;
pub mod settings;
pub mod shader_interface;

pub use render::{
    ColorSpace, Environment, FrameHooks, FrameSettings, FrameStats, FrameView, GpuScene, InstanceHandle, LightHandle,
    MaterialFactors, MaterialHandle, MeshHandle, OffscreenTarget, RenderTarget, Renderer, SharedDepth, TextureHandle,
};
pub use scene::{Camera, Light, Material, Scene};
pub use settings::{BrdfVariant, DebugView, Tonemap};
