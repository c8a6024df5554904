//! Turns command-line options into what the renderer needs: the device, the scene, the camera,
//! the lights and the frame settings. Shared by `render` and `bench`.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};

use super::options::{Background, FrameOptions};
use glint::gpu::{Device, DeviceDesc};
use glint::scene::demo::demo_scene;
use glint::{Camera, FrameSettings, GpuScene, Light, Renderer, Scene};

pub struct Session {
    pub device: Arc<Device>,
    pub renderer: Renderer,
    pub scene: GpuScene,
    pub scene_name: String,
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub settings: FrameSettings,
    pub size: (u32, u32),
    pub load_ms: f64,
    pub upload_ms: f64,
}

/// Loads the scene (or builds the demo), creates the device and renderer and uploads.
pub fn start(scene_path: Option<&Path>, options: &FrameOptions) -> Result<Session> {
    check_environment(&options.env)?;

    let load_start = Instant::now();
    let (scene, scene_name) = load_scene(scene_path)?;
    let load_ms = ms_since(load_start);

    let device = Device::new(&DeviceDesc::from_env())?;
    let renderer = Renderer::new(&device)?;
    let upload_start = Instant::now();
    let gpu_scene = renderer.upload(&scene)?;
    let upload_ms = ms_since(upload_start);

    let msaa = renderer.supported_sample_count(options.msaa);
    if msaa != options.msaa {
        log::warn!(
            "--msaa {} is not supported by '{}'; using {msaa}",
            options.msaa,
            device.info.name
        );
    }
    let background = match options.background {
        Some(Background::Transparent) => None,
        Some(Background::Color(c)) => Some(c),
        None => scene.background,
    };
    let settings = FrameSettings {
        brdf: options.brdf.into(),
        tonemap: options.tonemap.into(),
        exposure: options.exposure,
        background,
        msaa,
    };
    let mut lights = if options.no_lights {
        Vec::new()
    } else {
        scene.lights.clone()
    };
    lights.extend(options.light.iter().copied());
    let camera = camera_for(&scene, options);
    Ok(Session {
        device,
        renderer,
        scene: gpu_scene,
        scene_name,
        camera,
        lights,
        settings,
        size: options.size,
        load_ms,
        upload_ms,
    })
}

fn check_environment(env: &str) -> Result<()> {
    if env.eq_ignore_ascii_case("none") {
        return Ok(());
    }
    bail!("--env {env}: image-based lighting is not supported yet (issue #4); use --env none")
}

fn load_scene(path: Option<&Path>) -> Result<(Scene, String)> {
    let Some(path) = path else {
        return Ok((demo_scene(), "demo".into()));
    };
    std::fs::metadata(path).with_context(|| format!("cannot read '{}'", path.display()))?;
    bail!(
        "'{}': glTF import is not supported yet (issue #3); run without SCENE for the demo",
        path.display()
    )
}

/// The camera from --eye/--orbit/--target/--fov, or the auto-framing of the scene bounds.
fn camera_for(scene: &Scene, options: &FrameOptions) -> Camera {
    let bounds = scene.bounds();
    let center = if bounds.is_empty() {
        glam::Vec3::ZERO
    } else {
        bounds.center()
    };
    let target = options.target.unwrap_or(center);
    let fov = options.fov.to_radians();
    let aspect = options.size.0 as f32 / options.size.1 as f32;
    if let Some(eye) = options.eye {
        Camera::look_at(eye, target, fov)
    } else if let Some((theta, phi, radius)) = options.orbit {
        Camera::orbit(target, theta, phi, radius, fov)
    } else if bounds.is_empty() {
        Camera::orbit(target, 0.0, 90.0, 3.0, fov)
    } else {
        let mut camera = Camera::framing(&bounds, 0.0, 90.0, fov, aspect);
        if options.target.is_some() {
            camera = Camera::look_at(camera.eye, target, fov);
        }
        camera
    }
}

pub fn ms_since(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}
