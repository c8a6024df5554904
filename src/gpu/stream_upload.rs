//! Level 0 of a 2D image, or a large buffer, streamed to the GPU through two small staging
//! buffers in turn, so that an upload holds two chunks of host memory instead of a copy of all
//! its bytes: the caller writes each chunk straight into mapped staging memory (packing
//! channels or converting on the way), and fills one chunk while the GPU copies the other.
//!
//! On a CPU device staging memory is the host's, so a whole-image staging copy was as large
//! as the decoded image itself: 16 MiB per 2048² RGBA8 image and upload worker, 256 MiB for an
//! 8192² one.

use std::sync::Arc;

use ash::vk;

use super::barrier::{image_barriers, transfer_to_reads_barrier, Access, ImageBarrier};
use super::buffer::{Buffer, BufferDesc};
use super::command::CommandPool;
use super::device::Device;
use super::error::{Error, Result};
use super::format::bytes_per_texel;
use super::image::Image;
use super::upload::record_mip_chain;

/// Bytes one staging chunk holds (whole rows or records, at least one).
pub const CHUNK_BYTES: usize = 2 << 20;

/// What follows level 0's copy.
#[derive(Clone, Copy, Debug)]
pub enum ThenLevels {
    /// Level 0 goes to this access; the other levels stay undefined (the caller fills them, e.g.
    /// with a compute pass).
    Level0(Access),
    /// The rest of the chain is blitted from level 0 (the format must support linear blits and
    /// the image TRANSFER_SRC usage), then every level goes to this access.
    BlitMips(Access),
}

/// Uploads level 0 of `image` (2D, one layer, TRANSFER_DST usage) in chunks of at most
/// `chunk_bytes` (whole rows, at least one). `write_rows(first_row, out)` fills `out` with the
/// tightly packed texels of the rows from `first_row` on (`out.len()` is a whole number of
/// rows). Waits for the last copy (and the mips) before it returns.
pub fn stream_base_level(
    device: &Arc<Device>,
    image: &Image,
    chunk_bytes: usize,
    write_rows: &mut dyn FnMut(u32, &mut [u8]),
    then: ThenLevels,
    name: &str,
) -> Result<()> {
    let extent = image.extent();
    let texel = bytes_per_texel(image.desc.format)
        .ok_or_else(|| Error::Unsupported(format!("{name}: no texel size for {:?}", image.desc.format)))?;
    if image.desc.layers() != 1 {
        return Err(Error::Unsupported(format!("{name}: a streamed upload takes one layer")));
    }
    let row_bytes = extent.width as usize * texel as usize;
    let mips = image.desc.mip_levels;
    let level0 = ImageBarrier {
        image: image.raw,
        aspect: vk::ImageAspectFlags::COLOR,
        from: Access::UNDEFINED,
        to: Access::TRANSFER_DST,
        mips: (0, if matches!(then, ThenLevels::Level0(_)) { 1 } else { mips }),
    };
    let total = row_bytes * extent.height as usize;
    let mut write = |offset: usize, out: &mut [u8]| write_rows((offset / row_bytes) as u32, out);
    let mut record = |cmd: vk::CommandBuffer, chunk: Chunk| {
        if chunk.first {
            image_barriers(device, cmd, &[level0]);
        }
        let first_row = (chunk.offset / row_bytes) as u32;
        let rows = (chunk.len / row_bytes) as u32;
        let region = vk::BufferImageCopy::default()
            .image_subresource(
                vk::ImageSubresourceLayers::default().aspect_mask(vk::ImageAspectFlags::COLOR).layer_count(1),
            )
            .image_offset(vk::Offset3D { x: 0, y: first_row as i32, z: 0 })
            .image_extent(vk::Extent3D { width: extent.width, height: rows, depth: 1 });
        // SAFETY: level 0 is in TRANSFER_DST_OPTIMAL (the first chunk's barrier, submitted
        // earlier on this queue); the staging buffer holds these rows.
        unsafe {
            device.raw.cmd_copy_buffer_to_image(
                cmd,
                chunk.staging,
                image.raw,
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[region],
            )
        };
        if chunk.last {
            // A barrier's first scope holds every command submitted before it on the queue, so
            // this one orders all chunks' copies before what reads level 0.
            match then {
                ThenLevels::Level0(access) => {
                    image_barriers(device, cmd, &[ImageBarrier { from: Access::TRANSFER_DST, to: access, ..level0 }])
                }
                ThenLevels::BlitMips(access) => record_mip_chain(device, cmd, image.raw, extent, mips, access),
            }
        }
    };
    stream_chunks(device, total, row_bytes, chunk_bytes, &mut write, &mut record, name)
}

