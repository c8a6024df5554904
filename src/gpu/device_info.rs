//! `DeviceInfo`: what Glint learnt about its device when it opened it.

use ash::vk;

/// What the renderer needs to know about the chosen device.
#[derive(Clone, Debug)]
pub struct DeviceInfo {
    /// The device name the driver reports (`VkPhysicalDeviceProperties::deviceName`).
    pub name: String,
    /// Discrete, integrated, virtual or CPU (lavapipe) device.
    pub device_type: vk::PhysicalDeviceType,
    /// Nanoseconds per timestamp-query tick (`timestampPeriod`).
    pub timestamp_period_ns: f32,
    /// Glint's queue family writes timestamps (nonzero `timestampValidBits`), so GPU pass times can be measured.
    pub timestamps_supported: bool,
    /// The largest width or height of a 2D image (`maxImageDimension2D`).
    pub max_image_dimension_2d: u32,
    /// MSAA sample counts supported by both colour and depth framebuffer attachments.
    pub color_sample_counts: vk::SampleCountFlags,
    /// Required alignment in bytes of uniform-buffer binding offsets (`minUniformBufferOffsetAlignment`).
    pub min_uniform_offset_alignment: u64,
    /// Compute shaders may write R8 and R8G8 images, so a texture read for one or two channels
    /// is stored in those alone (off on a caller's device, whose features Glint does not know).
    pub packed_storage: bool,
    /// The largest uniform-buffer binding in bytes (`maxUniformBufferRange`).
    pub max_uniform_buffer_range: u32,
    /// Required alignment in bytes of storage-buffer binding offsets (`minStorageBufferOffsetAlignment`).
    pub min_storage_offset_alignment: u64,
    /// Maximum sampler anisotropy, 0 when the feature is off.
    pub max_anisotropy: u32,
}
