//! Staging uploads and read-backs. Both wait on their own timeline value: they run at load time
//! (uploads) or after a frame (read-backs), never inside the frame loop.

use std::sync::Arc;

use ash::vk;

use super::barrier::{image_barriers, transfer_to_host_barrier, transfer_to_reads_barrier, Access, ImageBarrier};
use super::buffer::{Buffer, BufferDesc};
use super::command::submit_and_wait;
use super::device::Device;
use super::error::{Error, Result};
use super::format::bytes_per_texel;
use super::image::{full_range, Image};
use super::stream_upload::{stream_buffer, CHUNK_BYTES};

enum Copy {
    Buffer {
        staging: usize,
        dst: vk::Buffer,
        size: u64,
    },
    /// Every level given (all layers each), one after another in the staging buffer.
    Levels {
        staging: usize,
        dst: vk::Image,
        extent: vk::Extent2D,
        layers: u32,
        sizes: Vec<u64>,
        final_access: Access,
    },
    Image {
        staging: usize,
        dst: vk::Image,
        extent: vk::Extent2D,
        layers: u32,
        mips: u32,
        final_access: Access,
    },
}

/// Collects uploads and submits them in batches: one at `finish`, and one earlier whenever the
/// queued copies' staging would pass STAGING_BUDGET_BYTES.
pub struct Uploader {
    device: Arc<Device>,
    staging: Vec<Buffer>,
    copies: Vec<Copy>,
    /// Bytes the queued copies' staging buffers hold.
    staged_bytes: usize,
}

/// A buffer from this size on is streamed through staging chunks (`stream_upload`) at once,
/// instead of being staged whole until `finish`.
const STREAMED_BUFFER_BYTES: usize = 4 << 20;
/// Queued copies are submitted early once their staging would exceed this, so that a scene of
/// many meshes does not hold a staging copy of all of them until `finish`.
const STAGING_BUDGET_BYTES: usize = 16 << 20;

impl Uploader {
    /// An empty batch for `device`.
    pub fn new(device: &Arc<Device>) -> Self {
        Self { device: device.clone(), staging: Vec::new(), copies: Vec::new(), staged_bytes: 0 }
    }

    fn stage(&mut self, bytes: &[u8], name: &str) -> Result<usize> {
        self.stage_with(bytes.len(), &mut |_, out| out.copy_from_slice(bytes), name)
    }

    /// A staging buffer of `len` bytes filled by `write(0, mapped)`; its index.
    fn stage_with(&mut self, len: usize, write: &mut dyn FnMut(usize, &mut [u8]), name: &str) -> Result<usize> {
        if self.staged_bytes + len > STAGING_BUDGET_BYTES {
            self.flush()?;
        }
        self.staged_bytes += len;
        let mut staging = Buffer::new(&self.device, BufferDesc::staging(len as u64), &format!("{name} staging"))?;
        let mapped =
            staging.mapped_mut().ok_or_else(|| Error::Unsupported(format!("{name}: staging memory is not mapped")))?;
        write(0, &mut mapped[..len]);
        self.staging.push(staging);
        Ok(self.staging.len() - 1)
    }

    /// A device-local buffer holding `bytes`, valid once `finish` returns (a large one is copied
    /// before this returns, through staging chunks).
    pub fn buffer(&mut self, usage: vk::BufferUsageFlags, bytes: &[u8], name: &str) -> Result<Buffer> {
        let copy = &mut |offset: usize, out: &mut [u8]| out.copy_from_slice(&bytes[offset..offset + out.len()]);
        self.buffer_from(usage, (bytes.len(), 1), copy, name)
    }

    /// A device-local buffer of `len` bytes that `write(offset, out)` produces a whole number of
    /// `unit`-byte records at a time (e.g. vertices interleaved on the way), so that no CPU
    /// copy of the whole buffer need exist; valid once `finish` returns.
    pub fn buffer_from(
        &mut self,
        usage: vk::BufferUsageFlags,
        (len, unit): (usize, usize),
        write: &mut dyn FnMut(usize, &mut [u8]),
        name: &str,
    ) -> Result<Buffer> {
        let dst = Buffer::new(&self.device, BufferDesc::gpu_only(len as u64, usage), name)?;
        if len >= STREAMED_BUFFER_BYTES {
            stream_buffer(&self.device, &dst, (len, unit), CHUNK_BYTES, write, name)?;
            return Ok(dst);
        }
        let staging = self.stage_with(len, write, name)?;
        self.copies.push(Copy::Buffer { staging, dst: dst.raw, size: len as u64 });
        Ok(dst)
    }

