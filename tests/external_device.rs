//! Bring your own device: the test creates its VkInstance and VkDevice with ash (validation
//! layer and its own message counter on), hands them to `Device::from_raw`, renders, drops
//! everything of Glint's, and then finds its device alive, idle and clean. The image equals the
//! one Glint renders on a device it created itself.

mod common;

use std::ffi::{c_void, CStr};
use std::sync::atomic::{AtomicU32, Ordering};

use ash::vk;
use glam::Vec3;
use glint::gpu::{Device, ExternalDevice};
use glint::{FrameSettings, OffscreenTarget, Renderer};

/// Validation warnings and errors seen by the test's own messenger.
static CALLER_MESSAGES: AtomicU32 = AtomicU32::new(0);

unsafe extern "system" fn count(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    _kind: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    _user: *mut c_void,
) -> vk::Bool32 {
    CALLER_MESSAGES.fetch_add(1, Ordering::Relaxed);
    // SAFETY: the layer passes a valid message for the duration of the call.
    let message = unsafe { CStr::from_ptr((*data).p_message) }.to_string_lossy();
    eprintln!("caller's messenger {severity:?}: {message}");
    vk::FALSE
}

/// 64×64 of the demo scene on `device`, as RGBA8.
fn render_demo(device: &std::sync::Arc<Device>) -> Vec<u8> {
    let mut renderer = Renderer::new(device).expect("renderer");
    let scene = glint::scene::demo::demo_scene();
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let target = OffscreenTarget::new(device, 64, 64).expect("target");
    let camera = glint::Camera::framing(&scene.bounds(), 20.0, 70.0, 45f32.to_radians(), 1.0);
    let lights = [glint::Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0)];
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()).expect("render");
    target.read_back(device).expect("read back")
}

#[test]
fn glint_renders_on_the_callers_device_and_leaves_it_alive() {
    // Glint's own device first: the reference image.
    let own = common::gpu();
    let expected = render_demo(&own);
    drop(own);
    let lit = expected.chunks_exact(4).filter(|p| p[3] == 255 && p[..3].iter().any(|&c| c > 20)).count();
    assert!(lit > 64 * 64 / 10, "the reference render is nearly empty ({lit} lit pixels)");

    // SAFETY: the loader outlives everything created from it (dropped at the end).
    let entry = unsafe { ash::Entry::load() }.expect("Vulkan loader");
    let layers = [c"VK_LAYER_KHRONOS_validation".as_ptr()];
    let extensions = [ash::ext::debug_utils::NAME.as_ptr()];
    let app = vk::ApplicationInfo::default().application_name(c"engine").api_version(vk::API_VERSION_1_3);
    let info = vk::InstanceCreateInfo::default()
        .application_info(&app)
        .enabled_layer_names(&layers)
        .enabled_extension_names(&extensions);
    // SAFETY: the create info points at locals alive across the call.
    let instance = unsafe { entry.create_instance(&info, None) }.expect("the caller's instance");
    let debug = ash::ext::debug_utils::Instance::new(&entry, &instance);
    let messenger_info = vk::DebugUtilsMessengerCreateInfoEXT::default()
        .message_severity(vk::DebugUtilsMessageSeverityFlagsEXT::WARNING | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR)
        .message_type(vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE)
        .pfn_user_callback(Some(count));
    // SAFETY: valid instance with debug utils enabled.
    let messenger = unsafe { debug.create_debug_utils_messenger(&messenger_info, None) }.expect("messenger");

    // The first Vulkan 1.3 device with a graphics + compute family (lavapipe here).
    // SAFETY: plain queries on the caller's instance.
    let (physical, family) = unsafe { instance.enumerate_physical_devices() }
        .expect("physical devices")
        .into_iter()
        .filter(|&p| unsafe { instance.get_physical_device_properties(p) }.api_version >= vk::API_VERSION_1_3)
        .find_map(|p| {
            let families = unsafe { instance.get_physical_device_queue_family_properties(p) };
            let family = families
                .iter()
                .position(|f| f.queue_flags.contains(vk::QueueFlags::GRAPHICS | vk::QueueFlags::COMPUTE))?;
            Some((p, family as u32))
        })
        .expect("a Vulkan 1.3 device");
    let anisotropy = unsafe { instance.get_physical_device_features(physical) }.sampler_anisotropy == vk::TRUE;
    let priorities = [1.0f32];
    let queues = [vk::DeviceQueueCreateInfo::default().queue_family_index(family).queue_priorities(&priorities)];
    let features = vk::PhysicalDeviceFeatures::default().sampler_anisotropy(anisotropy);
    let mut features12 = vk::PhysicalDeviceVulkan12Features::default().timeline_semaphore(true);
    let mut features13 =
        vk::PhysicalDeviceVulkan13Features::default().dynamic_rendering(true).synchronization2(true).maintenance4(true);
    let device_info = vk::DeviceCreateInfo::default()
        .queue_create_infos(&queues)
        .enabled_features(&features)
        .push_next(&mut features12)
        .push_next(&mut features13);
    // SAFETY: physical comes from this instance; the info points at live locals.
    let device = unsafe { instance.create_device(physical, &device_info, None) }.expect("the caller's device");
    // SAFETY: queue 0 of `family` was requested above.
    let queue = unsafe { device.get_device_queue(family, 0) };

    let external = ExternalDevice {
        entry: entry.clone(),
        instance: instance.clone(),
        physical_device: physical,
        device: device.clone(),
        queue_family: family,
        queue,
        debug_utils: true,
        count_validation_messages: true,
        sampler_anisotropy: anisotropy,
    };
    // SAFETY: created above with Vulkan 1.3 and the required features; both outlive `glint`.
    let glint = unsafe { Device::from_raw(external) }.expect("Glint on the caller's device");
    let image = render_demo(&glint);
    common::assert_validation_clean(&glint);
    assert_eq!(glint.live_objects(), 0, "Glint objects still alive after the renderer was dropped");
    assert_eq!(std::sync::Arc::strong_count(&glint), 1);
    drop(glint);
    assert!(image == expected, "the render on the caller's device differs from Glint's own device");

    // The caller's device is alive and usable: a buffer round trip and an idle wait.
    let buffer_info = vk::BufferCreateInfo::default().size(256).usage(vk::BufferUsageFlags::TRANSFER_DST);
    // SAFETY: valid device; the buffer is destroyed right away and was never bound or used.
    unsafe {
        let buffer = device.create_buffer(&buffer_info, None).expect("the caller's device still works");
        device.destroy_buffer(buffer, None);
        device.device_wait_idle().expect("the caller's device is not lost");
        device.destroy_device(None);
        debug.destroy_debug_utils_messenger(messenger, None);
        instance.destroy_instance(None);
    }
    assert_eq!(CALLER_MESSAGES.load(Ordering::Relaxed), 0, "validation messages on the caller's instance");
}
