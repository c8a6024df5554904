//! `Renderer::prepare` creates a frame's forward pipelines ahead of it (AlphaBlendModeTest:
//! opaque, masked and blended materials, so several variants): the frame then creates only
//! what its other passes need, a renderer that did not prepare creates both in its first frame,
//! and the two draw the same pixels. `Renderer::plan_pipelines`, from the scene before its
//! upload, plans the same pipelines, and creating them while another thread uploads the scene
//! leaves the frame nothing else to create.

mod common;

use glint::{Camera, FrameSettings, FrameView, Light, OffscreenTarget, Renderer};

const SIZE: u32 = 96;
const EXTENT: ash::vk::Extent2D = ash::vk::Extent2D { width: SIZE, height: SIZE };

/// Pipelines created by the device while `f` runs.
fn created(device: &glint::gpu::Device, f: impl FnOnce()) -> u64 {
    let before = device.pipelines_created();
    f();
    device.pipelines_created() - before
}

/// AlphaBlendModeTest framed, under one directional light, at one sample per pixel.
struct Frame {
    cpu: glint::Scene,
    camera: Camera,
    lights: Vec<Light>,
    settings: FrameSettings,
}

fn frame() -> Frame {
    let path = common::assets().join("models/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
    let cpu = glint::scene::gltf::load(&path).expect("AlphaBlendModeTest").scene;
    let camera = Camera::framing(&cpu.bounds(), 0.0, 90.0, 45f32.to_radians(), 1.0);
    let lights = vec![Light::directional(glam::Vec3::new(-0.3, -0.6, -1.0), glam::Vec3::ONE, 3.0)];
    Frame { cpu, camera, lights, settings: FrameSettings { msaa: 1, ..Default::default() } }
}

/// A new renderer with the frame's scene uploaded.
fn uploaded(device: &std::sync::Arc<glint::gpu::Device>, frame: &Frame) -> (Renderer, glint::GpuScene) {
    let renderer = Renderer::new(device).expect("renderer");
    let scene = renderer.upload(&frame.cpu).expect("upload");
    (renderer, scene)
}

/// Draws the frame into a new SIZE² target: the pipelines the frame created and its pixels.
fn draw(renderer: &mut Renderer, scene: &glint::GpuScene, frame: &Frame) -> (u64, Vec<u8>) {
    let device = renderer.device().clone();
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let Frame { camera, lights, settings, .. } = frame;
    let created = created(&device, || {
        renderer.render(scene, camera, lights, settings, &target.target()).expect("render");
    });
    (created, target.read_back(&device).expect("read back"))
}

#[test]
fn prepare_creates_the_frames_forward_pipelines_ahead_of_it() {
    let device = common::gpu();
    let frame = frame();
    let view = FrameView { camera: &frame.camera, lights: &frame.lights, settings: &frame.settings };

    let (mut prepared, scene) = uploaded(&device, &frame);
    let by_prepare = created(&device, || prepared.prepare(&scene, &view, EXTENT).expect("prepare"));
    let again = created(&device, || prepared.prepare(&scene, &view, EXTENT).expect("prepare again"));
    let (by_prepared_frame, image) = draw(&mut prepared, &scene, &frame);

    let (mut unprepared, scene_b) = uploaded(&device, &frame);
    let (by_unprepared_frame, image_b) = draw(&mut unprepared, &scene_b, &frame);

    println!(
        "pipelines: prepare {by_prepare} (again {again}), then its frame {by_prepared_frame}; \
         a first frame without prepare {by_unprepared_frame}"
    );
    assert!(by_prepare >= 3, "prepare created {by_prepare} pipelines for opaque, masked and blended materials");
    assert_eq!(again, 0, "a second prepare of the same frame created pipelines");
    assert_eq!(
        by_prepared_frame + by_prepare,
        by_unprepared_frame,
        "prepare did not cover the frame's forward pipelines"
    );
    assert!(image == image_b, "the prepared renderer drew other pixels");
    let covered = image.chunks_exact(4).filter(|p| p[3] > 0).count();
    assert!(covered > (SIZE * SIZE / 10) as usize, "the frame is nearly empty ({covered} covered pixels)");
    drop((scene, scene_b, prepared, unprepared));
    common::assert_validation_clean(&device);
}

#[test]
fn a_plan_from_the_scene_before_its_upload_covers_the_frame() {
    let device = common::gpu();
    let frame = frame();
    let view = FrameView { camera: &frame.camera, lights: &frame.lights, settings: &frame.settings };

    // The reference: prepared from the uploaded scene.
    let (mut reference, scene_ref) = uploaded(&device, &frame);
    let by_prepare = created(&device, || reference.prepare(&scene_ref, &view, EXTENT).expect("prepare"));

    let mut planned = Renderer::new(&device).expect("renderer");
    let plan = planned.plan_pipelines(&frame.cpu, &view, EXTENT).expect("plan");
    let uploader = planned.uploader();
    let mut scene = None;
    let by_plan = created(&device, || {
        std::thread::scope(|s| {
            let upload = s.spawn(|| uploader.upload(&frame.cpu).expect("upload"));
            planned.prepare_planned(&plan).expect("prepare the plan");
            scene = Some(upload.join().expect("upload thread"));
        })
    });
    let scene = scene.expect("uploaded");
    let again = created(&device, || planned.prepare(&scene, &view, EXTENT).expect("prepare after the plan"));
    let (by_frame, image) = draw(&mut planned, &scene, &frame);
    let (by_reference_frame, image_ref) = draw(&mut reference, &scene_ref, &frame);

    println!(
        "pipelines: prepare {by_prepare}, then its frame {by_reference_frame}; plan and upload \
         {by_plan} (the upload's mip generator among them), prepare after it {again}, its frame {by_frame}"
    );
    assert!(by_plan >= by_prepare, "the plan and upload created {by_plan} pipelines, prepare alone {by_prepare}");
    assert_eq!(by_frame, by_reference_frame, "the planned frame created other pipelines than a prepared one");
    assert_eq!(again, 0, "prepare after the plan created pipelines the plan missed");
    assert!(image == image_ref, "the planned renderer drew other pixels");
    drop((scene, scene_ref, planned, reference));
    common::assert_validation_clean(&device);
}
