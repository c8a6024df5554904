//! Recording into the caller's frame: the test owns the command pool, the command buffer, the
//! submission and the fence. Glint records its passes; the test records its own pass after
//! them (a magenta block copied into the target) and reads the target back. Glint's pixels
//! equal `Renderer::render` of the same view, the test's block sits on top.

mod common;

use ash::vk;
use glam::Vec3;
use glint::gpu::barrier::{image_barriers, ImageBarrier};
use glint::gpu::upload::read_back_image;
use glint::gpu::{Access, Buffer, BufferDesc, Image, ImageDesc};
use glint::{Camera, FrameSettings, FrameView, Light, OffscreenTarget, Renderer};

const SIZE: u32 = 64;
const BLOCK: u32 = 8;

#[test]
fn glint_records_into_the_callers_command_buffer_and_the_caller_draws_after_it() {
    let Some(device) = common::gpu() else { return };
    let mut renderer = Renderer::new(&device).expect("renderer");
    let scene = glint::scene::demo::demo_scene();
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let camera = Camera::framing(&scene.bounds(), 20.0, 70.0, 45f32.to_radians(), 1.0);
    let lights = [Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0)];
    let settings = FrameSettings { msaa: 1, ..Default::default() };

    // Glint's own submission first: the reference.
    let reference_target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    renderer.render(&gpu_scene, &camera, &lights, &settings, &reference_target.target()).expect("render");
    let reference = reference_target.read_back(&device).expect("read back");

    // The caller's objects.
    let ash = device.ash_device();
    let pool_info = vk::CommandPoolCreateInfo::default().queue_family_index(device.queue_family());
    // SAFETY: valid device; everything created here is destroyed below after the fence wait.
    let pool = unsafe { ash.create_command_pool(&pool_info, None) }.expect("command pool");
    let allocate = vk::CommandBufferAllocateInfo::default().command_pool(pool).command_buffer_count(1);
    let cmd = unsafe { ash.allocate_command_buffers(&allocate) }.expect("command buffer")[0];
    let fence = unsafe { ash.create_fence(&vk::FenceCreateInfo::default(), None) }.expect("fence");
    let magenta: Vec<u8> = [255u8, 0, 255, 255].repeat((BLOCK * BLOCK) as usize);
    let desc = BufferDesc::host_to_gpu(magenta.len() as u64, vk::BufferUsageFlags::TRANSFER_SRC);
    let mut staging = Buffer::new(&device, desc, "caller's block").expect("buffer");
    staging.write(0, &magenta);

    // The caller's own image (it also copies into it), which Glint leaves ready for the copy.
    let usage =
        vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC | vk::ImageUsageFlags::TRANSFER_DST;
    let image = Image::new(&device, ImageDesc::d2(SIZE, SIZE, OffscreenTarget::FORMAT).usage(usage), "caller's image")
        .expect("image");
    let glint_target = glint::RenderTarget {
        image: image.raw(),
        view: image.view(),
        format: OffscreenTarget::FORMAT,
        extent: image.extent(),
        initial_access: Access::UNDEFINED,
        final_access: Access::TRANSFER_DST,
    };
    let view = FrameView { camera: &camera, lights: &lights, settings: &settings };
    unsafe { ash.begin_command_buffer(cmd, &vk::CommandBufferBeginInfo::default()) }.expect("begin");
    renderer.record(cmd, 0, &gpu_scene, &view, &glint_target).expect("record");
    let region = vk::BufferImageCopy::default()
        .image_subresource(
            vk::ImageSubresourceLayers::default().aspect_mask(vk::ImageAspectFlags::COLOR).layer_count(1),
        )
        .image_offset(vk::Offset3D { x: 4, y: 4, z: 0 })
        .image_extent(vk::Extent3D { width: BLOCK, height: BLOCK, depth: 1 });
    // SAFETY: cmd is recording; the image is in TRANSFER_DST after Glint's passes.
    unsafe {
        ash.cmd_copy_buffer_to_image(cmd, staging.raw(), image.raw(), vk::ImageLayout::TRANSFER_DST_OPTIMAL, &[region])
    };
    let to_read = ImageBarrier::new(&image, Access::TRANSFER_DST, Access::TRANSFER_SRC);
    image_barriers(&device, cmd, &[to_read]);
    unsafe { ash.end_command_buffer(cmd) }.expect("end");
    let submit = vk::SubmitInfo::default().command_buffers(std::slice::from_ref(&cmd));
    // SAFETY: the queue is used under Glint's lock; the fence waits for the submission.
    device.with_queue(|queue| unsafe { ash.queue_submit(queue, &[submit], fence) }).expect("submit");
    unsafe { ash.wait_for_fences(&[fence], true, u64::MAX) }.expect("wait");
    let pixels = read_back_image(&device, &image, Access::TRANSFER_SRC).expect("read back");

    let (mut inside, mut outside_equal, mut outside) = (0, 0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let i = ((y * SIZE + x) * 4) as usize;
            if (4..4 + BLOCK).contains(&x) && (4..4 + BLOCK).contains(&y) {
                inside += usize::from(pixels[i..i + 4] == [255, 0, 255, 255]);
            } else {
                outside += 1;
                outside_equal += usize::from(pixels[i..i + 4] == reference[i..i + 4]);
            }
        }
    }
    println!(
        "caller's block: {inside} of {} pixels; Glint's pixels equal render(): {outside_equal} of {outside}",
        BLOCK * BLOCK
    );
    assert_eq!(inside, (BLOCK * BLOCK) as usize, "the caller's pass is not on top");
    assert_eq!(outside_equal, outside, "Glint's recorded frame differs from render()");
    let lit = reference.chunks_exact(4).filter(|p| p[3] == 255 && p[..3].iter().any(|&c| c > 20)).count();
    assert!(lit > (SIZE * SIZE / 10) as usize, "the reference is nearly empty ({lit} lit pixels)");

    // SAFETY: the fence wait above finished the only submission using these.
    unsafe {
        ash.destroy_fence(fence, None);
        ash.destroy_command_pool(pool, None);
    }
    drop((staging, image, reference_target, gpu_scene, renderer));
    common::assert_validation_clean(&device);
}
