//! GPU timestamps: a begin/end pair per frame slot.

use std::sync::Arc;

use ash::vk;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};

pub struct TimestampPair {
    pub(crate) raw: vk::QueryPool,
    period_ns: f64,
    device: Arc<Device>,
}

impl TimestampPair {
    pub fn new(device: &Arc<Device>, name: &str) -> Result<Option<Self>> {
        if !device.info.timestamps_supported {
            return Ok(None);
        }
        let info = vk::QueryPoolCreateInfo::default().query_type(vk::QueryType::TIMESTAMP).query_count(2);
        // SAFETY: valid device.
        let raw = unsafe { device.raw.create_query_pool(&info, None) }.context("vkCreateQueryPool")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::QueryPool);
        Ok(Some(Self { raw, period_ns: device.info.timestamp_period_ns as f64, device: device.clone() }))
    }

    /// Resets the pair and writes the first timestamp.
    pub fn begin(&self, cmd: vk::CommandBuffer) {
        // SAFETY: cmd is recording; the pool has two queries.
        unsafe {
            self.device.raw.cmd_reset_query_pool(cmd, self.raw, 0, 2);
            self.device.raw.cmd_write_timestamp2(cmd, vk::PipelineStageFlags2::TOP_OF_PIPE, self.raw, 0);
        }
    }

    pub fn end(&self, cmd: vk::CommandBuffer) {
        // SAFETY: cmd is recording and `begin` was recorded before.
        unsafe { self.device.raw.cmd_write_timestamp2(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, self.raw, 1) };
    }

    /// Milliseconds between the two timestamps of a completed submission.
    pub fn read_ms(&self) -> Result<f64> {
        let mut ticks = [0u64; 2];
        // SAFETY: the submission that wrote both queries has completed (caller waited on it).
        unsafe { self.device.raw.get_query_pool_results(self.raw, 0, &mut ticks, vk::QueryResultFlags::TYPE_64) }
            .context("vkGetQueryPoolResults")?;
        Ok(ticks[1].saturating_sub(ticks[0]) as f64 * self.period_ns / 1e6)
    }
}

impl Drop for TimestampPair {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::QueryPool, Garbage::QueryPool(self.raw));
    }
}
