//! Glint: a physically based glTF 2.0 renderer on raw Vulkan.
//!
//! Cook-Torrance shading (GGX, height-correlated Smith, Schlick; the glTF metallic-roughness
//! model of glTF 2.0 Appendix B) under punctual lights and image-based lighting baked on
//! compute pipelines. One library for three users: the `glint` program's viewer and headless
//! renders, image regression tests, and engines that draw Glint's frame into their own.
//!
//! # Rendering a file
//!
//! ```no_run
//! use glint::gpu::{Device, DeviceDesc};
//! use glint::{Camera, FrameSettings, OffscreenTarget, Renderer};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let device = Device::new(&DeviceDesc::default())?;
//! let mut renderer = Renderer::new(&device)?;
//! let import = glint::scene::gltf::load("model.glb".as_ref())?;
//! let scene = renderer.upload(&import.scene)?;
//! let camera = Camera::framing(&scene.bounds(), 30.0, 70.0, 45f32.to_radians(), 1.0);
//! let target = OffscreenTarget::new(&device, 512, 512)?;
//! renderer.render(&scene, &camera, scene.lights(), &FrameSettings::default(), &target.target())?;
//! let rgba8 = target.read_back(&device)?; // rows top to bottom
//! # let _ = rgba8;
//! # Ok(())
//! # }
//! ```
//!
//! # In an engine
//!
//! - **Your device**: `unsafe` [`gpu::Device::from_raw`] wraps the engine's ash instance,
//!   device and queue (its documentation lists the required version, features and extensions).
//! - **Your frame**: [`Renderer::record`] records Glint's passes into the engine's command
//!   buffer, from the layout its image arrives in to the one it must leave in
//!   ([`RenderTarget`]), optionally leaving the scene's depth in the engine's depth image
//!   ([`SharedDepth`]). The engine submits; `frame` picks one of [`gpu::FRAMES_IN_FLIGHT`]
//!   sets of per-frame resources, and Glint never waits for the device to go idle.
//! - **A live scene**: [`GpuScene`] is edited through handles between frames: meshes,
//!   textures, materials, instances and lights are added and removed, instances moved and
//!   material factors changed ([`Renderer::create_scene`], [`GpuScene::add_instance`], …).
//!   Instances of one mesh and material are drawn with one instanced draw; instances outside
//!   the view are culled on the CPU ([`FrameSettings::frustum_culling`]).
//!
//! `examples/headless.rs`, `examples/embed.rs` and `examples/dynamic.rs` show each use in full.
//!
//! # Layers and features
//!
//! Dependencies point one way: [`gpu`] (everything that calls ash; nothing of scenes or
//! shading) and [`scene`] (the CPU scene and glTF import, no ash) are used by [`render`].
//! Built with `default-features = false`, the library depends on none of the `glint`
//! program's crates (command line, window, UI); the default `app` feature builds the program.

// Every public item is documented; a build fails when one is not.
#![deny(missing_docs)]

pub mod cache_file;
#[cfg(feature = "compare")]
pub mod compare;
pub mod gpu;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod reference;
pub mod render;
pub mod scene;
pub mod settings;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod shader_interface;
#[cfg(feature = "testing")]
pub mod testing;

pub use render::{
    ColorSpace, Environment, FrameHooks, FrameSettings, FrameStats, FrameView, GpuScene, InstanceHandle, LightHandle,
    MaterialFactors, MaterialHandle, MeshHandle, OffscreenTarget, PipelinePlan, RenderTarget, Renderer, SharedDepth,
    TextureHandle,
};
pub use scene::{Camera, Light, Material, Scene};
pub use settings::{BrdfVariant, DebugView, SsaoResolution, Tonemap};
