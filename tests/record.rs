//! Recording into the caller's frame on Glint's own device, with a renderer that has just
//! submitted frames itself (so `record` must wait for Glint's own use of the slot): the caller
//! (examples/embed.rs's `engine_frame`) owns the pool, command buffer and fence, records Glint's
//! passes and then its own 8×8 block into its image. Glint's pixels equal `Renderer::render` of
//! the same view; the caller's block sits on top.

mod common;

#[path = "../examples/embed.rs"]
mod embed;

use glint::{FrameView, OffscreenTarget, Renderer};

#[test]
fn glint_records_into_the_callers_command_buffer_and_the_caller_draws_after_it() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let (camera, lights, settings) = embed::demo_view();
    let view = FrameView { camera: &camera, lights: &lights, settings: &settings };

    // Glint's own submissions first (both slots): the reference.
    let scene = renderer.upload(&glint::scene::demo::demo_scene()).expect("upload");
    let reference_target = OffscreenTarget::new(&device, embed::SIZE, embed::SIZE).expect("target");
    for _ in 0..2 {
        renderer.render(&scene, &camera, &lights, &settings, &reference_target.target()).expect("render");
    }
    let reference = reference_target.read_back(&device).expect("read back");

    let frame = embed::engine_frame(&device, &mut renderer, &view).expect("the caller's frame");
    let pixels = frame.pixels;
    let (inside, outside_equal, outside) = embed::compare(&pixels, &reference);
    println!(
        "caller's block: {inside} of {} pixels; Glint's pixels equal render(): {outside_equal} of {outside}",
        embed::BLOCK * embed::BLOCK
    );
    assert_eq!(inside, (embed::BLOCK * embed::BLOCK) as usize, "the caller's pass is not on top");
    assert_eq!(outside_equal, outside, "Glint's recorded frame differs from render()");
    let lit = reference.chunks_exact(4).filter(|p| p[3] == 255 && p[..3].iter().any(|&c| c > 20)).count();
    assert!(lit > (embed::SIZE * embed::SIZE / 10) as usize, "the reference is nearly empty ({lit} lit pixels)");
    drop((reference_target, scene, renderer));
    common::assert_validation_clean(&device);
}
