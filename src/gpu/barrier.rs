//! Image layout transitions with synchronization2, described by named access states
//! (in the spirit of kajiya's / vk-sync's AccessType).

use ash::vk;

use super::device::Device;
use super::image::full_range;

/// How an image is used on one side of a barrier.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Access {
    /// The pipeline stages that use the image: waited for as `from`, made to wait as `to`.
    pub stage: vk::PipelineStageFlags2,
    /// The memory accesses those stages make (made available as `from`, visible as `to`).
    pub access: vk::AccessFlags2,
    /// The layout the image must be in for this use.
    pub layout: vk::ImageLayout,
}

impl Access {
    /// Contents are discarded (first use in a frame).
    pub const UNDEFINED: Self = Self {
        stage: vk::PipelineStageFlags2::ALL_COMMANDS,
        access: vk::AccessFlags2::empty(),
        layout: vk::ImageLayout::UNDEFINED,
    };
    /// Rendered to as a colour attachment (written, and read for blending), in `COLOR_ATTACHMENT_OPTIMAL`.
    pub const COLOR_ATTACHMENT: Self = Self {
        stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
        access: vk::AccessFlags2::from_raw(
            vk::AccessFlags2::COLOR_ATTACHMENT_WRITE.as_raw() | vk::AccessFlags2::COLOR_ATTACHMENT_READ.as_raw(),
        ),
        layout: vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
    };
    /// Depth-tested and written in the early/late fragment tests, in `DEPTH_ATTACHMENT_OPTIMAL` (depth-only
    /// formats such as D32_SFLOAT).
    pub const DEPTH_ATTACHMENT: Self = Self {
        stage: vk::PipelineStageFlags2::from_raw(
            vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS.as_raw()
                | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS.as_raw(),
        ),
        access: vk::AccessFlags2::from_raw(
            vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE.as_raw()
                | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ.as_raw(),
        ),
        layout: vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
    };
    /// A depth-only image tested against as a read-only depth attachment, in
    /// `DEPTH_READ_ONLY_OPTIMAL`.
    pub const DEPTH_READ: Self = Self {
        stage: vk::PipelineStageFlags2::from_raw(
            vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS.as_raw()
                | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS.as_raw(),
        ),
        access: vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ,
        layout: vk::ImageLayout::DEPTH_READ_ONLY_OPTIMAL,
    };
    /// A depth-only image both tested against as a read-only depth attachment and sampled by
    /// fragment shaders, in `DEPTH_READ_ONLY_OPTIMAL` (Vulkan allows the two at once when
    /// nothing writes it).
    pub const DEPTH_READ_SAMPLED: Self = Self {
        stage: vk::PipelineStageFlags2::from_raw(
            vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS.as_raw()
                | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS.as_raw()
                | vk::PipelineStageFlags2::FRAGMENT_SHADER.as_raw(),
        ),
        access: vk::AccessFlags2::from_raw(
            vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ.as_raw() | vk::AccessFlags2::SHADER_SAMPLED_READ.as_raw(),
        ),
        layout: vk::ImageLayout::DEPTH_READ_ONLY_OPTIMAL,
    };
    /// Sampled by a fragment shader, in `SHADER_READ_ONLY_OPTIMAL`: the final state of textures and of
    /// targets a later pass reads.
    pub const FRAGMENT_SAMPLED: Self = Self {
        stage: vk::PipelineStageFlags2::FRAGMENT_SHADER,
        access: vk::AccessFlags2::SHADER_SAMPLED_READ,
        layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
    };
    /// Sampled by a compute shader.
    pub const COMPUTE_SAMPLED: Self = Self {
        stage: vk::PipelineStageFlags2::COMPUTE_SHADER,
        access: vk::AccessFlags2::SHADER_SAMPLED_READ,
        layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
    };
    /// Written as a storage image by a compute shader.
    pub const COMPUTE_WRITE: Self = Self {
        stage: vk::PipelineStageFlags2::COMPUTE_SHADER,
        access: vk::AccessFlags2::SHADER_STORAGE_WRITE,
        layout: vk::ImageLayout::GENERAL,
    };
    /// Read by a transfer command (copies and mip-chain blits, read-backs), in
    /// `TRANSFER_SRC_OPTIMAL`. The stage is ALL_TRANSFER: in synchronization2, COPY does not
    /// cover vkCmdBlitImage (BLIT is its own stage).
    pub const TRANSFER_SRC: Self = Self {
        stage: vk::PipelineStageFlags2::ALL_TRANSFER,
        access: vk::AccessFlags2::TRANSFER_READ,
        layout: vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
    };
    /// Written by a transfer command (copies, blits), in `TRANSFER_DST_OPTIMAL`; ALL_TRANSFER
    /// for the same reason as `TRANSFER_SRC`.
    pub const TRANSFER_DST: Self = Self {
        stage: vk::PipelineStageFlags2::ALL_TRANSFER,
        access: vk::AccessFlags2::TRANSFER_WRITE,
        layout: vk::ImageLayout::TRANSFER_DST_OPTIMAL,
    };
}

