//! `Image` + `ImageDesc`: a 2D VkImage (optionally multisampled), its default view and memory.

use std::sync::Arc;

use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Error, Result, VkContext};
use super::format::aspect_of;

/// What an `Image` is created with: size, format, usage, sample and mip counts, and whether it is a cube map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ImageDesc {
    /// Width and height of mip level 0, in texels.
    pub extent: vk::Extent2D,
    /// The texel format; it also decides the aspect (`aspect`).
    pub format: vk::Format,
    /// The Vulkan usage flags (empty from `d2` and `cube`: set them with `usage`).
    pub usage: vk::ImageUsageFlags,
    /// Samples per texel: `TYPE_1` unless the image is a multisampled attachment (which has one mip level).
    pub samples: vk::SampleCountFlags,
    /// The number of mip levels (1 from `d2` and `cube`; `full_mips` for a full chain).
    pub mip_levels: u32,
    /// Also viewable as a storage image in the format's UNORM twin (MUTABLE_FORMAT |
    /// EXTENDED_USAGE), so an sRGB image can be written by compute shaders.
    pub mutable_format: bool,
    /// A cube map: six square layers, CUBE_COMPATIBLE, default view of type CUBE.
    pub cube: bool,
    /// Layers of a 2D array image (1 for a plain 2D image).
    pub array_layers: u32,
    /// The default view is a 2D array (even of one layer), for `sampler2DArray*` bindings.
    pub array: bool,
    /// The default view's component mapping (r, g, b, a); identity unless set.
    pub swizzle: [vk::ComponentSwizzle; 4],
}

impl ImageDesc {
    /// A single-sampled `width` × `height` 2D image with one mip level and no usage yet.
    pub fn d2(width: u32, height: u32, format: vk::Format) -> Self {
        Self {
            extent: vk::Extent2D { width, height },
            format,
            usage: vk::ImageUsageFlags::empty(),
            samples: vk::SampleCountFlags::TYPE_1,
            mip_levels: 1,
            mutable_format: false,
            cube: false,
            array_layers: 1,
            array: false,
            swizzle: [vk::ComponentSwizzle::IDENTITY; 4],
        }
    }
    /// A `layers`-layer 2D array image.
    pub fn d2_array(width: u32, height: u32, layers: u32, format: vk::Format) -> Self {
        Self { array_layers: layers.max(1), array: true, ..Self::d2(width, height, format) }
    }
    /// A size × size cube map.
    pub fn cube(size: u32, format: vk::Format) -> Self {
        Self { cube: true, ..Self::d2(size, size, format) }
    }
    /// The number of array layers: 6 for a cube map, otherwise `array_layers`.
    pub fn layers(&self) -> u32 {
        if self.cube {
            6
        } else {
            self.array_layers
        }
    }
    /// Sets the default view's component mapping (r, g, b, a).
    pub fn swizzle(mut self, swizzle: [vk::ComponentSwizzle; 4]) -> Self {
        self.swizzle = swizzle;
        self
    }
    /// Sets `mutable_format`, so the image can also be viewed as a storage image in its format's UNORM twin.
    pub fn mutable_format(mut self) -> Self {
        self.mutable_format = true;
        self
    }
    /// Replaces the usage flags with `usage`.
    pub fn usage(mut self, usage: vk::ImageUsageFlags) -> Self {
        self.usage = usage;
        self
    }
    /// A full mip chain down to 1×1.
    pub fn full_mips(mut self) -> Self {
        self.mip_levels = 32 - self.extent.width.max(self.extent.height).max(1).leading_zeros();
        self
    }
    /// Sets the sample count; a multisampled image must keep a single mip level.
    pub fn samples(mut self, samples: vk::SampleCountFlags) -> Self {
        self.samples = samples;
        self
    }
    /// The format's aspects: DEPTH (and STENCIL) for depth formats, COLOR otherwise.
    pub fn aspect(&self) -> vk::ImageAspectFlags {
        aspect_of(self.format)
    }
}