/// Fills the first `len` bytes of `dst` (TRANSFER_DST usage) in chunks of whole `unit`s of at
/// most `chunk_bytes`, `write(offset, out)` writing the bytes from `offset` on that fit `out`
/// (a whole number of units; `len` is one too); waits for the last copy, after which a barrier
/// makes the bytes visible to what the queue runs next (`transfer_to_reads_barrier`).
pub fn stream_buffer(
    device: &Arc<Device>,
    dst: &Buffer,
    (len, unit): (usize, usize),
    chunk_bytes: usize,
    write: &mut dyn FnMut(usize, &mut [u8]),
    name: &str,
) -> Result<()> {
    let mut record = |cmd: vk::CommandBuffer, chunk: Chunk| {
        let region = vk::BufferCopy { src_offset: 0, dst_offset: chunk.offset as u64, size: chunk.len as u64 };
        // SAFETY: both buffers are alive and large enough; cmd is recording.
        unsafe { device.raw.cmd_copy_buffer(cmd, chunk.staging, dst.raw, &[region]) };
        if chunk.last {
            transfer_to_reads_barrier(device, cmd);
        }
    };
    stream_chunks(device, len, unit, chunk_bytes, write, &mut record, name)
}

/// One chunk's copy to record: `len` bytes of staging, from `offset` of the whole upload.
#[derive(Clone, Copy)]
struct Chunk {
    staging: vk::Buffer,
    offset: usize,
    len: usize,
    first: bool,
    last: bool,
}

/// The loop both uploads share: `total` bytes in chunks of whole `unit`s (at least one unit,
/// at most `chunk_bytes` where a unit fits), each written by `write(offset, out)` into one of
/// two staging buffers and copied by the commands `record` adds, in submissions that alternate
/// between two command pools. Waits for the last submission.
fn stream_chunks(
    device: &Arc<Device>,
    total: usize,
    unit: usize,
    chunk_bytes: usize,
    write: &mut dyn FnMut(usize, &mut [u8]),
    record: &mut dyn FnMut(vk::CommandBuffer, Chunk),
    name: &str,
) -> Result<()> {
    if total == 0 || unit == 0 {
        return Ok(());
    }
    debug_assert_eq!(total % unit, 0, "{name}: {total} bytes are not whole {unit}-byte units");
    let chunk_size = (chunk_bytes / unit).clamp(1, total.div_ceil(unit)) * unit;
    let chunks = total.div_ceil(chunk_size);
    let slots = chunks.min(2);
    let mut staging = Vec::with_capacity(slots);
    let mut pools = Vec::with_capacity(slots);
    for slot in 0..slots {
        // Memory of their own, freed with them: in one of gpu-allocator's blocks, which it keeps,
        // the chunks' pages stayed resident through the first frame (DamagedHelmet's peak RSS
        // +8 MiB).
        let desc = BufferDesc { dedicated: true, ..BufferDesc::staging(chunk_size as u64) };
        staging.push(Buffer::new(device, desc, &format!("{name} staging {slot}"))?);
        pools.push(CommandPool::new(device, &format!("{name} upload {slot}"))?);
    }
    let mut pending = [0u64; 2];
    let mut last = 0;
    for index in 0..chunks {
        let slot = index % 2;
        // The slot's previous copy must be done before its memory and commands are reused.
        device.wait_for(pending[slot])?;
        let offset = index * chunk_size;
        let len = chunk_size.min(total - offset);
        let mapped = staging[slot]
            .mapped_mut()
            .ok_or_else(|| Error::Unsupported(format!("{name}: staging memory is not mapped")))?;
        write(offset, &mut mapped[..len]);
        // SAFETY: the slot's previous submission completed (waited for above).
        let cmd = unsafe { pools[slot].begin()? };
        let chunk = Chunk { staging: staging[slot].raw, offset, len, first: index == 0, last: index + 1 == chunks };
        record(cmd, chunk);
        pools[slot].end()?;
        last = device.submit(&[cmd], &[], &[])?;
        pending[slot] = last;
    }
    device.wait_for(last)
}
