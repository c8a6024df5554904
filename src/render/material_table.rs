//! The material table on the GPU: one `GpuMaterial` per material handle, in a storage buffer
//! the frame set binds. Edits are written incrementally: only the range of entries changed
//! since the last frame is copied, inside that frame's command buffer, after every earlier
//! frame's reads. When the table outgrows its buffer, a buffer twice the size replaces it and
//! the old one is retired until frames in flight are done with it.

use std::sync::Arc;

use ash::vk;

use super::gpu_types::GpuMaterial;
use super::retired::Retired;
use crate::gpu::barrier::memory_barrier;
use crate::gpu::frame::FrameRing;
use crate::gpu::upload::Uploader;
use crate::gpu::{Buffer, Device, Result};

const ENTRY_BYTES: usize = std::mem::size_of::<GpuMaterial>();
const MIN_CAPACITY: usize = 16;

pub(crate) struct MaterialTable {
    entries: Vec<GpuMaterial>,
    buffer: Buffer,
    capacity: usize,
    /// Entries changed since the last frame (start..end), copied by the next one.
    dirty: std::cell::Cell<Option<(usize, usize)>>,
    device: Arc<Device>,
}

impl MaterialTable {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let (buffer, capacity) = Self::allocate(device, &[], MIN_CAPACITY)?;
        Ok(Self { entries: Vec::new(), buffer, capacity, dirty: Default::default(), device: device.clone() })
    }

    /// A buffer for `capacity` entries holding `entries`, uploaded now (no frame reads it yet).
    fn allocate(device: &Arc<Device>, entries: &[GpuMaterial], capacity: usize) -> Result<(Buffer, usize)> {
        let mut bytes = vec![0u8; capacity * ENTRY_BYTES];
        bytes[..entries.len() * ENTRY_BYTES].copy_from_slice(bytemuck::cast_slice(entries));
        let mut uploader = Uploader::new(device);
        // Read whole as a storage buffer (alpha tests) and one row at a time as a uniform buffer.
        let usage = vk::BufferUsageFlags::STORAGE_BUFFER | vk::BufferUsageFlags::UNIFORM_BUFFER;
        let buffer = uploader.buffer(usage, &bytes, "material table")?;
        uploader.finish()?;
        Ok((buffer, capacity))
    }

    /// Makes room for `additional` more entries without another reallocation.
    pub fn reserve(&mut self, additional: usize, retired: &mut Retired) -> Result<()> {
        let needed = self.entries.len() + additional;
        if needed <= self.capacity {
            return Ok(());
        }
        let capacity = needed.next_power_of_two().max(MIN_CAPACITY);
        let (buffer, capacity) = Self::allocate(&self.device, &self.entries, capacity)?;
        retired.retire(std::mem::replace(&mut self.buffer, buffer));
        self.capacity = capacity;
        // The new buffer was uploaded with every entry, pending edits included.
        self.dirty.set(None);
        Ok(())
    }

    /// Writes every entry into a new buffer now instead of through the next frame (for a scene
    /// just uploaded, which no frame reads yet).
    pub fn upload_all(&mut self, retired: &mut Retired) -> Result<()> {
        let (buffer, capacity) = Self::allocate(&self.device, &self.entries, self.capacity)?;
        retired.retire(std::mem::replace(&mut self.buffer, buffer));
        self.capacity = capacity;
        self.dirty.set(None);
        Ok(())
    }

    /// Appends an entry; returns its index.
    pub fn push(&mut self, entry: GpuMaterial, retired: &mut Retired) -> Result<usize> {
        self.reserve(1, retired)?;
        self.entries.push(entry);
        let index = self.entries.len() - 1;
        self.mark(index);
        Ok(index)
    }

    /// Entry `index`, marked to be copied by the next frame.
    pub fn get_mut(&mut self, index: usize) -> Option<&mut GpuMaterial> {
        if index >= self.entries.len() {
            return None;
        }
        self.mark(index);
        self.entries.get_mut(index)
    }

    fn mark(&self, index: usize) {
        let (start, end) = self.dirty.get().map_or((index, index + 1), |(s, e)| (s.min(index), e.max(index + 1)));
        self.dirty.set(Some((start, end)));
    }

    pub fn buffer(&self) -> &Buffer {
        &self.buffer
    }

    /// Bytes the next frame copies (0 when nothing changed).
    pub fn pending_bytes(&self) -> usize {
        self.dirty.get().map_or(0, |(s, e)| (e - s) * ENTRY_BYTES)
    }

    /// Records the copy of the entries changed since the last frame into the frame's `cmd`,
    /// from the frame's ring. The first barrier orders the copy after every earlier frame's
    /// reads on the queue, the second makes it visible to this frame's: the fragment stage reads
    /// the rows (as uniforms, and as storage for alpha tests), and the vertex stage their UV
    /// channels' transforms.
    pub fn record_update(&self, cmd: vk::CommandBuffer, ring: &mut FrameRing) -> Result<()> {
        let Some((start, end)) = self.dirty.take() else { return Ok(()) };
        let bytes: &[u8] = bytemuck::cast_slice(&self.entries[start..end]);
        let (offset, _) = ring.push(bytes)?;
        let copy =
            vk::BufferCopy { src_offset: offset, dst_offset: (start * ENTRY_BYTES) as u64, size: bytes.len() as u64 };
        let shader_read = (
            vk::PipelineStageFlags2::VERTEX_SHADER | vk::PipelineStageFlags2::FRAGMENT_SHADER,
            vk::AccessFlags2::SHADER_STORAGE_READ | vk::AccessFlags2::UNIFORM_READ,
        );
        let copy_write = (vk::PipelineStageFlags2::COPY, vk::AccessFlags2::TRANSFER_WRITE);
        let device = &self.device;
        memory_barrier(device, cmd, shader_read, copy_write);
        // SAFETY: cmd is recording; the ring outlives the frame by its slot, the table buffer by
        // the scene's contract (and retirement when replaced).
        unsafe { device.raw.cmd_copy_buffer(cmd, ring.buffer.raw(), self.buffer.raw(), &[copy]) };
        memory_barrier(device, cmd, copy_write, shader_read);
        Ok(())
    }
}