    /// Fills mip 0 of a (TRANSFER_DST-capable) image with tightly packed texels, generates the
    /// rest of its mip chain on the GPU with linear blits (an image with mips needs TRANSFER_SRC
    /// usage and a format with linear-blit support), and leaves every level in `final_access`.
    pub fn image(&mut self, image: &Image, bytes: &[u8], final_access: Access, name: &str) -> Result<()> {
        let staging = self.stage(bytes, name)?;
        self.copies.push(Copy::Image {
            staging,
            dst: image.raw,
            extent: image.extent(),
            layers: image.desc.layers(),
            mips: image.desc.mip_levels,
            final_access,
        });
        Ok(())
    }

    /// Fills every mip level from `levels` (level l: all layers' texels, tightly packed) and
    /// leaves the image in `final_access` — for images baked earlier and read from a cache.
    pub fn image_levels(&mut self, image: &Image, levels: &[Vec<u8>], final_access: Access, name: &str) -> Result<()> {
        let total = levels.iter().map(Vec::len).sum();
        let mut write = |_: usize, out: &mut [u8]| {
            let mut at = 0;
            for level in levels {
                out[at..at + level.len()].copy_from_slice(level);
                at += level.len();
            }
        };
        let staging = self.stage_with(total, &mut write, name)?;
        self.copies.push(Copy::Levels {
            staging,
            dst: image.raw,
            extent: image.extent(),
            layers: image.desc.layers(),
            sizes: levels.iter().map(|l| l.len() as u64).collect(),
            final_access,
        });
        Ok(())
    }

    /// Records the copies still queued into one command buffer, submits it and waits for it, then drops
    /// the staging buffers (through the deletion queue); returns at once when nothing was queued.
    pub fn finish(mut self) -> Result<()> {
        self.flush()
    }

    /// Submits what is queued so far and waits for it, freeing its staging buffers.
    fn flush(&mut self) -> Result<()> {
        if self.copies.is_empty() {
            return Ok(());
        }
        let device = &self.device;
        submit_and_wait(device, "upload", |cmd| {
            for copy in &self.copies {
                match *copy {
                    Copy::Buffer { staging, dst, size } => {
                        let region = vk::BufferCopy { src_offset: 0, dst_offset: 0, size };
                        // SAFETY: both buffers are alive and large enough; cmd is recording.
                        unsafe { device.raw.cmd_copy_buffer(cmd, self.staging[staging].raw, dst, &[region]) };
                    }
                    Copy::Levels { staging, dst, extent, layers, ref sizes, final_access } => {
                        let count = sizes.len() as u32;
                        let to_dst = ImageBarrier {
                            image: dst,
                            aspect: vk::ImageAspectFlags::COLOR,
                            from: Access::UNDEFINED,
                            to: Access::TRANSFER_DST,
                            mips: (0, count),
                        };
                        image_barriers(device, cmd, &[to_dst]);
                        let mut offset = 0;
                        let regions: Vec<_> = (0..count)
                            .map(|level| {
                                let region = vk::BufferImageCopy::default()
                                    .buffer_offset(offset)
                                    .image_subresource(
                                        vk::ImageSubresourceLayers::default()
                                            .aspect_mask(vk::ImageAspectFlags::COLOR)
                                            .mip_level(level)
                                            .layer_count(layers),
                                    )
                                    .image_extent(vk::Extent3D {
                                        width: (extent.width >> level).max(1),
                                        height: (extent.height >> level).max(1),
                                        depth: 1,
                                    });
                                offset += sizes[level as usize];
                                region
                            })
                            .collect();
                        // SAFETY: every level is in TRANSFER_DST_OPTIMAL; staging holds them all.
                        unsafe {
                            device.raw.cmd_copy_buffer_to_image(
                                cmd,
                                self.staging[staging].raw,
                                dst,
                                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                                &regions,
                            )
                        };
                        image_barriers(
                            device,
                            cmd,
                            &[ImageBarrier { from: Access::TRANSFER_DST, to: final_access, ..to_dst }],
                        );
                    }
                    Copy::Image { staging, dst, extent, layers, mips, final_access } => {
                        record_image_upload(
                            device,
                            cmd,
                            self.staging[staging].raw,
                            dst,
                            (extent, layers),
                            mips,
                            final_access,
                        );
                    }
                }
            }
            if self.copies.iter().any(|copy| matches!(copy, Copy::Buffer { .. })) {
                transfer_to_reads_barrier(device, cmd);
            }
            Ok(())
        })?;
        self.copies.clear();
        self.staging.clear();
        self.staged_bytes = 0;
        Ok(())
    }
}

