//! The renderer's errors are variants a caller can match, not strings.

mod common;

use glam::Vec3;
use glint::gpu::Error;
use glint::{FrameSettings, Light, OffscreenTarget, Renderer};

#[test]
fn too_many_lights_and_unsupported_sample_counts_are_matchable() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let scene = glint::scene::demo::demo_scene();
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let target = OffscreenTarget::new(&device, 16, 16).expect("target");
    let camera = glint::Camera::framing(&scene.bounds(), 0.0, 90.0, 45f32.to_radians(), 1.0);
    // The lights are one uniform-buffer binding of 64-byte records.
    let max = (glint::shader_interface::MAX_LIGHTS as usize).min(device.info.max_uniform_buffer_range as usize / 64);
    let lights = vec![Light::directional(Vec3::NEG_Y, Vec3::ONE, 1.0); max + 1];
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    match renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()) {
        Err(Error::TooManyLights { count, max: limit }) => assert_eq!((count, limit), (max + 1, max)),
        other => panic!("expected TooManyLights, got {other:?}"),
    }
    let unsupported = FrameSettings { msaa: 3, ..Default::default() };
    match renderer.render(&gpu_scene, &camera, &lights[..1], &unsupported, &target.target()) {
        Err(Error::UnsupportedSampleCount { requested: 3 }) => {}
        other => panic!("expected UnsupportedSampleCount, got {other:?}"),
    }
    // The renderer is still usable after both refusals, up to the most lights a frame may have.
    renderer.render(&gpu_scene, &camera, &lights[..1], &settings, &target.target()).expect("a valid frame");
    renderer
        .render(&gpu_scene, &camera, &lights[..max], &settings, &target.target())
        .expect("a frame of the most lights");
    common::assert_validation_clean(&device);
}
