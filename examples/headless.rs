//! Headless use of the library: load a glTF file, light it with the built-in studio
//! environment, render one frame offscreen and save it as a PNG.
//!     cargo run --example headless -- MODEL.glb OUT.png
use std::error::Error;
use std::path::Path;

use glint::gpu::{Device, DeviceDesc};
use glint::scene::environment::EnvironmentImage;
use glint::{Camera, FrameSettings, OffscreenTarget, Renderer};

pub fn render_to_png(model: &Path, out: &Path, size: u32) -> Result<(), Box<dyn Error>> {
    let device = Device::new(&DeviceDesc::default())?;
    let mut renderer = Renderer::new(&device)?;
    let import = glint::scene::gltf::load(model)?;
    let scene = renderer.upload(&import.scene)?;
    let environment = renderer.bake_environment(&EnvironmentImage::studio(512))?;
    renderer.set_environment(Some(std::sync::Arc::new(environment)));
    let camera = Camera::framing(&import.scene.bounds(), 30.0, 70.0, 45f32.to_radians(), 1.0);
    let target = OffscreenTarget::new(&device, size, size)?;
    renderer.render(&scene, &camera, scene.lights(), &FrameSettings::default(), &target.target())?;
    let pixels = target.read_back(&device)?;
    image::save_buffer(out, &pixels, size, size, image::ExtendedColorType::Rgba8)?;
    Ok(())
}

#[allow(dead_code)] // the tests call render_to_png directly
fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<String> = std::env::args().collect();
    let [_, model, out] = &args[..] else { return Err("usage: headless MODEL.glb OUT.png".into()) };
    render_to_png(Path::new(model), Path::new(out), 512)
}
