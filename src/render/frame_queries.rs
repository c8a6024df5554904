//! What a caller asks the `Renderer` between frames: the last frame's statistics and timings,
//! waiting for the frames in flight, and forcing cached work (shadow maps, ambient occlusion)
//! to be done again; and how a frame takes its slot and submits it.

use super::{FrameStats, Renderer};
use ash::vk;

use crate::gpu::{FrameTiming, Result, FRAMES_IN_FLIGHT};

impl Renderer {
    /// Makes the next frame render its shadow maps again, whatever changed (for a caller that
    /// edits what Glint cannot see, and for benchmarks).
    pub fn invalidate_shadows(&mut self) {
        self.shadows.invalidate();
    }

    /// Makes the next frame compute its ambient occlusion again, whatever changed (for
    /// benchmarks, and a caller that edits what Glint cannot see).
    pub fn invalidate_ambient_occlusion(&mut self) {
        self.ambient_occlusion.invalidate();
    }

    /// Draw calls and culled draws of the last frame recorded.
    pub fn frame_stats(&self) -> FrameStats {
        self.last_frame
    }

    /// CPU time of recording the last frame, ms: culling, batching, per-frame constants and
    /// command recording, without waiting for the GPU or submitting.
    pub fn last_record_ms(&self) -> f64 {
        self.last_record_ms
    }

    /// GPU times (ms) of the frames that completed since the last call, without waiting.
    pub fn take_gpu_times(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.gpu_timings).into_iter().map(|t| t.total_ms).collect()
    }

    /// Waits for every frame in flight and returns the GPU time of each completed frame since
    /// the last call, in submission order.
    pub fn finish(&mut self) -> Result<Vec<f64>> {
        Ok(self.finish_timings()?.into_iter().map(|t| t.total_ms).collect())
    }

    /// As `finish`, with each frame's time pass by pass (scene updates, shadow maps, depth
    /// pre-pass, GTAO's depth, GTAO, its denoise, forward, tone map, in the order they ran).
    pub fn finish_timings(&mut self) -> Result<Vec<FrameTiming>> {
        let start = self.frame_index;
        for i in 0..FRAMES_IN_FLIGHT {
            let slot = &mut self.slots[(start + i) % FRAMES_IN_FLIGHT];
            slot.finish(&self.device)?;
            self.gpu_timings.extend(slot.last_gpu_timing.take());
        }
        Ok(std::mem::take(&mut self.gpu_timings))
    }

    /// Takes the next frame slot (waiting for its previous frame) and starts its command buffer.
    pub(super) fn begin_slot(&mut self) -> Result<(usize, vk::CommandBuffer)> {
        let index = self.frame_index % FRAMES_IN_FLIGHT;
        self.frame_index += 1;
        self.retired[index].clear();
        self.retired_shadow_maps[index].clear();
        let slot = &mut self.slots[index];
        let cmd = slot.begin(&self.device)?;
        self.gpu_timings.extend(slot.last_gpu_timing.take());
        Ok((index, cmd))
    }

    /// Ends and submits the slot's command buffer; returns its timeline value.
    pub(super) fn submit_slot(
        &mut self,
        index: usize,
        waits: &[vk::SemaphoreSubmitInfo<'_>],
        signals: &[vk::SemaphoreSubmitInfo<'_>],
    ) -> Result<u64> {
        let slot = &mut self.slots[index];
        let cmd = slot.commands.end()?;
        slot.submitted = self.device.submit(&[cmd], waits, signals)?;
        Ok(slot.submitted)
    }
}
