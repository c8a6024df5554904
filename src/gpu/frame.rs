//! `FrameSlot`: what one frame in flight owns — command pool, transient descriptor pool,
//! a linear uniform/storage ring, timestamps, and the timeline value of its last submission.

use std::sync::Arc;

use ash::vk;

use super::buffer::{Buffer, BufferDesc};
use super::command::CommandPool;
use super::descriptors::DescriptorPool;
use super::device::Device;
use super::error::{Error, Result};
use super::query::{FrameTimestamps, FrameTiming};

pub const FRAMES_IN_FLIGHT: usize = 2;

/// Bytes of per-frame constants a slot can hold (camera, lights, …).
const RING_BYTES: u64 = 4 << 20;

pub struct FrameSlot {
    pub commands: CommandPool,
    pub descriptors: DescriptorPool,
    pub ring: FrameRing,
    timestamps: Option<FrameTimestamps>,
    /// Whether the frame being recorded wrote its start timestamp.
    timing: bool,
    /// Whether the recorded submission wrote both timestamps.
    timed: bool,
    /// Timeline value of this slot's last submission (0: never submitted).
    pub submitted: u64,
    /// GPU time of the last completed submission, once read.
    pub last_gpu_timing: Option<FrameTiming>,
}

impl FrameSlot {
    pub fn new(device: &Arc<Device>, index: usize) -> Result<Self> {
        let name = format!("frame slot {index}");
        Ok(Self {
            commands: CommandPool::new(device, &name)?,
            descriptors: DescriptorPool::new(
                device,
                // Frame, tonemap and ambient-occlusion sets, plus one per skinned or morphed draw
                // (6 buffers each).
                256,
                &[
                    (vk::DescriptorType::UNIFORM_BUFFER, 64),
                    (vk::DescriptorType::UNIFORM_BUFFER_DYNAMIC, 16),
                    (vk::DescriptorType::STORAGE_BUFFER, 1536),
                    (vk::DescriptorType::COMBINED_IMAGE_SAMPLER, 64),
                ],
                &format!("{name} descriptors"),
            )?,
            ring: FrameRing::new(device, &format!("{name} ring"))?,
            timestamps: FrameTimestamps::new(device, &format!("{name} timestamps"))?,
            timing: false,
            timed: false,
            submitted: 0,
            last_gpu_timing: None,
        })
    }

    /// Waits until the slot's previous frame is done, reads its GPU time, and resets the
    /// slot for recording. Returns the command buffer, recording.
    pub fn begin(&mut self, device: &Device) -> Result<vk::CommandBuffer> {
        self.finish(device)?;
        self.ring.reset();
        self.timing = false;
        self.timed = false;
        // SAFETY: finish() waited for the last submission that used the pool's sets and
        // command buffer.
        unsafe {
            self.descriptors.reset()?;
            self.commands.begin()
        }
    }

    /// Readies the slot for a frame recorded into a command buffer the caller owns: waits only
    /// for a submission Glint itself made with the slot, and resets the ring and descriptor
    /// pool (the caller guarantees its own previous frame with this slot has completed).
    pub fn begin_external(&mut self, device: &Device) -> Result<()> {
        self.finish(device)?;
        self.ring.reset();
        self.timing = false;
        self.timed = false;
        // SAFETY: Glint's own last submission with the slot is done (finish); the caller
        // guarantees that for the frames it submitted.
        unsafe { self.descriptors.reset() }
    }

    /// Waits for the slot's last submission and records its GPU time.
    pub fn finish(&mut self, device: &Device) -> Result<()> {
        if self.submitted != 0 {
            device.wait_for(self.submitted)?;
            if let (Some(timestamps), true) = (&self.timestamps, self.timed) {
                self.last_gpu_timing = Some(timestamps.read()?);
            }
            self.submitted = 0;
        }
        Ok(())
    }
}

impl FrameSlot {
    /// Records the frame's start timestamp (if the device has timestamps).
    pub fn time_begin(&mut self, cmd: vk::CommandBuffer) {
        if let Some(t) = &self.timestamps {
            t.begin(cmd);
            self.timing = true;
        }
    }

    /// Marks the end of a pass (`label`) in the frame's timestamps (if the frame is timed).
    pub fn time_mark(&self, cmd: vk::CommandBuffer, label: &'static str) {
        if let (Some(t), true) = (&self.timestamps, self.timing) {
            t.mark(cmd, label);
        }
    }

    /// Records the frame's end timestamp; the GPU time is read when the slot is next waited on.
    pub fn time_end(&mut self, cmd: vk::CommandBuffer) {
        if let (Some(t), true) = (&self.timestamps, self.timing) {
            t.end(cmd);
            self.timed = true;
        }
    }
}

/// A host-visible buffer handed out linearly during a frame and reset at its start.
pub struct FrameRing {
    pub buffer: Buffer,
    cursor: u64,
    alignment: u64,
}

impl FrameRing {
    fn new(device: &Arc<Device>, name: &str) -> Result<Self> {
        let buffer = Buffer::new(
            device,
            BufferDesc::host_to_gpu(
                RING_BYTES,
                vk::BufferUsageFlags::UNIFORM_BUFFER
                    | vk::BufferUsageFlags::STORAGE_BUFFER
                    | vk::BufferUsageFlags::VERTEX_BUFFER
                    | vk::BufferUsageFlags::TRANSFER_SRC,
            ),
            name,
        )?;
        let alignment = device.info.min_uniform_offset_alignment.max(device.info.min_storage_offset_alignment).max(16);
        Ok(Self { buffer, cursor: 0, alignment })
    }

    fn reset(&mut self) {
        self.cursor = 0;
    }

    /// Copies `bytes` into the ring and returns (offset, size).
    pub fn push(&mut self, bytes: &[u8]) -> Result<(u64, u64)> {
        let (offset, size, destination) = self.reserve(bytes.len())?;
        destination[..bytes.len()].copy_from_slice(bytes);
        Ok((offset, size))
    }

    /// Copies `bytes` to the start of a `block`-byte range (at least `bytes.len()`) and returns
    /// (offset, size): a uniform block bound at its declared size (some drivers, Metal's among
    /// them, check the bound range against it) while only its first records are written.
    pub fn push_block(&mut self, bytes: &[u8], block: usize) -> Result<(u64, u64)> {
        let (offset, size, destination) = self.reserve(block.max(bytes.len()))?;
        destination[..bytes.len()].copy_from_slice(bytes);
        Ok((offset, size))
    }

    /// Reserves `len` bytes (at least 16) for the caller to write in place; returns (offset,
    /// size, the mapped bytes).
    pub fn reserve(&mut self, len: usize) -> Result<(u64, u64, &mut [u8])> {
        let offset = self.cursor.div_ceil(self.alignment) * self.alignment;
        let size = (len as u64).max(16);
        if offset + size > self.buffer.desc.size {
            return Err(Error::Unsupported(format!(
                "per-frame data of {} bytes exceeds the {RING_BYTES}-byte frame ring",
                offset + size
            )));
        }
        self.cursor = offset + size;
        let mapped = self.buffer.mapped_mut().expect("the frame ring is host-visible");
        Ok((offset, size, &mut mapped[offset as usize..(offset + size) as usize]))
    }
}
