//! Presenting to a window: the Vulkan surface and swapchain (from raw window handles, so this
//! module knows nothing about winit).
//!
//! Synchronization follows the Vulkan guide's swapchain recommendations:
//! - one acquire semaphore per frame in flight, reused only after the submission that waited on
//!   it has completed on the device timeline;
//! - one render-finished semaphore per swapchain *image*, since a present's wait is only known
//!   to be done when that image is acquired again;
//! - `OUT_OF_DATE` / `SUBOPTIMAL` from acquire or present ask the caller to recreate;
//!   recreation is the one place besides shutdown that waits for the device to go idle.

use std::sync::Arc;

use ash::{khr, vk};
use raw_window_handle::{RawDisplayHandle, RawWindowHandle};

use super::barrier::Access;
use super::device::Device;
use super::error::{Error, Result, VkContext};
use super::frame::FRAMES_IN_FLIGHT;

/// The state a swapchain image must be in when it is presented.
pub const PRESENT: Access = Access {
    stage: vk::PipelineStageFlags2::NONE,
    access: vk::AccessFlags2::empty(),
    layout: vk::ImageLayout::PRESENT_SRC_KHR,
};

/// Formats the tone-map pass can write: UNORM, because it encodes sRGB itself (exact OETF).
const PREFERRED_FORMATS: [vk::Format; 2] = [vk::Format::B8G8R8A8_UNORM, vk::Format::R8G8B8A8_UNORM];

/// A window's VkSurfaceKHR, checked to be presentable from Glint's queue family; destroyed on drop, after the
/// `Swapchain` that owns it has destroyed its swapchain.
pub struct Surface {
    loader: khr::surface::Instance,
    raw: vk::SurfaceKHR,
    device: Arc<Device>,
}

impl Surface {
    /// # Safety
    /// The window behind the handles must outlive the surface.
    pub unsafe fn new(device: &Arc<Device>, display: RawDisplayHandle, window: RawWindowHandle) -> Result<Self> {
        let instance = &device.instance;
        // SAFETY: the handles are valid (caller) and the instance was created with the
        // display's surface extensions (DeviceDesc::display).
        let raw = unsafe { ash_window::create_surface(&instance.entry, &instance.raw, display, window, None) }
            .context("vkCreate*SurfaceKHR")?;
        let loader = khr::surface::Instance::new(&instance.entry, &instance.raw);
        // SAFETY: valid physical device, queue family and surface.
        let supported =
            unsafe { loader.get_physical_device_surface_support(device.physical_device(), device.queue_family, raw) }
                .context("vkGetPhysicalDeviceSurfaceSupportKHR")?;
        if !supported {
            // SAFETY: the surface was just created and is unused.
            unsafe { loader.destroy_surface(raw, None) };
            return Err(Error::Unsupported(format!("'{}' cannot present to this window", device.info.name)));
        }
        Ok(Self { loader, raw, device: device.clone() })
    }

    fn capabilities(&self) -> Result<vk::SurfaceCapabilitiesKHR> {
        // SAFETY: valid physical device and surface.
        unsafe { self.loader.get_physical_device_surface_capabilities(self.device.physical_device(), self.raw) }
            .context("vkGetPhysicalDeviceSurfaceCapabilitiesKHR")
    }
}

impl Drop for Surface {
    fn drop(&mut self) {
        // SAFETY: the swapchain that used the surface is destroyed first (Swapchain field order).
        unsafe { self.loader.destroy_surface(self.raw, None) };
    }
}

/// One swapchain image as raw handles (owned by the swapchain).
#[derive(Clone, Copy, Debug)]
pub struct SwapchainImage {
    /// The swapchain's VkImage; valid until the swapchain is recreated or dropped.
    pub image: vk::Image,
    /// A 2D colour view of all of `image`, with the same lifetime.
    pub view: vk::ImageView,
    /// The swapchain's format (a UNORM format: the tone-map pass encodes sRGB itself).
    pub format: vk::Format,
    /// The image's size in pixels.
    pub extent: vk::Extent2D,
}

