//! Scene images on the GPU: one image per (scene image, colour space) in use, full mip chains
//! generated on the GPU, samplers from the glTF sampler state, and neutral 1×1 fallbacks.
//! `TextureStore` holds a scene's textures by handle.

use std::borrow::Cow;
use std::collections::HashMap;
use std::sync::Arc;

use ash::vk;

use super::mipmaps::MipGenerator;
use super::texture_channels;
use crate::gpu::upload::Uploader;
use crate::gpu::{Access, Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::scene::texture::{Filter, ImageData, SamplerInfo, Wrap};
use crate::scene::Image as SceneImage;

/// Where the uploader reads decoded images from. `Consumed` frees each image's texels as soon
/// as its last GPU copy exists, so decoded and GPU copies of every texture are never all
/// resident at once (DamagedHelmet: −75 MiB peak RSS; `texture_upload`).
pub enum SceneImages<'a> {
    Borrowed(&'a [SceneImage]),
    Consumed(&'a mut [SceneImage]),
}

/// The set-1 binding of a material texture slot (`si::BINDING_*_TEXTURE`).
pub(crate) fn slot_binding(slot_index: usize) -> u32 {
    crate::shader_interface::BINDING_BASE_COLOR_TEXTURE + slot_index as u32
}

/// What a slot samples when the material has no texture there: neutral for its factor.
pub(crate) fn slot_fallback(slot: crate::scene::TextureSlot) -> Fallback {
    use crate::scene::TextureSlot;
    match slot {
        TextureSlot::Normal | TextureSlot::ClearcoatNormal => Fallback::FlatNormal,
        _ => Fallback::White,
    }
}

/// The 1×1 textures used where a material has no texture (or its image failed to load).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Fallback {
    /// (1, 1, 1, 1): neutral for factors multiplied by a texture.
    White,
    /// (0.5, 0.5, 1): the unperturbed tangent-space normal.
    FlatNormal,
}

fn filter(f: Filter) -> vk::Filter {
    match f {
        Filter::Nearest => vk::Filter::NEAREST,
        Filter::Linear => vk::Filter::LINEAR,
    }
}

fn wrap(w: Wrap) -> vk::SamplerAddressMode {
    match w {
        Wrap::Repeat => vk::SamplerAddressMode::REPEAT,
        Wrap::MirroredRepeat => vk::SamplerAddressMode::MIRRORED_REPEAT,
        Wrap::ClampToEdge => vk::SamplerAddressMode::CLAMP_TO_EDGE,
    }
}

pub fn sampler_desc(info: &SamplerInfo, max_anisotropy: u32) -> SamplerDesc {
    SamplerDesc {
        mag_filter: filter(info.mag),
        min_filter: filter(info.min),
        mipmap_mode: info.mipmap.map(|m| match m {
            Filter::Nearest => vk::SamplerMipmapMode::NEAREST,
            Filter::Linear => vk::SamplerMipmapMode::LINEAR,
        }),
        address_u: wrap(info.wrap_u),
        address_v: wrap(info.wrap_v),
        max_anisotropy: if info.min == Filter::Linear { max_anisotropy.min(16) } else { 0 },
        compare: None,
    }
}

/// Texels and Vulkan format for an image in a colour space; 16-bit colour (sRGB) images are
/// reduced to 8-bit sRGB since Vulkan has no 16-bit sRGB format.
/// 8-bit data is borrowed, not copied: a copy would be one more texture-sized buffer at peak.
fn texels(image: &SceneImage, srgb: bool) -> (vk::Format, Cow<'_, [u8]>) {
    match (&image.data, srgb) {
        (ImageData::Rgba8(data), true) => (vk::Format::R8G8B8A8_SRGB, Cow::Borrowed(data)),
        (ImageData::Rgba8(data), false) => (vk::Format::R8G8B8A8_UNORM, Cow::Borrowed(data)),
        (ImageData::Rgba16(data), true) => (
            vk::Format::R8G8B8A8_SRGB,
            Cow::Owned(data.iter().map(|&v| ((v as u32 * 255 + 32767) / 65535) as u8).collect()),
        ),
        (ImageData::Rgba16(data), false) => {
            (vk::Format::R16G16B16A16_UNORM, Cow::Owned(data.iter().flat_map(|v| v.to_le_bytes()).collect()))
        }
    }
}

/// Halves an image until both sides fit `max` (box filter through the `image` crate).
fn fit(image: &SceneImage, max: u32) -> Option<SceneImage> {
    if image.width <= max && image.height <= max {
        return None;
    }
    let scale = (max as f64 / image.width.max(image.height) as f64).min(1.0);
    let (w, h) = (((image.width as f64 * scale) as u32).max(1), ((image.height as f64 * scale) as u32).max(1));
    let data = match &image.data {
        ImageData::Rgba8(d) => {
            let buffer = image::RgbaImage::from_raw(image.width, image.height, d.clone())?;
            ImageData::Rgba8(image::imageops::resize(&buffer, w, h, image::imageops::FilterType::Triangle).into_raw())
        }
        ImageData::Rgba16(d) => {
            let buffer = image::ImageBuffer::<image::Rgba<u16>, _>::from_raw(image.width, image.height, d.clone())?;
            ImageData::Rgba16(image::imageops::resize(&buffer, w, h, image::imageops::FilterType::Triangle).into_raw())
        }
    };
    Some(SceneImage { name: image.name.clone(), width: w, height: h, data })
}

/// Uploads one image in one colour space with its full mip chain, in its own submission (so at
/// most two images' staging memory is alive at a time instead of every texture's: DamagedHelmet
/// peak RSS 401 → 369 MiB). A linear 8-bit image of which only one or two of `channels` are
/// read is stored in those alone (`texture_channels`). Returns the image, the channels it
/// holds, and a warning when it had to be downscaled to the device limit.
pub(crate) fn upload_image(
    device: &Arc<Device>,
    source: &SceneImage,
    srgb: bool,
    channels: u8,
    mipgen: &dyn Fn() -> Result<Arc<MipGenerator>>,
) -> Result<(Image, u8, Option<String>)> {
    let max = device.info.max_image_dimension_2d;
    let resized = fit(source, max);
    let warning = resized.is_some().then(|| {
        format!(
            "image '{}' ({}x{}) exceeds the device limit of {max} and was downscaled",
            source.name, source.width, source.height
        )
    });
    let source = resized.as_ref().unwrap_or(source);
    // Packed to the channels read of it, where the mip generator can write the packed format.
    let packed = match (&source.data, srgb) {
        (ImageData::Rgba8(data), false) if device.info.packed_storage => {
            texture_channels::pack(source.width, source.height, data, channels)
        }
        _ => None,
    };
    let held = if packed.is_some() { channels } else { texture_channels::RGBA };
    let (format, bytes, swizzle) = match packed {
        Some(p) => (p.format, Cow::Owned(p.texels), p.swizzle),
        None => {
            let (format, bytes) = texels(source, srgb);
            (format, bytes, [vk::ComponentSwizzle::IDENTITY; 4])
        }
    };
    let compute_mips = MipGenerator::supports(device, format);
    let mut desc = ImageDesc::d2(source.width, source.height, format)
        .usage(
            vk::ImageUsageFlags::SAMPLED
                | vk::ImageUsageFlags::TRANSFER_DST
                | if compute_mips { vk::ImageUsageFlags::STORAGE } else { vk::ImageUsageFlags::TRANSFER_SRC },
        )
        .full_mips()
        .swizzle(swizzle);
    if compute_mips && format == vk::Format::R8G8B8A8_SRGB {
        desc = desc.mutable_format();
    }
    let name = format!("{} ({})", source.name, if srgb { "sRGB" } else { "linear" });
    let image = Image::new(device, desc, &name)?;
    let mut own = Uploader::new(device);
    if compute_mips {
        own.image_base_level(&image, &bytes, Access::COMPUTE_SAMPLED, &name)?;
        drop(bytes);
        own.finish()?;
        mipgen()?.generate(&image, Access::FRAGMENT_SAMPLED)?;
    } else {
        own.image(&image, &bytes, Access::FRAGMENT_SAMPLED, &name)?;
        drop(bytes);
        own.finish()?;
    }
    Ok((image, held, warning))
}

/// A texture of a live scene: an image in one colour space and how it is sampled.
pub(crate) struct GpuTexture {
    pub image: Arc<Image>,
    pub sampler: Arc<Sampler>,
    pub srgb: bool,
    /// `texture_channels` bits the image holds (all but where a scene's upload packed it).
    pub channels: u8,
}

/// A scene's textures by handle index (`None` once removed), the samplers they share, and the
/// fallbacks bound where a material has no texture.
pub(crate) struct TextureStore {
    pub textures: Vec<Option<GpuTexture>>,
    samplers: HashMap<SamplerInfo, Arc<Sampler>>,
    /// Anisotropic filtering where the device does it in hardware. On CPU devices it is off:
    /// lavapipe (Mesa 22.3) took over 60 s for one 1280x720 frame of DamagedHelmet with 16x
    /// anisotropy, against 0.6 s without.
    anisotropy: u32,
    white: Image,
    flat_normal: Image,
    fallback_sampler: Sampler,
}

impl TextureStore {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let mut uploader = Uploader::new(device);
        let mut solid = |rgba: [u8; 4], name: &str| -> Result<Image> {
            let desc = ImageDesc::d2(1, 1, vk::Format::R8G8B8A8_UNORM)
                .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST);
            let image = Image::new(device, desc, name)?;
            uploader.image(&image, &rgba, Access::FRAGMENT_SAMPLED, name)?;
            Ok(image)
        };
        let white = solid([255, 255, 255, 255], "fallback white")?;
        let flat_normal = solid([128, 128, 255, 255], "fallback flat normal")?;
        uploader.finish()?;
        let anisotropy =
            if device.info.device_type == vk::PhysicalDeviceType::CPU { 0 } else { device.info.max_anisotropy };
        Ok(Self {
            textures: Vec::new(),
            samplers: HashMap::new(),
            anisotropy,
            white,
            flat_normal,
            fallback_sampler: Sampler::new(device, sampler_desc(&SamplerInfo::default(), 0), "fallback sampler")?,
        })
    }

    /// The shared sampler for `info`, created on first use.
    pub fn sampler(&mut self, device: &Arc<Device>, info: SamplerInfo) -> Result<Arc<Sampler>> {
        if let Some(sampler) = self.samplers.get(&info) {
            return Ok(sampler.clone());
        }
        let sampler = Arc::new(Sampler::new(device, sampler_desc(&info, self.anisotropy), &format!("{info:?}"))?);
        self.samplers.insert(info, sampler.clone());
        Ok(sampler)
    }

    /// Adds a texture; returns its index.
    pub fn push(&mut self, texture: GpuTexture) -> usize {
        self.textures.push(Some(texture));
        self.textures.len() - 1
    }

    /// The image and sampler of texture `index`, or the fallback.
    pub fn resolve(&self, index: Option<usize>, fallback: Fallback) -> (&Image, &Sampler) {
        match index.and_then(|i| self.textures.get(i)).and_then(Option::as_ref) {
            Some(t) => (&t.image, &t.sampler),
            None => match fallback {
                Fallback::White => (&self.white, &self.fallback_sampler),
                Fallback::FlatNormal => (&self.flat_normal, &self.fallback_sampler),
            },
        }
    }
}
