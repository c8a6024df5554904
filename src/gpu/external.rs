//! Bring your own device: Glint on a VkInstance/VkDevice an engine created (the way wgpu-hal's
//! `device_from_raw` and Filament's `VulkanSharedContext` take them).

use std::sync::Arc;

use ash::vk;

use super::device::{Device, DeviceParts};
use super::error::Result;
use super::instance::Instance;

/// The caller's Vulkan objects, handed to `Device::from_raw`.
pub struct ExternalDevice {
    /// The loader entry the instance was created from.
    pub entry: ash::Entry,
    /// The caller's instance (API version 1.3 or later), created from `entry`; Glint never destroys it.
    pub instance: ash::Instance,
    /// The Vulkan 1.3 physical device `device` was created on.
    pub physical_device: vk::PhysicalDevice,
    /// The caller's logical device, with the features `Device::from_raw` requires; Glint never destroys it.
    pub device: ash::Device,
    /// A family with GRAPHICS and COMPUTE (transfers go through it too).
    pub queue_family: u32,
    /// The queue of `queue_family` Glint submits to.
    pub queue: vk::Queue,
    /// VK_EXT_debug_utils is enabled on the instance: Glint names its objects.
    pub debug_utils: bool,
    /// With `debug_utils`: Glint also registers its own messenger and counts validation errors
    /// and warnings (`Device::validation_counters`); it removes the messenger when dropped.
    pub count_validation_messages: bool,
    /// The device was created with the samplerAnisotropy feature enabled.
    pub sampler_anisotropy: bool,
}

impl Device {
    /// Glint on the caller's device. Glint creates and destroys only its own objects (memory,
    /// images, buffers, pipelines, a timeline semaphore, and a debug messenger if asked for);
    /// dropping the last `Arc<Device>` waits for Glint's own submissions, not for the whole
    /// device, and leaves the instance and device alive.
    ///
    /// # Safety
    /// - `instance` was created from `entry` with API version 1.3 or later, `device` from
    ///   `instance` on `physical_device`, a Vulkan 1.3 device;
    /// - the device was created with `timelineSemaphore` (Vulkan 1.2 features) and
    ///   `dynamicRendering`, `synchronization2` and `maintenance4` (Vulkan 1.3 features) enabled,
    ///   `samplerAnisotropy` exactly when `sampler_anisotropy` says so, and VK_KHR_swapchain if
    ///   Glint's swapchain module is used;
    /// - `queue` was obtained from `device` for `queue_family`, which supports graphics and
    ///   compute;
    /// - while a Glint call that submits work runs, no other thread uses `queue` (Vulkan's
    ///   external synchronization rule for vkQueueSubmit);
    /// - the instance and device outlive every Glint object made from the returned device,
    ///   and the caller destroys them only after dropping those.
    pub unsafe fn from_raw(external: ExternalDevice) -> Result<Arc<Device>> {
        // SAFETY: the caller guarantees the instance's origin and lifetime and debug_utils.
        let instance = unsafe {
            Instance::from_raw(
                external.entry,
                external.instance,
                external.debug_utils,
                external.count_validation_messages,
            )
        }?;
        // SAFETY: plain query on the caller's physical device.
        let properties = unsafe { instance.raw.get_physical_device_properties(external.physical_device) };
        let name = properties.device_name_as_c_str().unwrap_or(c"unknown").to_string_lossy().into_owned();
        let parts = DeviceParts {
            raw: external.device,
            physical: external.physical_device,
            queue_family: external.queue_family,
            queue: external.queue,
            name,
            device_type: properties.device_type,
            sampler_anisotropy: external.sampler_anisotropy,
            packed_storage: false,
            owned: false,
        };
        // SAFETY: the caller guarantees the device's features, origin and queue.
        unsafe { Device::assemble(instance, parts) }
    }
}
