//! Deferred destruction: a dropped Vulkan object waits here until the GPU has finished every
//! submission that could still use it (kajiya's PendingResourceReleases, applied to all types).

use ash::vk;
use gpu_allocator::vulkan::{Allocation, Allocator};

/// A raw Vulkan object whose owner has been dropped.
pub(crate) enum Garbage {
    Buffer(vk::Buffer, Allocation),
    Image(vk::Image, Allocation),
    ImageView(vk::ImageView),
    Sampler(vk::Sampler),
    Pipeline(vk::Pipeline),
    PipelineLayout(vk::PipelineLayout),
    DescriptorSetLayout(vk::DescriptorSetLayout),
    DescriptorPool(vk::DescriptorPool),
    CommandPool(vk::CommandPool),
    QueryPool(vk::QueryPool),
}

impl Garbage {
    /// # Safety
    /// The GPU must have finished all work referencing the object.
    pub(crate) unsafe fn destroy(self, device: &ash::Device, allocator: &mut Allocator) {
        // SAFETY: guaranteed by the caller; each handle is destroyed exactly once because the
        // Garbage value is consumed.
        unsafe {
            match self {
                Garbage::Buffer(raw, allocation) => {
                    device.destroy_buffer(raw, None);
                    free(allocator, allocation);
                }
                Garbage::Image(raw, allocation) => {
                    device.destroy_image(raw, None);
                    free(allocator, allocation);
                }
                Garbage::ImageView(raw) => device.destroy_image_view(raw, None),
                Garbage::Sampler(raw) => device.destroy_sampler(raw, None),
                Garbage::Pipeline(raw) => device.destroy_pipeline(raw, None),
                Garbage::PipelineLayout(raw) => device.destroy_pipeline_layout(raw, None),
                Garbage::DescriptorSetLayout(raw) => device.destroy_descriptor_set_layout(raw, None),
                Garbage::DescriptorPool(raw) => device.destroy_descriptor_pool(raw, None),
                Garbage::CommandPool(raw) => device.destroy_command_pool(raw, None),
                Garbage::QueryPool(raw) => device.destroy_query_pool(raw, None),
            }
        }
    }
}

fn free(allocator: &mut Allocator, allocation: Allocation) {
    if let Err(e) = allocator.free(allocation) {
        log::error!("freeing GPU memory failed: {e}");
    }
}

/// Garbage tagged with the timeline value of the last submission made before it was dropped.
#[derive(Default)]
pub(crate) struct DeletionQueue {
    pending: Vec<(u64, Garbage)>,
}

impl DeletionQueue {
    pub(crate) fn push(&mut self, after_value: u64, garbage: Garbage) {
        self.pending.push((after_value, garbage));
    }

    /// Removes and returns everything whose tag the GPU has reached.
    pub(crate) fn take_completed(&mut self, completed_value: u64) -> Vec<Garbage> {
        let (done, waiting): (Vec<_>, Vec<_>) =
            std::mem::take(&mut self.pending).into_iter().partition(|(tag, _)| *tag <= completed_value);
        self.pending = waiting;
        done.into_iter().map(|(_, garbage)| garbage).collect()
    }

    pub(crate) fn take_all(&mut self) -> Vec<Garbage> {
        std::mem::take(&mut self.pending).into_iter().map(|(_, garbage)| garbage).collect()
    }

    pub(crate) fn len(&self) -> usize {
        self.pending.len()
    }
}
