//! Level 0 of a 2D image streamed to the GPU through two small staging buffers in turn, so that
//! an image's upload holds two chunks of host memory instead of a copy of all its texels: the
//! caller writes each chunk's rows straight into mapped staging memory (packing channels or
//! converting on the way), and fills one chunk while the GPU copies the other.
//!
//! On a CPU device staging memory is the host's, so a whole-image staging copy was as large
//! as the decoded image itself: 16 MiB per 2048² RGBA8 image and upload worker, 256 MiB for an
//! 8192² one.

use std::sync::Arc;

use ash::vk;

use super::barrier::{image_barriers, Access, ImageBarrier};
use super::buffer::{Buffer, BufferDesc};
use super::command::CommandPool;
use super::device::Device;
use super::error::{Error, Result};
use super::format::bytes_per_texel;
use super::image::Image;
use super::upload::record_mip_chain;

/// Bytes of rows one staging chunk holds (at least one row).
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
    let rows_per_chunk = (chunk_bytes / row_bytes).clamp(1, extent.height as usize) as u32;
    let chunk_size = (rows_per_chunk as usize * row_bytes) as u64;
    let chunks = extent.height.div_ceil(rows_per_chunk);
    let slots = chunks.min(2) as usize;
    let mut staging = Vec::with_capacity(slots);
    let mut pools = Vec::with_capacity(slots);
    for slot in 0..slots {
        // Memory of their own, freed with them: in one of gpu-allocator's blocks, which it keeps,
        // the chunks' pages stayed resident through the first frame (DamagedHelmet's peak RSS
        // +8 MiB).
        let desc = BufferDesc { dedicated: true, ..BufferDesc::staging(chunk_size) };
        staging.push(Buffer::new(device, desc, &format!("{name} staging {slot}"))?);
        pools.push(CommandPool::new(device, &format!("{name} upload {slot}"))?);
    }
    let mips = image.desc.mip_levels;
    let first_levels = match then {
        ThenLevels::Level0(_) => 1,
        ThenLevels::BlitMips(_) => mips,
    };
    let mut pending = [0u64; 2];
    let mut last = 0;
    for chunk in 0..chunks {
        let slot = chunk as usize % 2;
        // The slot's previous copy must be done before its memory and commands are reused.
        device.wait_for(pending[slot])?;
        let first_row = chunk * rows_per_chunk;
        let rows = rows_per_chunk.min(extent.height - first_row);
        let bytes = rows as usize * row_bytes;
        let mapped = staging[slot]
            .mapped_mut()
            .ok_or_else(|| Error::Unsupported(format!("{name}: staging memory is not mapped")))?;
        write_rows(first_row, &mut mapped[..bytes]);
        // SAFETY: the slot's previous submission completed (waited for above).
        let cmd = unsafe { pools[slot].begin()? };
        let level0 = ImageBarrier {
            image: image.raw,
            aspect: vk::ImageAspectFlags::COLOR,
            from: Access::UNDEFINED,
            to: Access::TRANSFER_DST,
            mips: (0, first_levels),
        };
        if chunk == 0 {
            image_barriers(device, cmd, &[level0]);
        }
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
                staging[slot].raw,
                image.raw,
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[region],
            )
        };
        if chunk + 1 == chunks {
            // A barrier's first scope holds every command submitted before it on the queue, so
            // this one orders all chunks' copies before what reads level 0.
            match then {
                ThenLevels::Level0(access) => {
                    image_barriers(device, cmd, &[ImageBarrier { from: Access::TRANSFER_DST, to: access, ..level0 }])
                }
                ThenLevels::BlitMips(access) => record_mip_chain(device, cmd, image.raw, extent, mips, access),
            }
        }
        pools[slot].end()?;
        last = device.submit(&[cmd], &[], &[])?;
        pending[slot] = last;
    }
    device.wait_for(last)
}