/// One image transition.
#[derive(Clone, Copy, Debug)]
pub struct ImageBarrier {
    /// The image to transition; it must stay alive until the command buffer has executed.
    pub image: vk::Image,
    /// The aspects transitioned (`ImageDesc::aspect` of the image).
    pub aspect: vk::ImageAspectFlags,
    /// How the image was last used: its layout before, and the work the barrier waits for.
    pub from: Access,
    /// How the image is used next: its layout after, and the work that waits for the barrier.
    pub to: Access,
    /// First mip level and level count (all levels by default).
    pub mips: (u32, u32),
}

impl ImageBarrier {
    /// Transitions every mip level and layer of `image` from `from` to `to`.
    pub fn new(image: &super::Image, from: Access, to: Access) -> Self {
        Self { image: image.raw, aspect: image.desc.aspect(), from, to, mips: (0, vk::REMAINING_MIP_LEVELS) }
    }

    /// Restricts the barrier to `count` levels from `base`.
    pub fn mips(mut self, base: u32, count: u32) -> Self {
        self.mips = (base, count);
        self
    }
}

/// Records `barriers` into the recording `cmd` as one `vkCmdPipelineBarrier2` (no queue family transfer).
pub fn image_barriers(device: &Device, cmd: vk::CommandBuffer, barriers: &[ImageBarrier]) {
    let raw: Vec<_> = barriers
        .iter()
        .map(|b| {
            vk::ImageMemoryBarrier2::default()
                .src_stage_mask(b.from.stage)
                .src_access_mask(b.from.access)
                .old_layout(b.from.layout)
                .dst_stage_mask(b.to.stage)
                .dst_access_mask(b.to.access)
                .new_layout(b.to.layout)
                .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
                .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
                .image(b.image)
                .subresource_range(full_range(b.aspect, b.mips.1).base_mip_level(b.mips.0))
        })
        .collect();
    let info = vk::DependencyInfo::default().image_memory_barriers(&raw);
    // SAFETY: cmd is recording; the images are alive (owned by the caller's passes).
    unsafe { device.raw.cmd_pipeline_barrier2(cmd, &info) };
}

/// A global memory dependency from (stage, access) to (stage, access), for buffers.
pub fn memory_barrier(
    device: &Device,
    cmd: vk::CommandBuffer,
    (src_stage, src_access): (vk::PipelineStageFlags2, vk::AccessFlags2),
    (dst_stage, dst_access): (vk::PipelineStageFlags2, vk::AccessFlags2),
) {
    let barrier = vk::MemoryBarrier2::default()
        .src_stage_mask(src_stage)
        .src_access_mask(src_access)
        .dst_stage_mask(dst_stage)
        .dst_access_mask(dst_access);
    let barriers = [barrier];
    let info = vk::DependencyInfo::default().memory_barriers(&barriers);
    // SAFETY: cmd is recording.
    unsafe { device.raw.cmd_pipeline_barrier2(cmd, &info) };
}

/// Makes transfer writes to buffers visible to every later read of them on the queue: vertex
/// and index fetches, uniform and storage reads in any shader stage, and further copies (a
/// barrier's second scope holds every command after it in submission order, later
/// submissions' too; waiting on the host for the copy makes nothing visible to the device).
pub fn transfer_to_reads_barrier(device: &Device, cmd: vk::CommandBuffer) {
    memory_barrier(
        device,
        cmd,
        (vk::PipelineStageFlags2::COPY, vk::AccessFlags2::TRANSFER_WRITE),
        (
            vk::PipelineStageFlags2::ALL_COMMANDS,
            vk::AccessFlags2::VERTEX_ATTRIBUTE_READ
                | vk::AccessFlags2::INDEX_READ
                | vk::AccessFlags2::UNIFORM_READ
                | vk::AccessFlags2::SHADER_STORAGE_READ
                | vk::AccessFlags2::TRANSFER_READ,
        ),
    );
}

/// Makes transfer writes visible to host reads (host writes before a submit need no barrier:
/// vkQueueSubmit makes them visible).
pub fn transfer_to_host_barrier(device: &Device, cmd: vk::CommandBuffer) {
    memory_barrier(
        device,
        cmd,
        (vk::PipelineStageFlags2::COPY, vk::AccessFlags2::TRANSFER_WRITE),
        (vk::PipelineStageFlags2::HOST, vk::AccessFlags2::HOST_READ),
    );
}
