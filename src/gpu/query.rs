//! GPU timestamps of one frame slot: the frame's start and end, and marks between its passes,
//! so that a frame's GPU time is also known pass by pass.

use std::sync::{Arc, Mutex, MutexGuard};

use ash::vk;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};

/// Timestamps one frame can write: its start, its end and up to 14 marks between.
const CAPACITY: u32 = 16;

/// A completed frame's GPU time, in milliseconds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameTiming {
    pub total_ms: f64,
    /// The time from the previous mark (or the start) to each mark, named by it, in order;
    /// the time after the last mark is `"other"`.
    pub passes: Vec<(&'static str, f64)>,
}

pub struct FrameTimestamps {
    pub(crate) raw: vk::QueryPool,
    period_ns: f64,
    /// The marks recorded since `begin`, in order (query i + 1 is mark i).
    marks: Mutex<Vec<&'static str>>,
    device: Arc<Device>,
}

impl FrameTimestamps {
    pub fn new(device: &Arc<Device>, name: &str) -> Result<Option<Self>> {
        if !device.info.timestamps_supported {
            return Ok(None);
        }
        let info = vk::QueryPoolCreateInfo::default().query_type(vk::QueryType::TIMESTAMP).query_count(CAPACITY);
        // SAFETY: valid device.
        let raw = unsafe { device.raw.create_query_pool(&info, None) }.context("vkCreateQueryPool")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::QueryPool);
        Ok(Some(Self {
            raw,
            period_ns: device.info.timestamp_period_ns as f64,
            marks: Mutex::new(Vec::new()),
            device: device.clone(),
        }))
    }

    fn marks(&self) -> MutexGuard<'_, Vec<&'static str>> {
        self.marks.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Resets the pool and writes the frame's first timestamp.
    pub fn begin(&self, cmd: vk::CommandBuffer) {
        self.marks().clear();
        // SAFETY: cmd is recording; the pool has CAPACITY queries.
        unsafe {
            self.device.raw.cmd_reset_query_pool(cmd, self.raw, 0, CAPACITY);
            self.device.raw.cmd_write_timestamp2(cmd, vk::PipelineStageFlags2::TOP_OF_PIPE, self.raw, 0);
        }
    }

    /// Marks the end of the work recorded since the previous mark (or `begin`) as `label`'s.
    /// Marks beyond the pool's capacity are dropped (their time goes to the next one).
    pub fn mark(&self, cmd: vk::CommandBuffer, label: &'static str) {
        let mut marks = self.marks();
        if marks.len() as u32 + 2 >= CAPACITY {
            return;
        }
        marks.push(label);
        let query = marks.len() as u32;
        // SAFETY: cmd is recording, `begin` reset the pool, and `query` was not written since.
        unsafe { self.device.raw.cmd_write_timestamp2(cmd, vk::PipelineStageFlags2::ALL_COMMANDS, self.raw, query) };
    }

    /// Writes the frame's last timestamp.
    pub fn end(&self, cmd: vk::CommandBuffer) {
        let query = self.marks().len() as u32 + 1;
        // SAFETY: cmd is recording and `begin` was recorded before.
        unsafe { self.device.raw.cmd_write_timestamp2(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, self.raw, query) };
    }

    /// The frame's times, once the submission that wrote `begin`, the marks and `end` completed.
    pub fn read(&self) -> Result<FrameTiming> {
        let marks = self.marks();
        let mut ticks = vec![0u64; marks.len() + 2];
        // SAFETY: the submission that wrote these queries has completed (caller waited on it).
        unsafe { self.device.raw.get_query_pool_results(self.raw, 0, &mut ticks, vk::QueryResultFlags::TYPE_64) }
            .context("vkGetQueryPoolResults")?;
        let ms = |from: u64, to: u64| to.saturating_sub(from) as f64 * self.period_ns / 1e6;
        let labels = marks.iter().copied().chain(std::iter::once("other"));
        let passes = labels.zip(ticks.windows(2)).map(|(label, pair)| (label, ms(pair[0], pair[1]))).collect();
        Ok(FrameTiming { total_ms: ms(ticks[0], ticks[ticks.len() - 1]), passes })
    }
}

impl Drop for FrameTimestamps {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::QueryPool, Garbage::QueryPool(self.raw));
    }
}
