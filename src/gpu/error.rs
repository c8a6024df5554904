//! `gpu::Error`: everything the Vulkan layer and the renderer can fail with, as variants a
//! caller can match. Install hints and environment variables belong to the program
//! (`glint`'s main.rs adds them), not to these messages.

use ash::vk;

/// Everything a `gpu` or renderer call can fail with.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The Vulkan loader library could not be loaded (Vulkan is not installed); no device can be created.
    #[error("the Vulkan loader could not be opened ({0})")]
    Loader(String),
    /// A Vulkan call failed with a result that has no variant of its own: a driver problem or a Glint bug,
    /// not fixed by retrying.
    #[error("{context} failed: {result}")]
    Vulkan {
        /// The Vulkan call that failed (e.g. `vkCreateImage`).
        context: &'static str,
        /// The `VkResult` it returned.
        result: vk::Result,
    },
    /// VK_ERROR_DEVICE_LOST: the device must be recreated.
    #[error("the Vulkan device was lost ({context})")]
    DeviceLost {
        /// The Vulkan call that reported the loss.
        context: &'static str,
    },
    /// VK_ERROR_OUT_OF_HOST_MEMORY or VK_ERROR_OUT_OF_DEVICE_MEMORY.
    #[error("out of {} memory ({context})", if *.device { "GPU" } else { "host" })]
    OutOfMemory {
        /// The Vulkan call that ran out of memory.
        context: &'static str,
        /// True for device (GPU) memory, false for host memory.
        device: bool,
    },
    /// gpu-allocator could not provide memory for a buffer or image (usually GPU memory is exhausted): free
    /// resources or use smaller ones (textures, render size, MSAA) and retry.
    #[error("allocating GPU memory for '{name}' failed: {source}")]
    Allocation {
        /// The debug name of the buffer or image (`allocator` when creating the allocator itself failed).
        name: String,
        /// The allocator's error.
        #[source]
        source: gpu_allocator::AllocationError,
    },
    /// No physical device has Vulkan 1.3 with dynamic rendering, synchronization2, timeline semaphores,
    /// maintenance4 and a graphics+compute queue family.
    #[error("no Vulkan 1.3 device with dynamic rendering, synchronization2 and timeline semaphores was found")]
    NoSuitableDevice,
    /// `DeviceDesc::preferred_name` matched no usable device.
    #[error("no usable Vulkan device is called {wanted:?} (available: {available})")]
    DeviceNotFound {
        /// The requested name substring.
        wanted: String,
        /// The usable devices' names, comma-separated, to choose from.
        available: String,
    },
    /// `DeviceDesc::validation` was set but VK_LAYER_KHRONOS_validation is not installed: install it or turn
    /// validation off.
    #[error("the Khronos validation layer (VK_LAYER_KHRONOS_validation) is not installed")]
    ValidationLayerMissing,
    /// The named embedded shader is not SPIR-V (its length or magic number is wrong): a build problem.
    #[error("shader '{0}' is not valid SPIR-V")]
    InvalidShader(&'static str),
    /// `FrameSettings::msaa` is not a sample count of the device (`Renderer::supported_sample_count`).
    #[error("{requested}x MSAA is not supported by this device")]
    UnsupportedSampleCount {
        /// The requested samples per pixel.
        requested: u32,
    },
    /// A frame was given more lights than the per-frame light buffer holds; nothing was rendered.
    #[error("{count} lights exceed the limit of {max} per frame")]
    TooManyLights {
        /// The number of lights given.
        count: usize,
        /// The most lights a frame can have.
        max: usize,
    },
    /// A handle of a live scene that names nothing in it (removed, or from another scene).
    #[error("the {kind} handle names nothing in this scene (removed, or from another scene)")]
    InvalidHandle {
        /// What the handle was for: `mesh`, `material` or `texture`.
        kind: &'static str,
    },
    /// Removing a mesh, material or texture that instances or materials still use.
    #[error("the {kind} is still used by {users} {user_kind}(s)")]
    InUse {
        /// What was to be removed: `mesh`, `material` or `texture`.
        kind: &'static str,
        /// How many objects still use it.
        users: usize,
        /// What uses it: `instance` or `material`.
        user_kind: &'static str,
    },
    /// Something this device, window, format or call cannot do; the message says what (e.g. no presentable
    /// swapchain format, reading back an unsupported format, a frame slot out of range).
    #[error("{0}")]
    Unsupported(String),
}

/// `std::result::Result` with a `gpu::Error`.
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