fn level_barrier(image: vk::Image, level: u32, from: Access, to: Access) -> vk::ImageMemoryBarrier2<'static> {
    vk::ImageMemoryBarrier2::default()
        .src_stage_mask(from.stage)
        .src_access_mask(from.access)
        .old_layout(from.layout)
        .dst_stage_mask(to.stage)
        .dst_access_mask(to.access)
        .new_layout(to.layout)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(image)
        .subresource_range(
            vk::ImageSubresourceRange::default()
                .aspect_mask(vk::ImageAspectFlags::COLOR)
                .base_mip_level(level)
                .level_count(1)
                .layer_count(vk::REMAINING_ARRAY_LAYERS),
        )
}

fn barriers(device: &Device, cmd: vk::CommandBuffer, barriers: &[vk::ImageMemoryBarrier2<'_>]) {
    let info = vk::DependencyInfo::default().image_memory_barriers(barriers);
    // SAFETY: cmd is recording; the image is alive for the upload.
    unsafe { device.raw.cmd_pipeline_barrier2(cmd, &info) };
}

/// Copy to level 0, then blit level i−1 → i (each level moves TRANSFER_DST → TRANSFER_SRC once
/// written and read), then every level to `final_access`.
fn record_image_upload(
    device: &Device,
    cmd: vk::CommandBuffer,
    staging: vk::Buffer,
    image: vk::Image,
    (extent, layers): (vk::Extent2D, u32),
    mips: u32,
    final_access: Access,
) {
    let all: Vec<_> = (0..mips).map(|l| level_barrier(image, l, Access::UNDEFINED, Access::TRANSFER_DST)).collect();
    barriers(device, cmd, &all);
    // SAFETY: level 0 is in TRANSFER_DST_OPTIMAL; staging holds its texels.
    unsafe {
        device.raw.cmd_copy_buffer_to_image(
            cmd,
            staging,
            image,
            vk::ImageLayout::TRANSFER_DST_OPTIMAL,
            &[image_region(extent, layers)],
        )
    };
    record_mip_chain(device, cmd, image, extent, mips, final_access);
}

/// Fills levels 1.. of `image` (a 2D colour image with linear-blit support) from level 0 by
/// successive linear blits, then moves every level to `final_access`. Every level is in
/// `TRANSFER_DST_OPTIMAL` before, level 0 holding the texels.
pub fn record_mip_chain(
    device: &Device,
    cmd: vk::CommandBuffer,
    image: vk::Image,
    extent: vk::Extent2D,
    mips: u32,
    final_access: Access,
) {
    let size = |level: u32| vk::Offset3D {
        x: (extent.width >> level).max(1) as i32,
        y: (extent.height >> level).max(1) as i32,
        z: 1,
    };
    let layers = |level: u32| {
        vk::ImageSubresourceLayers::default().aspect_mask(vk::ImageAspectFlags::COLOR).mip_level(level).layer_count(1)
    };
    for level in 1..mips {
        barriers(device, cmd, &[level_barrier(image, level - 1, Access::TRANSFER_DST, Access::TRANSFER_SRC)]);
        let blit = vk::ImageBlit::default()
            .src_subresource(layers(level - 1))
            .src_offsets([vk::Offset3D::default(), size(level - 1)])
            .dst_subresource(layers(level))
            .dst_offsets([vk::Offset3D::default(), size(level)]);
        // SAFETY: level−1 is TRANSFER_SRC, level is TRANSFER_DST; the caller only asks for mips
        // on formats with linear-blit support.
        unsafe {
            device.raw.cmd_blit_image(
                cmd,
                image,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                image,
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[blit],
                vk::Filter::LINEAR,
            )
        };
    }
    let finals: Vec<_> = (0..mips)
        .map(|l| {
            let from = if l + 1 == mips { Access::TRANSFER_DST } else { Access::TRANSFER_SRC };
            level_barrier(image, l, from, final_access)
        })
        .collect();
    barriers(device, cmd, &finals);
}

/// Clears every layer of a depth image (TRANSFER_DST usage) to `depth` and leaves it in
/// `final_access`; waits for the GPU.
pub fn clear_depth(device: &Arc<Device>, image: &Image, depth: f32, final_access: Access) -> Result<()> {
    submit_and_wait(device, "clear depth", |cmd| {
        image_barriers(device, cmd, &[ImageBarrier::new(image, Access::UNDEFINED, Access::TRANSFER_DST)]);
        let range = full_range(vk::ImageAspectFlags::DEPTH, image.desc.mip_levels);
        // SAFETY: the image is alive and in TRANSFER_DST_OPTIMAL; cmd is recording.
        unsafe {
            device.raw.cmd_clear_depth_stencil_image(
                cmd,
                image.raw,
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &vk::ClearDepthStencilValue { depth, stencil: 0 },
                &[range],
            )
        };
        image_barriers(device, cmd, &[ImageBarrier::new(image, Access::TRANSFER_DST, final_access)]);
        Ok(())
    })
}

/// Mip 0 of `layers` layers, tightly packed one after another.
fn image_region(extent: vk::Extent2D, layers: u32) -> vk::BufferImageCopy {
    vk::BufferImageCopy::default()
        .image_subresource(
            vk::ImageSubresourceLayers::default().aspect_mask(vk::ImageAspectFlags::COLOR).layer_count(layers),
        )
        .image_extent(vk::Extent3D { width: extent.width, height: extent.height, depth: 1 })
}

/// Copies mip 0 of a colour (or depth) image into host memory (tightly packed rows). The image is in
/// `current` before and after.
pub fn read_back_image(device: &Arc<Device>, image: &Image, current: Access) -> Result<Vec<u8>> {
    read_back_subresource(device, image, 0, 0, current)
}

/// Copies one layer (cube face) of one mip level into host memory (tightly packed rows).
pub fn read_back_subresource(
    device: &Arc<Device>,
    image: &Image,
    layer: u32,
    level: u32,
    current: Access,
) -> Result<Vec<u8>> {
    let texel = bytes_per_texel(image.desc.format)
        .ok_or_else(|| Error::Unsupported(format!("reading back {:?} images", image.desc.format)))?;
    let full = image.extent();
    let extent = vk::Extent2D { width: (full.width >> level).max(1), height: (full.height >> level).max(1) };
    let size = extent.width as u64 * extent.height as u64 * texel as u64;
    let buffer = Buffer::new(device, BufferDesc::readback(size), "read-back")?;
    let region = vk::BufferImageCopy::default()
        .image_subresource(
            vk::ImageSubresourceLayers::default()
                .aspect_mask(image.desc.aspect())
                .mip_level(level)
                .base_array_layer(layer)
                .layer_count(1),
        )
        .image_extent(vk::Extent3D { width: extent.width, height: extent.height, depth: 1 });
    submit_and_wait(device, "read-back", |cmd| {
        image_barriers(device, cmd, &[ImageBarrier::new(image, current, Access::TRANSFER_SRC)]);
        // SAFETY: the image is in TRANSFER_SRC_OPTIMAL and the buffer holds `size` bytes.
        unsafe {
            device.raw.cmd_copy_image_to_buffer(
                cmd,
                image.raw,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                buffer.raw,
                &[region],
            )
        };
        transfer_to_host_barrier(device, cmd);
        image_barriers(device, cmd, &[ImageBarrier::new(image, Access::TRANSFER_SRC, current)]);
        Ok(())
    })?;
    Ok(buffer.mapped().expect("read-back buffers are host visible")[..size as usize].to_vec())
}

/// Copies a whole (TRANSFER_SRC-capable) buffer into host memory and waits for the copy. Every
/// earlier submission that wrote the buffer is ordered before it by queue order and the
/// writers' own barriers.
pub fn read_back_buffer(device: &Arc<Device>, source: &Buffer) -> Result<Vec<u8>> {
    let size = source.desc.size;
    let buffer = Buffer::new(device, BufferDesc::readback(size), "buffer read-back")?;
    submit_and_wait(device, "buffer read-back", |cmd| {
        let region = vk::BufferCopy::default().size(size);
        // SAFETY: both buffers hold `size` bytes; earlier writes are ordered by the barrier that
        // follows each writer (the deformation pass ends with one covering COPY reads).
        unsafe { device.raw.cmd_copy_buffer(cmd, source.raw, buffer.raw, &[region]) };
        transfer_to_host_barrier(device, cmd);
        Ok(())
    })?;
    Ok(buffer.mapped().expect("read-back buffers are host visible")[..size as usize].to_vec())
}