/// A 2D or cube VkImage in device-local memory with its default view, created in `VK_IMAGE_LAYOUT_UNDEFINED`;
/// callers track its layout (`Access`). Dropping it hands view, image and memory to the device's deletion
/// queue, which destroys them once the GPU has finished every submission made before the drop.
pub struct Image {
    pub(crate) raw: vk::Image,
    pub(crate) view: vk::ImageView,
    allocation: Option<Allocation>,
    /// The description the image was created with.
    pub desc: ImageDesc,
    device: Arc<Device>,
}

impl Image {
    /// Creates the image, its memory (a dedicated allocation for attachments) and its default view; `name`
    /// labels them in debug tools and in `Error::Allocation`.
    pub fn new(device: &Arc<Device>, desc: ImageDesc, name: &str) -> Result<Self> {
        let mut flags = if desc.mutable_format {
            vk::ImageCreateFlags::MUTABLE_FORMAT | vk::ImageCreateFlags::EXTENDED_USAGE
        } else {
            vk::ImageCreateFlags::empty()
        };
        if desc.cube {
            flags |= vk::ImageCreateFlags::CUBE_COMPATIBLE;
        }
        let info = vk::ImageCreateInfo::default()
            .flags(flags)
            .image_type(vk::ImageType::TYPE_2D)
            .format(desc.format)
            .extent(vk::Extent3D { width: desc.extent.width, height: desc.extent.height, depth: 1 })
            .mip_levels(desc.mip_levels)
            .array_layers(desc.layers())
            .samples(desc.samples)
            .tiling(vk::ImageTiling::OPTIMAL)
            .usage(desc.usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE)
            .initial_layout(vk::ImageLayout::UNDEFINED);
        // SAFETY: valid device and create info.
        let raw = unsafe { device.raw.create_image(&info, None) }.context("vkCreateImage")?;
        // SAFETY: raw was just created on this device.
        let requirements = unsafe { device.raw.get_image_memory_requirements(raw) };
        // Render targets are large and come and go with the window size: a dedicated allocation
        // returns its memory when the target is dropped, where a sub-allocated block would stay
        // allocated (on CPU devices, resident) until the allocator happens to free the block.
        let attachment = vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT;
        let allocation_scheme = if desc.usage.intersects(attachment) {
            AllocationScheme::DedicatedImage(raw)
        } else {
            AllocationScheme::GpuAllocatorManaged
        };
        let allocation = device
            .allocator()
            .allocate(&AllocationCreateDesc {
                name,
                requirements,
                location: MemoryLocation::GpuOnly,
                linear: false,
                allocation_scheme,
            })
            .map_err(|source| {
                // SAFETY: raw is unused and unbound.
                unsafe { device.raw.destroy_image(raw, None) };
                Error::Allocation { name: name.to_string(), source }
            })?;
        super::huge_pages::advise_device_memory(device, &allocation);
        // SAFETY: the allocation satisfies the queried requirements.
        unsafe { device.raw.bind_image_memory(raw, allocation.memory(), allocation.offset()) }
            .context("vkBindImageMemory")?;
        // A mutable-format image may carry STORAGE usage its own format lacks (sRGB); its default
        // view is for sampling only.
        let mut view_usage = vk::ImageViewUsageCreateInfo::default().usage(desc.usage & !vk::ImageUsageFlags::STORAGE);
        let mut view_info = vk::ImageViewCreateInfo::default()
            .image(raw)
            .view_type(if desc.cube {
                vk::ImageViewType::CUBE
            } else if desc.array {
                vk::ImageViewType::TYPE_2D_ARRAY
            } else {
                vk::ImageViewType::TYPE_2D
            })
            .format(desc.format)
            .components(vk::ComponentMapping {
                r: desc.swizzle[0],
                g: desc.swizzle[1],
                b: desc.swizzle[2],
                a: desc.swizzle[3],
            })
            .subresource_range(full_range(desc.aspect(), desc.mip_levels));
        if desc.mutable_format {
            view_info = view_info.push_next(&mut view_usage);
        }
        // SAFETY: raw is bound to memory; the view covers its subresources.
        let view = unsafe { device.raw.create_image_view(&view_info, None) }.context("vkCreateImageView")?;
        device.set_name(raw, name);
        device.set_name(view, &format!("{name} view"));
        device.count_created(ObjectKind::Image);
        Ok(Self { raw, view, allocation: Some(allocation), desc, device: device.clone() })
    }

