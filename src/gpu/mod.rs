//! Everything that calls `ash`. Knows nothing about PBR or about asset paths.

pub mod barrier;
pub mod buffer;
pub mod command;
mod deletion;
pub mod descriptors;
pub mod device;
pub mod error;
pub mod external;
pub mod format;
pub mod frame;
pub mod image;
pub mod instance;
pub mod pipeline;
pub mod query;
pub mod sampler;
pub mod shader;
pub mod swapchain;
pub mod upload;

pub use ash::vk;
pub use barrier::{Access, ImageBarrier};
pub use buffer::{Buffer, BufferDesc};
pub use device::{Device, DeviceDesc, DeviceInfo};
pub use error::{Error, Result};
pub use external::ExternalDevice;
pub use frame::{FrameSlot, FRAMES_IN_FLIGHT};
pub use image::{Image, ImageDesc};
pub use sampler::{Sampler, SamplerDesc};
pub use shader::ShaderSource;
