//! The examples, run as tests. `headless` (its own device, validation off): its PNG shows the
//! textured model over a transparent background. `embed` (validation on): the engine's own pass
//! sits on top of Glint's frame, whose other pixels equal `Renderer::render` on Glint's own
//! device.

mod common;

#[path = "../examples/embed.rs"]
mod embed;
#[path = "../examples/headless.rs"]
mod headless;

use glint::{FrameView, OffscreenTarget, Renderer};

#[test]
fn headless_example_writes_the_model() {
    common::gpu();
    let dir = common::artefact_dir("example-headless");
    let out = dir.join("box.png");
    let model = common::assets().join("models/BoxTextured/glTF-Binary/BoxTextured.glb");
    headless::render_to_png(&model, &out, 128).expect("the example renders");
    let image = image::open(&out).expect("a PNG").to_rgba8();
    assert_eq!(image.dimensions(), (128, 128));
    let covered = image.pixels().filter(|p| p.0[3] == 255).count();
    let transparent = image.pixels().filter(|p| p.0[3] == 0).count();
    // The textured cube fills the middle; the corners are background.
    assert!(covered > 128 * 128 / 5 && transparent > 128 * 128 / 5, "covered {covered}, transparent {transparent}");
    let distinct: std::collections::HashSet<_> = image.pixels().filter(|p| p.0[3] == 255).map(|p| p.0).collect();
    assert!(distinct.len() > 100, "only {} colours: the texture is missing", distinct.len());
}

#[test]
fn embed_example_draws_the_engines_pass_over_glints_frame() {
    let own = common::gpu();
    let (camera, lights, settings) = embed::demo_view();
    let view = FrameView { camera: &camera, lights: &lights, settings: &settings };
    // Reference: Glint on its own device, submitting itself.
    let mut renderer = Renderer::new(&own).expect("renderer");
    let scene = renderer.upload(&glint::scene::demo::demo_scene()).expect("upload");
    let target = OffscreenTarget::new(&own, embed::SIZE, embed::SIZE).expect("target");
    renderer.render(&scene, &camera, &lights, &settings, &target.target()).expect("render");
    let reference = target.read_back(&own).expect("read back");
    drop((renderer, scene, target, own));

    let engine = embed::Engine::new(true).expect("the engine's Vulkan objects");
    let device = engine.glint(true).expect("Glint on the engine's device");
    let mut renderer = Renderer::new(&device).expect("renderer");
    let frame = embed::engine_frame(&device, &mut renderer, &view).expect("the engine's frame");
    let pixels = frame.pixels;
    let (block, same, other) = embed::compare(&pixels, &reference);
    assert_eq!(block, (embed::BLOCK * embed::BLOCK) as usize, "the engine's pass is not on top");
    assert_eq!(same, other, "Glint's pixels differ from its own device's render");
    common::assert_validation_clean(&device);
    drop((renderer, device));
    engine.destroy();
}

#[path = "../examples/dynamic.rs"]
mod dynamic;

#[test]
fn dynamic_example_frames_equal_a_scene_uploaded_with_the_final_transforms() {
    let device = common::gpu();
    let report = dynamic::run(&device, 3000, 12).expect("the example runs");
    println!(
        "3000 objects: update {:.3} ms, frame {:.1} ms; {} draw calls, {} drawn, {} culled",
        report.update_ms, report.frame_ms, report.draw_calls, report.objects, report.culled
    );
    assert_eq!(report.objects + report.culled, 3000, "removals and additions keep the count");
    assert!(report.draw_calls * 10 < report.objects, "{} draw calls for {} objects", report.draw_calls, report.objects);
    // The same instances, uploaded where the last frame put them, render the same image.
    let mut renderer = Renderer::new(&device).expect("renderer");
    let scene = renderer.upload(&report.final_scene).expect("upload");
    let target = OffscreenTarget::new(&device, dynamic::SIZE, dynamic::SIZE).expect("target");
    let (camera, lights) = dynamic::view();
    let settings = glint::FrameSettings { msaa: 1, ..Default::default() };
    renderer.render(&scene, &camera, &lights, &settings, &target.target()).expect("render");
    assert!(
        target.read_back(&device).expect("read back") == report.pixels,
        "the edited scene differs from the uploaded one"
    );
    common::assert_validation_clean(&device);
}
