//! Glint inside an engine that owns Vulkan: the engine creates the instance, device, command
//! pool, image and fence with ash, hands the device to Glint (`Device::from_raw`), records
//! Glint's frame into its own command buffer (`Renderer::record`), records its own pass after
//! it (here: an 8×8 block copied into the image), submits, and reads the image back, with the
//! scene's depth Glint left in the engine's depth image (for the engine's depth-tested passes).
//!     cargo run --example embed
use std::error::Error;
use std::sync::Arc;

use ash::vk;
use glam::Vec3;
use glint::gpu::barrier::{image_barriers, ImageBarrier};
use glint::gpu::upload::read_back_image;
use glint::gpu::{Access, Buffer, BufferDesc, Device, ExternalDevice, Image, ImageDesc};
use glint::{Camera, FrameSettings, FrameView, Light, OffscreenTarget, RenderTarget, Renderer, SharedDepth};

pub const SIZE: u32 = 64;
/// The engine's block: 8×8 pixels at (4, 4).
pub const BLOCK: u32 = 8;
pub const MAGENTA: [u8; 4] = [255, 0, 255, 255];

/// The engine's Vulkan objects (what an engine already has before it meets Glint).
pub struct Engine {
    pub entry: ash::Entry,
    pub instance: ash::Instance,
    pub physical: vk::PhysicalDevice,
    pub device: ash::Device,
    pub family: u32,
    pub queue: vk::Queue,
}

impl Engine {
    /// A Vulkan 1.3 instance (with the validation layer and VK_EXT_debug_utils when asked) and
    /// a device with the features Glint documents on `Device::from_raw`.
    pub fn new(validation: bool) -> Result<Self, Box<dyn Error>> {
        // SAFETY: the loader stays loaded for as long as `entry` lives.
        let entry = unsafe { ash::Entry::load() }?;
        let layers = if validation { vec![c"VK_LAYER_KHRONOS_validation".as_ptr()] } else { vec![] };
        let extensions = if validation { vec![ash::ext::debug_utils::NAME.as_ptr()] } else { vec![] };
        let app = vk::ApplicationInfo::default().application_name(c"engine").api_version(vk::API_VERSION_1_3);
        let info = vk::InstanceCreateInfo::default()
            .application_info(&app)
            .enabled_layer_names(&layers)
            .enabled_extension_names(&extensions);
        // SAFETY: the create info points at locals alive across the call.
        let instance = unsafe { entry.create_instance(&info, None) }?;
        // SAFETY: plain queries on the new instance.
        let (physical, family) = unsafe { instance.enumerate_physical_devices() }?
            .into_iter()
            .filter(|&p| unsafe { instance.get_physical_device_properties(p) }.api_version >= vk::API_VERSION_1_3)
            .find_map(|p| {
                let families = unsafe { instance.get_physical_device_queue_family_properties(p) };
                let wanted = vk::QueueFlags::GRAPHICS | vk::QueueFlags::COMPUTE;
                families.iter().position(|f| f.queue_flags.contains(wanted)).map(|f| (p, f as u32))
            })
            .ok_or("no Vulkan 1.3 device with a graphics and compute queue")?;
        let priorities = [1.0f32];
        let queues = [vk::DeviceQueueCreateInfo::default().queue_family_index(family).queue_priorities(&priorities)];
        let mut features12 = vk::PhysicalDeviceVulkan12Features::default().timeline_semaphore(true);
        let mut features13 = vk::PhysicalDeviceVulkan13Features::default()
            .dynamic_rendering(true)
            .synchronization2(true)
            .maintenance4(true);
        let info = vk::DeviceCreateInfo::default()
            .queue_create_infos(&queues)
            .push_next(&mut features12)
            .push_next(&mut features13);
        // SAFETY: physical belongs to this instance; the info points at live locals.
        let device = unsafe { instance.create_device(physical, &info, None) }?;
        // SAFETY: queue 0 of `family` was requested above.
        let queue = unsafe { device.get_device_queue(family, 0) };
        Ok(Self { entry, instance, physical, device, family, queue })
    }

    /// Glint on this engine's device (validation messages counted by Glint when enabled).
    pub fn glint(&self, validation: bool) -> Result<Arc<Device>, Box<dyn Error>> {
        let external = ExternalDevice {
            entry: self.entry.clone(),
            instance: self.instance.clone(),
            physical_device: self.physical,
            device: self.device.clone(),
            queue_family: self.family,
            queue: self.queue,
            debug_utils: validation,
            count_validation_messages: validation,
            sampler_anisotropy: false,
        };
        // SAFETY: created by `new` with Vulkan 1.3 and the required features; the engine
        // destroys its device and instance only after Glint's objects are gone.
        Ok(unsafe { Device::from_raw(external) }?)
    }

    /// Destroys the device and instance (after every Glint object is dropped).
    pub fn destroy(self) {
        // SAFETY: nothing created from them is alive any more.
        unsafe {
            self.device.destroy_device(None);
            self.instance.destroy_instance(None);
        }
    }
}

/// What an engine frame leaves: the image (RGBA8) and the depth Glint shared (reverse Z).
pub struct EngineFrame {
    pub pixels: Vec<u8>,
    pub depth: Vec<f32>,
}

