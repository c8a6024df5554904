//! Where a frame ends up: an image the caller owns. Offscreen images for `glint render` and
//! tests; the viewer hands in acquired swapchain images the same way.

use std::sync::Arc;

use ash::vk;

use crate::gpu::upload::read_back_image;
use crate::gpu::{Access, Device, Image, ImageDesc, Result};

/// The final, display-referred image of a frame.
#[derive(Clone, Copy, Debug)]
pub struct RenderTarget {
    /// The caller's image: one sample, one mip, usage including COLOR_ATTACHMENT.
    pub image: vk::Image,
    /// A 2D colour view of `image`.
    pub view: vk::ImageView,
    /// An 8-bit UNORM colour format: the tone-map pass writes sRGB-encoded display values itself.
    pub format: vk::Format,
    /// The size of `image` and of the frame.
    pub extent: vk::Extent2D,
    /// The state the image arrives in (UNDEFINED: its contents may be discarded). The frame
    /// overwrites every pixel either way.
    pub initial_access: Access,
    /// The state the image is left in after the frame (e.g. TRANSFER_SRC, or PRESENT).
    pub final_access: Access,
    /// A depth image of the caller's that the frame leaves the scene's depth in, so the
    /// caller's own passes after it can depth-test against Glint's geometry.
    pub depth: Option<SharedDepth>,
}

/// The caller's depth image for a frame (`RenderTarget::depth`). Preconditions: format
/// `SharedDepth::FORMAT` (D32_SFLOAT), one sample, the target's extent, usage including
/// DEPTH_STENCIL_ATTACHMENT. After the frame it holds, per pixel, the depth of the nearest
/// opaque or masked surface (blended surfaces do not write depth) in Glint's convention:
/// reverse Z, 1 at the near plane, 0 at infinity (`Camera::projection`), so the caller's
/// passes test with GREATER_OR_EQUAL. With MSAA it is the depth of each pixel's sample 0.
#[derive(Clone, Copy, Debug)]
pub struct SharedDepth {
    /// The caller's depth image.
    pub image: vk::Image,
    /// A 2D depth-aspect view of `image`.
    pub view: vk::ImageView,
    /// The state the image arrives in (UNDEFINED: its contents are discarded; it is cleared).
    pub initial_access: Access,
    /// The state the image is left in (e.g. DEPTH_ATTACHMENT for a pass after Glint's).
    pub final_access: Access,
}

impl SharedDepth {
    /// The one depth format frames are drawn with.
    pub const FORMAT: vk::Format = super::frame_targets::DEPTH_FORMAT;
}

impl RenderTarget {
    /// An acquired swapchain image, left ready for presentation.
    pub fn presentable(image: crate::gpu::swapchain::SwapchainImage) -> Self {
        Self {
            image: image.image,
            view: image.view,
            format: image.format,
            extent: image.extent,
            initial_access: Access::UNDEFINED,
            final_access: crate::gpu::swapchain::PRESENT,
            depth: None,
        }
    }
}

/// How a frame synchronizes with whoever owns its target (the viewer's swapchain), and what
/// that owner draws on top. `Default` is a plain headless frame.
#[derive(Default)]
pub struct FrameHooks<'a> {
    /// Binary semaphore the frame waits on before it writes the target (the swapchain acquire).
    pub wait: Option<vk::Semaphore>,
    /// Binary semaphore the frame signals when it is done (presentation waits on it).
    pub signal: Option<vk::Semaphore>,
    /// Commands recorded after tone mapping while the target is a colour attachment with the
    /// frame's image in it (a UI); the renderer then moves the target to its final state.
    #[allow(clippy::type_complexity)]
    pub overlay: Option<&'a mut dyn FnMut(vk::CommandBuffer, &RenderTarget) -> Result<()>>,
}

/// An RGBA8 image for headless rendering, read back after the frame.
pub struct OffscreenTarget {
    /// The RGBA8 image, owned by the target.
    pub image: Image,
}

impl OffscreenTarget {
    /// RGBA8, display-referred values as written (the tone-map pass applies the sRGB curve).
    pub const FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;

    /// A `width` × `height` image to render into and read back.
    pub fn new(device: &Arc<Device>, width: u32, height: u32) -> Result<Self> {
        let desc = ImageDesc::d2(width, height, Self::FORMAT)
            .usage(vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC);
        Ok(Self { image: Image::new(device, desc, "offscreen target")? })
    }

    /// The target a frame draws into: discarded on arrival, left ready for `read_back`.
    pub fn target(&self) -> RenderTarget {
        RenderTarget {
            image: self.image.raw(),
            view: self.image.view(),
            format: Self::FORMAT,
            extent: self.image.extent(),
            initial_access: Access::UNDEFINED,
            final_access: Access::TRANSFER_SRC,
            depth: None,
        }
    }

    /// RGBA8 pixels, rows top to bottom, straight (not premultiplied) alpha.
    pub fn read_back(&self, device: &Arc<Device>) -> Result<Vec<u8>> {
        read_back_image(device, &self.image, Access::TRANSFER_SRC)
    }
}