/// An image taken from `Swapchain::acquire`: render into it (waiting on `ready`, signalling `rendered`),
/// then give it back to `Swapchain::present`.
pub struct AcquiredImage {
    /// The image's index in the swapchain (`vkAcquireNextImageKHR`'s result).
    pub index: u32,
    /// Signalled when the image may be written; the frame's submission waits on it.
    pub ready: vk::Semaphore,
    /// The frame's submission signals this; presentation waits on it.
    pub rendered: vk::Semaphore,
    /// The image works but no longer matches the surface: recreate after presenting.
    pub suboptimal: bool,
    acquire_slot: usize,
}

/// A VkSwapchainKHR on its `Surface`, with one acquire semaphore per frame in flight and one render-finished
/// semaphore per image; `recreate` it when `acquire` or `present` reports it out of date or suboptimal.
pub struct Swapchain {
    loader: khr::swapchain::Device,
    raw: vk::SwapchainKHR,
    images: Vec<vk::Image>,
    views: Vec<vk::ImageView>,
    rendered: Vec<vk::Semaphore>,
    acquire: [vk::Semaphore; FRAMES_IN_FLIGHT],
    /// Timeline value of the submission that last waited on each acquire semaphore.
    acquire_used_by: [u64; FRAMES_IN_FLIGHT],
    next_acquire: usize,
    /// The images' format: B8G8R8A8_UNORM or R8G8B8A8_UNORM with sRGB non-linear colour space.
    pub format: vk::Format,
    /// The images' size in pixels, chosen when the swapchain was (re)built.
    pub extent: vk::Extent2D,
    /// FIFO with vsync; without, MAILBOX or else IMMEDIATE where the surface offers them (FIFO otherwise).
    pub present_mode: vk::PresentModeKHR,
    vsync: bool,
    // Last: the surface outlives the swapchain made from it.
    surface: Surface,
}

impl Swapchain {
    /// `extent` is the window's size in pixels (used when the surface leaves it to us).
    pub fn new(surface: Surface, extent: vk::Extent2D, vsync: bool) -> Result<Self> {
        let device = surface.device.clone();
        let loader = khr::swapchain::Device::new(&device.instance.raw, &device.raw);
        let semaphore = || {
            // SAFETY: valid device.
            unsafe { device.raw.create_semaphore(&vk::SemaphoreCreateInfo::default(), None) }
                .context("vkCreateSemaphore")
        };
        let acquire = [semaphore()?, semaphore()?];
        for (i, s) in acquire.iter().enumerate() {
            device.set_name(*s, &format!("swapchain acquire {i}"));
        }
        let mut swapchain = Self {
            loader,
            raw: vk::SwapchainKHR::null(),
            images: Vec::new(),
            views: Vec::new(),
            rendered: Vec::new(),
            acquire,
            acquire_used_by: [0; FRAMES_IN_FLIGHT],
            next_acquire: 0,
            format: vk::Format::UNDEFINED,
            extent,
            present_mode: vk::PresentModeKHR::FIFO,
            vsync,
            surface,
        };
        if !swapchain.build(extent)? {
            return Err(Error::Unsupported("the window has no area to present to".into()));
        }
        Ok(swapchain)
    }

    fn device(&self) -> &Arc<Device> {
        &self.surface.device
    }

    /// Rebuilds for a new window size (or after OUT_OF_DATE). Waits for the device to go idle:
    /// the old images may still be in use by frames in flight. Returns false, keeping the old
    /// swapchain, while the surface has no area (a minimised window).
    pub fn recreate(&mut self, extent: vk::Extent2D) -> Result<bool> {
        self.wait_idle()?;
        self.build(extent)
    }

    /// Every submission finished (timeline) and every queued present has consumed its wait
    /// semaphore (queue idle): only then may images, views and semaphores be destroyed.
    fn wait_idle(&self) -> Result<()> {
        let device = self.device();
        device.wait_for_all()?;
        // SAFETY: valid queue, locked for the call.
        device.with_queue(|queue| unsafe { device.raw.queue_wait_idle(queue) }).context("vkQueueWaitIdle")
    }

