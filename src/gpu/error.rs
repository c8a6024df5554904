//! `gpu::Error`: everything the Vulkan layer can fail with.

use ash::vk;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(
        "the Vulkan loader could not be opened ({0}); install it with `apt-get install libvulkan1 mesa-vulkan-drivers`"
    )]
    Loader(String),
    #[error("{context} failed: {result}")]
    Vulkan { context: &'static str, result: vk::Result },
    #[error("allocating GPU memory for '{name}' failed: {source}")]
    Allocation {
        name: String,
        #[source]
        source: gpu_allocator::AllocationError,
    },
    #[error(
        "no Vulkan 1.3 device with dynamic rendering, synchronization2 and timeline semaphores was found; install Mesa lavapipe for a CPU device with `apt-get install mesa-vulkan-drivers`"
    )]
    NoSuitableDevice,
    #[error("GLINT_DEVICE={wanted:?} matches none of the usable Vulkan devices ({available})")]
    DeviceNotFound { wanted: String, available: String },
    #[error(
        "GLINT_VALIDATION=1 asks for the Khronos validation layer, but it is not installed; install it with `apt-get install vulkan-validationlayers`"
    )]
    ValidationLayerMissing,
    #[error("shader '{0}' is not valid SPIR-V")]
    InvalidShader(&'static str),
    #[error("{0}")]
    Unsupported(String),
}

pub type Result<T> = std::result::Result<T, Error>;

/// Attaches the name of the failing Vulkan call to a `vk::Result`.
pub(crate) trait VkContext<T> {
    fn context(self, context: &'static str) -> Result<T>;
}

impl<T> VkContext<T> for std::result::Result<T, vk::Result> {
    fn context(self, context: &'static str) -> Result<T> {
        self.map_err(|result| Error::Vulkan { context, result })
    }
}
