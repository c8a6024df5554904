//! The depth a frame leaves in the caller's image (`RenderTarget::depth`) against a CPU ray
//! cast: for every pixel of the demo scene (a 7×7 sphere grid), the nearest triangle along the
//! ray through the pixel's sample (`scene::pick::Picker`, Möller–Trumbore in f32), projected
//! with the camera's reverse-Z projection. At one sample per pixel the ray goes through the
//! pixel centre; with 4× MSAA through sample 0 of the standard pattern, (0.375, 0.125), since
//! the shared image receives the SAMPLE_ZERO resolve.

mod common;

#[allow(dead_code)] // the comparison helpers are for tests/record.rs
#[path = "../examples/embed.rs"]
mod embed;

use glam::Vec4;
use glint::scene::pick::Picker;
use glint::{FrameSettings, FrameView, Renderer};

fn check(msaa: u32, sample: (f32, f32)) {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let (camera, lights, _) = embed::demo_view();
    let settings = FrameSettings { msaa, ..Default::default() };
    let view = FrameView { camera: &camera, lights: &lights, settings: &settings };
    let frame = embed::engine_frame(&device, &mut renderer, &view).expect("the engine's frame");

    let scene = glint::scene::demo::demo_scene();
    let picker = Picker::new(&scene);
    let size = embed::SIZE as f32;
    let view_proj = camera.projection(1.0) * camera.view();
    let inverse = view_proj.inverse();
    let (mut hits, mut agree, mut background, mut background_zero, mut worst) = (0, 0, 0, 0, 0f32);
    for (i, &gpu) in frame.depth.iter().enumerate() {
        let (x, y) = ((i as u32 % embed::SIZE) as f32, (i as u32 / embed::SIZE) as f32);
        // Image rows go down, NDC y up (the viewport is flipped); reverse Z: 1 is the near plane.
        let ndc = |z: f32| Vec4::new((x + sample.0) / size * 2.0 - 1.0, 1.0 - (y + sample.1) / size * 2.0, z, 1.0);
        let near = inverse * ndc(1.0);
        let far = inverse * ndc(0.5);
        let (near, far) = (near.truncate() / near.w, far.truncate() / far.w);
        let direction = (far - near).normalize();
        match picker.cast(near, direction) {
            Some(t) => {
                let clip = view_proj * (near + direction * t).extend(1.0);
                let expected = clip.z / clip.w;
                hits += 1;
                let error = (gpu - expected).abs() / expected;
                // Silhouette pixels can hit another facet in f32 than the rasterizer's coverage
                // rule picks; they are counted, not asserted one by one.
                if error <= 1e-3 {
                    agree += 1;
                } else {
                    worst = worst.max(error);
                }
            }
            None => {
                background += 1;
                background_zero += usize::from(gpu == 0.0);
            }
        }
    }
    println!(
        "{msaa}x: {agree} of {hits} covered pixels within 0.1 % of the ray cast's depth (worst other {worst:.2e}); {background_zero} of {background} background pixels at 0"
    );
    assert!(hits > 500 && background > 500, "{hits} hits, {background} background pixels");
    assert!(agree as f64 >= 0.99 * hits as f64, "only {agree} of {hits} depths agree");
    assert!(background_zero as f64 >= 0.99 * background as f64, "{background_zero} of {background} background at 0");
    drop(renderer);
    common::assert_validation_clean(&device);
}

#[test]
fn shared_depth_at_one_sample_matches_a_ray_cast() {
    check(1, (0.5, 0.5));
}

#[test]
fn shared_depth_with_msaa_is_sample_zero_and_matches_a_ray_cast() {
    check(4, (0.375, 0.125));
}