    fn build(&mut self, requested: vk::Extent2D) -> Result<bool> {
        let device = self.device().clone();
        let surface = &self.surface;
        let physical = device.physical_device();
        let caps = surface.capabilities()?;
        // SAFETY: valid physical device and surface.
        let formats = unsafe { surface.loader.get_physical_device_surface_formats(physical, surface.raw) }
            .context("vkGetPhysicalDeviceSurfaceFormatsKHR")?;
        // SAFETY: as above.
        let modes = unsafe { surface.loader.get_physical_device_surface_present_modes(physical, surface.raw) }
            .context("vkGetPhysicalDeviceSurfacePresentModesKHR")?;
        let format = PREFERRED_FORMATS
            .iter()
            .find_map(|f| formats.iter().find(|s| s.format == *f && s.color_space == vk::ColorSpaceKHR::SRGB_NONLINEAR))
            .copied()
            .ok_or_else(|| Error::Unsupported("the window offers no 8-bit UNORM swapchain format".into()))?;
        self.present_mode = if self.vsync {
            vk::PresentModeKHR::FIFO
        } else {
            [vk::PresentModeKHR::MAILBOX, vk::PresentModeKHR::IMMEDIATE]
                .into_iter()
                .find(|m| modes.contains(m))
                .unwrap_or(vk::PresentModeKHR::FIFO)
        };
        let extent = if caps.current_extent.width != u32::MAX {
            caps.current_extent
        } else {
            vk::Extent2D {
                width: requested.width.clamp(caps.min_image_extent.width, caps.max_image_extent.width),
                height: requested.height.clamp(caps.min_image_extent.height, caps.max_image_extent.height),
            }
        };
        if extent.width == 0 || extent.height == 0 {
            return Ok(false);
        }
        let mut image_count = caps.min_image_count + 1;
        if caps.max_image_count != 0 {
            image_count = image_count.min(caps.max_image_count);
        }
        let composite = [vk::CompositeAlphaFlagsKHR::OPAQUE, vk::CompositeAlphaFlagsKHR::INHERIT]
            .into_iter()
            .find(|c| caps.supported_composite_alpha.contains(*c))
            .unwrap_or(vk::CompositeAlphaFlagsKHR::OPAQUE);
        let old = self.raw;
        let info = vk::SwapchainCreateInfoKHR::default()
            .surface(surface.raw)
            .min_image_count(image_count)
            .image_format(format.format)
            .image_color_space(format.color_space)
            .image_extent(extent)
            .image_array_layers(1)
            .image_usage(vk::ImageUsageFlags::COLOR_ATTACHMENT)
            .image_sharing_mode(vk::SharingMode::EXCLUSIVE)
            .pre_transform(caps.current_transform)
            .composite_alpha(composite)
            .present_mode(self.present_mode)
            .clipped(true)
            .old_swapchain(old);
        // SAFETY: create info points at live locals; the old swapchain is retired by this call.
        let raw = unsafe { self.loader.create_swapchain(&info, None) }.context("vkCreateSwapchainKHR")?;
        self.destroy_images();
        if old != vk::SwapchainKHR::null() {
            // SAFETY: callers waited for the device (recreate) so nothing uses the old images.
            unsafe { self.loader.destroy_swapchain(old, None) };
        }
        self.raw = raw;
        // SAFETY: valid swapchain.
        self.images = unsafe { self.loader.get_swapchain_images(raw) }.context("vkGetSwapchainImagesKHR")?;
        for (i, &image) in self.images.iter().enumerate() {
            let view_info = vk::ImageViewCreateInfo::default()
                .image(image)
                .view_type(vk::ImageViewType::TYPE_2D)
                .format(format.format)
                .subresource_range(super::image::full_range(vk::ImageAspectFlags::COLOR, 1));
            // SAFETY: the image belongs to the new swapchain.
            let view = unsafe { device.raw.create_image_view(&view_info, None) }.context("vkCreateImageView")?;
            // SAFETY: valid device.
            let semaphore = unsafe { device.raw.create_semaphore(&vk::SemaphoreCreateInfo::default(), None) }
                .context("vkCreateSemaphore")?;
            device.set_name(image, &format!("swapchain image {i}"));
            device.set_name(semaphore, &format!("swapchain image {i} rendered"));
            self.views.push(view);
            self.rendered.push(semaphore);
        }
        self.format = format.format;
        self.extent = extent;
        log::info!(
            "swapchain {}×{} {:?} {:?}, {} images",
            extent.width,
            extent.height,
            format.format,
            self.present_mode,
            self.images.len()
        );
        Ok(true)
    }