    /// The VkImage handle, owned by this `Image`: never destroy it yourself.
    pub fn raw(&self) -> vk::Image {
        self.raw
    }
    /// The default view: every mip level and layer in the image's own format, of type 2D or CUBE. On a
    /// mutable-format image it has no STORAGE usage (it is for sampling); it is owned by this `Image`.
    pub fn view(&self) -> vk::ImageView {
        self.view
    }
    /// The size of mip level 0.
    pub fn extent(&self) -> vk::Extent2D {
        self.desc.extent
    }
}

/// The subresource range of `aspect` over the first `mip_levels` levels and every array layer.
pub fn full_range(aspect: vk::ImageAspectFlags, mip_levels: u32) -> vk::ImageSubresourceRange {
    vk::ImageSubresourceRange::default()
        .aspect_mask(aspect)
        .level_count(mip_levels)
        .layer_count(vk::REMAINING_ARRAY_LAYERS)
}

impl Drop for Image {
    fn drop(&mut self) {
        if let Some(allocation) = self.allocation.take() {
            // The view goes first in the queue so it is destroyed before its image.
            self.device.defer_destroy_uncounted(Garbage::ImageView(self.view));
            self.device.defer_destroy(ObjectKind::Image, Garbage::Image(self.raw, allocation));
        }
    }
}

/// A view of some mip levels of an `Image`, possibly in another (compatible) format; for cube
/// and array images a 2D-array view of all layers (for storage writes and texel fetches).
pub struct ImageView {
    pub(crate) raw: vk::ImageView,
    device: Arc<Device>,
}

impl ImageView {
    /// A view of `mip_count` levels from `base_mip` of `image`, in `format` (its own, or for a mutable-format
    /// image a compatible one) with `usage`, a subset of the image's. `image` must stay alive while the view is used.
    pub fn new(
        device: &Arc<Device>,
        image: &Image,
        format: vk::Format,
        (base_mip, mip_count): (u32, u32),
        usage: vk::ImageUsageFlags,
        name: &str,
    ) -> Result<Self> {
        let mut view_usage = vk::ImageViewUsageCreateInfo::default().usage(usage);
        let info = vk::ImageViewCreateInfo::default()
            .image(image.raw)
            .view_type(if image.desc.cube || image.desc.array {
                vk::ImageViewType::TYPE_2D_ARRAY
            } else {
                vk::ImageViewType::TYPE_2D
            })
            .format(format)
            .subresource_range(full_range(image.desc.aspect(), mip_count).base_mip_level(base_mip))
            .push_next(&mut view_usage);
        // SAFETY: the image is alive and bound; the range lies within its levels.
        let raw = unsafe { device.raw.create_image_view(&info, None) }.context("vkCreateImageView")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::ImageView);
        Ok(Self { raw, device: device.clone() })
    }

    /// A 2D view of one array layer of `image` (all its levels), e.g. to render into it.
    pub fn layer(device: &Arc<Device>, image: &Image, layer: u32, name: &str) -> Result<Self> {
        let info = vk::ImageViewCreateInfo::default()
            .image(image.raw)
            .view_type(vk::ImageViewType::TYPE_2D)
            .format(image.desc.format)
            .subresource_range(
                full_range(image.desc.aspect(), image.desc.mip_levels).base_array_layer(layer).layer_count(1),
            );
        // SAFETY: the image is alive and bound; the layer lies within it.
        let raw = unsafe { device.raw.create_image_view(&info, None) }.context("vkCreateImageView")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::ImageView);
        Ok(Self { raw, device: device.clone() })
    }

    /// The VkImageView handle, owned by this `ImageView`: never destroy it yourself.
    pub fn raw(&self) -> vk::ImageView {
        self.raw
    }
}

impl Drop for ImageView {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::ImageView, Garbage::ImageView(self.raw));
    }
}
