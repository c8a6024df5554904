//! KHR_materials_transmission's view of the scene behind a transmissive surface: the opaque
//! draws' resolved HDR colour copied into an image with a full mip chain (linear blits), so
//! that a refracted lookup can blur with roughness by level. Recorded between the forward
//! pass's opaque and transmissive halves, only in frames that draw a transmissive material.

use ash::vk;

use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::upload::record_mip_chain;
use crate::gpu::{Device, Image};

/// Copies `hdr` (a colour attachment, rendered) into level 0 of `scene_color` (in
/// `FRAGMENT_SAMPLED`: the first half's pipelines declare it, so it is in a sampled layout while
/// they draw) and builds its mips; leaves `scene_color` sampled by fragment shaders and `hdr` a
/// colour attachment again.
pub(crate) fn record(device: &Device, cmd: vk::CommandBuffer, hdr: &Image, scene_color: &Image) {
    image_barriers(
        device,
        cmd,
        &[
            ImageBarrier::new(hdr, Access::COLOR_ATTACHMENT, Access::TRANSFER_SRC),
            ImageBarrier::new(scene_color, Access::FRAGMENT_SAMPLED, Access::TRANSFER_DST),
        ],
    );
    let extent = hdr.extent();
    let layers = vk::ImageSubresourceLayers::default().aspect_mask(vk::ImageAspectFlags::COLOR).layer_count(1);
    let copy = vk::ImageCopy::default().src_subresource(layers).dst_subresource(layers).extent(vk::Extent3D {
        width: extent.width,
        height: extent.height,
        depth: 1,
    });
    // SAFETY: cmd is recording; hdr is TRANSFER_SRC and scene_color TRANSFER_DST (same format
    // and size), both alive until the frame completes.
    unsafe {
        device.raw.cmd_copy_image(
            cmd,
            hdr.raw(),
            vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
            scene_color.raw(),
            vk::ImageLayout::TRANSFER_DST_OPTIMAL,
            &[copy],
        )
    };
    record_mip_chain(device, cmd, scene_color.raw(), extent, scene_color.desc.mip_levels, Access::FRAGMENT_SAMPLED);
    image_barriers(device, cmd, &[ImageBarrier::new(hdr, Access::TRANSFER_SRC, Access::COLOR_ATTACHMENT)]);
}