    fn destroy_images(&mut self) {
        let device = &self.surface.device;
        // SAFETY: only called when no submission uses the views or semaphores (after a wait).
        unsafe {
            for view in self.views.drain(..) {
                device.raw.destroy_image_view(view, None);
            }
            for semaphore in self.rendered.drain(..) {
                device.raw.destroy_semaphore(semaphore, None);
            }
        }
    }

    /// The next image, or `None` when the swapchain is out of date (recreate, then retry).
    pub fn acquire(&mut self) -> Result<Option<AcquiredImage>> {
        let slot = self.next_acquire;
        // The semaphore is free once the frame that waited on it has finished.
        self.device().wait_for(self.acquire_used_by[slot])?;
        let ready = self.acquire[slot];
        // SAFETY: valid swapchain; the semaphore is unsignalled and not waited on by anything.
        match unsafe { self.loader.acquire_next_image(self.raw, u64::MAX, ready, vk::Fence::null()) } {
            Ok((index, suboptimal)) => {
                self.next_acquire = (slot + 1) % FRAMES_IN_FLIGHT;
                Ok(Some(AcquiredImage {
                    index,
                    ready,
                    rendered: self.rendered[index as usize],
                    suboptimal,
                    acquire_slot: slot,
                }))
            }
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(None),
            Err(result) => Err(Error::from_vk("vkAcquireNextImageKHR", result)),
        }
    }

    /// The acquired image, its view, format and extent; it must reach `PRESENT` before
    /// `present` (the renderer's `RenderTarget::presentable` says so).
    pub fn image(&self, image: &AcquiredImage) -> SwapchainImage {
        SwapchainImage {
            image: self.images[image.index as usize],
            view: self.views[image.index as usize],
            format: self.format,
            extent: self.extent,
        }
    }

    /// Queues the image for display after `image.rendered` is signalled by the submission
    /// with timeline value `submitted`. Returns whether the swapchain should be recreated.
    pub fn present(&mut self, image: AcquiredImage, submitted: u64) -> Result<bool> {
        self.acquire_used_by[image.acquire_slot] = submitted;
        let waits = [image.rendered];
        let swapchains = [self.raw];
        let indices = [image.index];
        let info =
            vk::PresentInfoKHR::default().wait_semaphores(&waits).swapchains(&swapchains).image_indices(&indices);
        // SAFETY: the queue is locked for the call; the image was acquired from this swapchain.
        let result = self.device().with_queue(|queue| unsafe { self.loader.queue_present(queue, &info) });
        match result {
            Ok(suboptimal) => Ok(suboptimal || image.suboptimal),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(true),
            Err(result) => Err(Error::from_vk("vkQueuePresentKHR", result)),
        }
    }
}

impl Drop for Swapchain {
    fn drop(&mut self) {
        // Shutdown: wait for every frame and present, then destroy (STYLE.md §2.3 allows it).
        if let Err(e) = self.wait_idle() {
            log::error!("waiting for the device before destroying the swapchain failed: {e}");
        }
        let device = self.surface.device.clone();
        self.destroy_images();
        // SAFETY: nothing uses the swapchain or the acquire semaphores any more.
        unsafe {
            self.loader.destroy_swapchain(self.raw, None);
            for s in self.acquire {
                device.raw.destroy_semaphore(s, None);
            }
        }
    }
}
