//! `gpu::Error`: everything the Vulkan layer and the renderer can fail with, as variants a
//! caller can match. Install hints and environment variables belong to the program
//! (`glint`'s main.rs adds them), not to these messages.

use ash::vk;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("the Vulkan loader could not be opened ({0})")]
    Loader(String),
    #[error("{context} failed: {result}")]
    Vulkan { context: &'static str, result: vk::Result },
    /// VK_ERROR_DEVICE_LOST: the device must be recreated.
    #[error("the Vulkan device was lost ({context})")]
    DeviceLost { context: &'static str },
    /// VK_ERROR_OUT_OF_HOST_MEMORY or VK_ERROR_OUT_OF_DEVICE_MEMORY.
    #[error("out of {} memory ({context})", if *.device { "GPU" } else { "host" })]
    OutOfMemory { context: &'static str, device: bool },
    #[error("allocating GPU memory for '{name}' failed: {source}")]
    Allocation {
        name: String,
        #[source]
        source: gpu_allocator::AllocationError,
    },
    #[error("no Vulkan 1.3 device with dynamic rendering, synchronization2 and timeline semaphores was found")]
    NoSuitableDevice,
    /// `DeviceDesc::preferred_name` matched no usable device.
    #[error("no usable Vulkan device is called {wanted:?} (available: {available})")]
    DeviceNotFound { wanted: String, available: String },
    #[error("the Khronos validation layer (VK_LAYER_KHRONOS_validation) is not installed")]
    ValidationLayerMissing,
    #[error("shader '{0}' is not valid SPIR-V")]
    InvalidShader(&'static str),
    /// `FrameSettings::msaa` is not a sample count of the device (`Renderer::supported_sample_count`).
    #[error("{requested}x MSAA is not supported by this device")]
    UnsupportedSampleCount { requested: u32 },
    #[error("{count} lights exceed the limit of {max} per frame")]
    TooManyLights { count: usize, max: usize },
    /// A handle of a live scene that names nothing in it (removed, or from another scene).
    #[error("the {kind} handle names nothing in this scene (removed, or from another scene)")]
    InvalidHandle { kind: &'static str },
    /// Removing a mesh, material or texture that instances or materials still use.
    #[error("the {kind} is still used by {users} {user_kind}(s)")]
    InUse { kind: &'static str, users: usize, user_kind: &'static str },
    #[error("{0}")]
    Unsupported(String),
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A failed Vulkan call: device loss and memory exhaustion get their own variants.
    pub fn from_vk(context: &'static str, result: vk::Result) -> Self {
        match result {
            vk::Result::ERROR_DEVICE_LOST => Error::DeviceLost { context },
            vk::Result::ERROR_OUT_OF_HOST_MEMORY => Error::OutOfMemory { context, device: false },
            vk::Result::ERROR_OUT_OF_DEVICE_MEMORY => Error::OutOfMemory { context, device: true },
            _ => Error::Vulkan { context, result },
        }
    }
}

/// Attaches the name of the failing Vulkan call to a `vk::Result`.
pub(crate) trait VkContext<T> {
    fn context(self, context: &'static str) -> Result<T>;
}

impl<T> VkContext<T> for std::result::Result<T, vk::Result> {
    fn context(self, context: &'static str) -> Result<T> {
        self.map_err(|result| Error::from_vk(context, result))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lost_devices_and_exhausted_memory_are_their_own_variants() {
        assert!(matches!(Error::from_vk("vkQueueSubmit2", vk::Result::ERROR_DEVICE_LOST), Error::DeviceLost { .. }));
        let oom = Error::from_vk("vkAllocateMemory", vk::Result::ERROR_OUT_OF_DEVICE_MEMORY);
        assert!(matches!(oom, Error::OutOfMemory { device: true, .. }), "{oom}");
        assert_eq!(oom.to_string(), "out of GPU memory (vkAllocateMemory)");
        assert!(matches!(Error::from_vk("x", vk::Result::ERROR_UNKNOWN), Error::Vulkan { .. }));
    }
}
