//! Everything that calls `ash`. Knows nothing about PBR or about asset paths.

pub mod barrier;
pub mod buffer;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod command;
mod deletion;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod descriptors;
pub mod device;
mod device_info;
pub mod error;
pub mod external;
mod features;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod format;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod frame;
pub mod huge_pages;
pub mod image;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod instance;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod pipeline;
mod pipeline_cache;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod query;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod sampler;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod shader;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod stream_upload;
pub mod swapchain;
pub mod upload;

pub use ash::vk;
pub use barrier::{Access, ImageBarrier};
pub use buffer::{Buffer, BufferDesc};
pub use device::{Device, DeviceDesc, DeviceInfo};
pub use error::{Error, Result};
pub use external::ExternalDevice;
#[doc(hidden)]
pub use frame::FrameSlot;
pub use frame::FRAMES_IN_FLIGHT;
pub use image::{Image, ImageDesc};
pub use query::FrameTiming;
#[doc(hidden)]
pub use sampler::{Sampler, SamplerDesc};
#[doc(hidden)]
pub use shader::ShaderSource;
