//! `CommandPool`: a pool with one primary command buffer, reset as a whole.

use std::sync::Arc;

use ash::vk;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};

pub struct CommandPool {
    pub(crate) raw: vk::CommandPool,
    pub(crate) buffer: vk::CommandBuffer,
    device: Arc<Device>,
}

impl CommandPool {
    pub fn new(device: &Arc<Device>, name: &str) -> Result<Self> {
        let info = vk::CommandPoolCreateInfo::default()
            .queue_family_index(device.queue_family)
            .flags(vk::CommandPoolCreateFlags::TRANSIENT);
        // SAFETY: valid device.
        let raw = unsafe { device.raw.create_command_pool(&info, None) }.context("vkCreateCommandPool")?;
        device.count_created(ObjectKind::CommandPool);
        let alloc = vk::CommandBufferAllocateInfo::default()
            .command_pool(raw)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(1);
        // SAFETY: pool was just created; on failure the pool is queued for destruction.
        let buffer = match unsafe { device.raw.allocate_command_buffers(&alloc) } {
            Ok(buffers) => buffers[0],
            Err(result) => {
                device.defer_destroy(ObjectKind::CommandPool, Garbage::CommandPool(raw));
                return Err(super::Error::from_vk("vkAllocateCommandBuffers", result));
            }
        };
        device.set_name(raw, name);
        device.set_name(buffer, name);
        Ok(Self { raw, buffer, device: device.clone() })
    }

    /// Resets the pool and begins recording its command buffer for one submission.
    ///
    /// # Safety
    /// The previous submission of this pool's command buffer must have completed.
    pub unsafe fn begin(&mut self) -> Result<vk::CommandBuffer> {
        // SAFETY: guaranteed by the caller.
        unsafe {
            self.device
                .raw
                .reset_command_pool(self.raw, vk::CommandPoolResetFlags::empty())
                .context("vkResetCommandPool")?;
            let info = vk::CommandBufferBeginInfo::default().flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
            self.device.raw.begin_command_buffer(self.buffer, &info).context("vkBeginCommandBuffer")?;
        }
        Ok(self.buffer)
    }

    /// The raw pool, for third-party Vulkan code (the viewer's egui painter allocates its
    /// one-time upload command buffers from it).
    pub fn raw(&self) -> vk::CommandPool {
        self.raw
    }

    pub fn end(&self) -> Result<vk::CommandBuffer> {
        // SAFETY: the buffer is in the recording state (begin was called).
        unsafe { self.device.raw.end_command_buffer(self.buffer) }.context("vkEndCommandBuffer")?;
        Ok(self.buffer)
    }
}

impl Drop for CommandPool {
    fn drop(&mut self) {
        // Destroying the pool frees its command buffer.
        self.device.defer_destroy(ObjectKind::CommandPool, Garbage::CommandPool(self.raw));
    }
}

/// Records commands into a fresh pool, submits them and waits for their own timeline value
/// (startup uploads and read-backs; never used per frame).
pub fn submit_and_wait(
    device: &Arc<Device>,
    name: &str,
    record: impl FnOnce(vk::CommandBuffer) -> Result<()>,
) -> Result<()> {
    let mut pool = CommandPool::new(device, name)?;
    // SAFETY: the pool is new, so nothing of it is pending.
    let cmd = unsafe { pool.begin()? };
    record(cmd)?;
    pool.end()?;
    let value = device.submit(&[cmd], &[], &[])?;
    device.wait_for(value)
}