/// One engine frame: Glint's passes, then the engine's block, submitted by the engine.
pub fn engine_frame(
    device: &Arc<Device>,
    renderer: &mut Renderer,
    view: &FrameView<'_>,
) -> Result<EngineFrame, Box<dyn Error>> {
    let scene = glint::scene::demo::demo_scene();
    let gpu_scene = renderer.upload(&scene)?;
    let ash = device.ash_device();
    let usage =
        vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC | vk::ImageUsageFlags::TRANSFER_DST;
    let image = Image::new(device, ImageDesc::d2(SIZE, SIZE, OffscreenTarget::FORMAT).usage(usage), "engine image")?;
    let depth_usage = vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC;
    let depth = Image::new(device, ImageDesc::d2(SIZE, SIZE, SharedDepth::FORMAT).usage(depth_usage), "engine depth")?;
    let block = MAGENTA.repeat((BLOCK * BLOCK) as usize);
    let mut staging =
        Buffer::new(device, BufferDesc::host_to_gpu(block.len() as u64, vk::BufferUsageFlags::TRANSFER_SRC), "block")?;
    staging.write(0, &block);
    // SAFETY: the pool, command buffer and fence are destroyed below after the fence wait.
    let pool = unsafe {
        ash.create_command_pool(&vk::CommandPoolCreateInfo::default().queue_family_index(device.queue_family()), None)
    }?;
    let cmd = unsafe {
        ash.allocate_command_buffers(
            &vk::CommandBufferAllocateInfo::default().command_pool(pool).command_buffer_count(1),
        )
    }?[0];
    let fence = unsafe { ash.create_fence(&vk::FenceCreateInfo::default(), None) }?;

    let target = RenderTarget {
        image: image.raw(),
        view: image.view(),
        format: OffscreenTarget::FORMAT,
        extent: image.extent(),
        initial_access: Access::UNDEFINED,
        final_access: Access::TRANSFER_DST,
        // Left as a depth attachment, where the engine's next pass would test against it.
        depth: Some(SharedDepth {
            image: depth.raw(),
            view: depth.view(),
            initial_access: Access::UNDEFINED,
            final_access: Access::DEPTH_ATTACHMENT,
        }),
    };
    // SAFETY: cmd is recorded here and submitted once; every object it uses outlives the wait.
    unsafe {
        ash.begin_command_buffer(cmd, &vk::CommandBufferBeginInfo::default())?;
        renderer.record(cmd, 0, &gpu_scene, view, &target)?;
        let region = vk::BufferImageCopy::default()
            .image_subresource(
                vk::ImageSubresourceLayers::default().aspect_mask(vk::ImageAspectFlags::COLOR).layer_count(1),
            )
            .image_offset(vk::Offset3D { x: 4, y: 4, z: 0 })
            .image_extent(vk::Extent3D { width: BLOCK, height: BLOCK, depth: 1 });
        ash.cmd_copy_buffer_to_image(cmd, staging.raw(), image.raw(), vk::ImageLayout::TRANSFER_DST_OPTIMAL, &[region]);
        image_barriers(device, cmd, &[ImageBarrier::new(&image, Access::TRANSFER_DST, Access::TRANSFER_SRC)]);
        ash.end_command_buffer(cmd)?;
        let submit = vk::SubmitInfo::default().command_buffers(std::slice::from_ref(&cmd));
        device.with_queue(|queue| ash.queue_submit(queue, &[submit], fence))?;
        ash.wait_for_fences(&[fence], true, u64::MAX)?;
        ash.destroy_fence(fence, None);
        ash.destroy_command_pool(pool, None);
    }
    let pixels = read_back_image(device, &image, Access::TRANSFER_SRC)?;
    let depth = read_back_image(device, &depth, Access::DEPTH_ATTACHMENT)?;
    let depth = depth.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
    Ok(EngineFrame { pixels, depth })
}

/// Checks an engine frame against Glint's own `render` of the same view: (block pixels that are
/// the engine's magenta, other pixels equal to `reference`, other pixels).
pub fn compare(pixels: &[u8], reference: &[u8]) -> (usize, usize, usize) {
    let (mut block, mut same, mut other) = (0, 0, 0);
    for (i, (p, r)) in pixels.chunks_exact(4).zip(reference.chunks_exact(4)).enumerate() {
        let (x, y) = (i as u32 % SIZE, i as u32 / SIZE);
        if (4..4 + BLOCK).contains(&x) && (4..4 + BLOCK).contains(&y) {
            block += usize::from(p == MAGENTA);
        } else {
            other += 1;
            same += usize::from(p == r);
        }
    }
    (block, same, other)
}

/// The view both the engine frame and a plain `render` use.
pub fn demo_view() -> (Camera, Vec<Light>, FrameSettings) {
    let scene = glint::scene::demo::demo_scene();
    let camera = Camera::framing(&scene.bounds(), 20.0, 70.0, 45f32.to_radians(), 1.0);
    (
        camera,
        vec![Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0)],
        FrameSettings { msaa: 1, ..Default::default() },
    )
}

#[allow(dead_code)] // the tests call the functions above
fn main() -> Result<(), Box<dyn Error>> {
    let engine = Engine::new(false)?;
    let device = engine.glint(false)?;
    let mut renderer = Renderer::new(&device)?;
    let (camera, lights, settings) = demo_view();
    let frame =
        engine_frame(&device, &mut renderer, &FrameView { camera: &camera, lights: &lights, settings: &settings })?;
    let at = |x: u32, y: u32| &frame.pixels[((y * SIZE + x) * 4) as usize..][..4];
    let centre = (SIZE / 2 * SIZE + SIZE / 2) as usize;
    println!(
        "engine block pixel {:?}, Glint pixel at the centre {:?}, depth there {:.5}",
        at(5, 5),
        at(SIZE / 2, SIZE / 2),
        frame.depth[centre]
    );
    drop((renderer, device));
    engine.destroy();
    Ok(())
}
