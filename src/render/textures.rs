//! Scene images on the GPU: one image per (scene image, colour space) in use, full mip chains
//! generated on the GPU, samplers from the glTF sampler state, and neutral 1×1 fallbacks.
//! `TextureStore` holds a scene's textures by handle.

use std::collections::HashMap;
use std::sync::Arc;

use ash::vk;

use super::mipmaps::MipGenerator;
use super::texture_channels::{self, Packing};
use crate::gpu::stream_upload::{stream_base_level, ThenLevels, CHUNK_BYTES};
use crate::gpu::upload::Uploader;
use crate::gpu::{Access, Device, Error, Image, ImageDesc, Result, Sampler, SamplerDesc};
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

/// Where a GPU copy's level-0 texels come from. They are written a chunk of rows at a time
/// straight into staging memory (`stream_upload`), packed or converted on the way, so that no
/// second whole copy of the image exists.
enum Texels<'a> {
    /// 8-bit RGBA as decoded.
    Rgba8(&'a [u8]),
    /// 8-bit RGBA stored as the one or two channels read of it (`texture_channels`).
    Packed(&'a [u8], Packing),
    /// 16-bit RGBA reduced to 8 bits, for sRGB: Vulkan has no 16-bit sRGB format.
    Rgba16As8(&'a [u16]),
    /// 16-bit RGBA, little-endian.
    Rgba16(&'a [u16]),
}

impl Texels<'_> {
    /// Writes the rows from `first_row` on that fit `out` (whole rows of `width` texels).
    fn write_rows(&self, width: u32, first_row: u32, out: &mut [u8]) {
        let first = first_row as usize * width as usize * 4; // RGBA values before the row
        match self {
            Texels::Rgba8(data) => out.copy_from_slice(&data[first..first + out.len()]),
            Texels::Packed(data, packing) => {
                let values = out.len() / packing.texel_bytes() * 4;
                packing.pick_into(&data[first..first + values], out);
            }
            Texels::Rgba16As8(data) => {
                for (o, &v) in out.iter_mut().zip(&data[first..]) {
                    *o = ((v as u32 * 255 + 32767) / 65535) as u8;
                }
            }
            Texels::Rgba16(data) => {
                for (o, &v) in out.chunks_exact_mut(2).zip(&data[first..]) {
                    o.copy_from_slice(&v.to_le_bytes());
                }
            }
        }
    }
}

/// The Vulkan format, default view swizzle and texel source of an image in a colour space. A
/// linear 8-bit image of which only one or two of `channels` are read is stored in those alone
/// where the mip generator can write the packed format; the channels held are returned last.
fn texels(
    image: &SceneImage,
    srgb: bool,
    channels: u8,
    packed_storage: bool,
) -> (vk::Format, [vk::ComponentSwizzle; 4], Texels<'_>, u8) {
    let identity = [vk::ComponentSwizzle::IDENTITY; 4];
    let all = texture_channels::RGBA;
    match (&image.data, srgb) {
        (ImageData::Rgba8(data), true) => (vk::Format::R8G8B8A8_SRGB, identity, Texels::Rgba8(data), all),
        (ImageData::Rgba8(data), false) => match texture_channels::packing(channels).filter(|_| packed_storage) {
            Some(packing) => (packing.format, packing.swizzle, Texels::Packed(data, packing), channels),
            None => (vk::Format::R8G8B8A8_UNORM, identity, Texels::Rgba8(data), all),
        },
        (ImageData::Rgba16(data), true) => (vk::Format::R8G8B8A8_SRGB, identity, Texels::Rgba16As8(data), all),
        (ImageData::Rgba16(data), false) => (vk::Format::R16G16B16A16_UNORM, identity, Texels::Rgba16(data), all),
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
            // A view of the texels, not a copy: an image past the device limit is large.
            let buffer = image::ImageBuffer::<image::Rgba<u8>, _>::from_raw(image.width, image.height, &d[..])?;
            ImageData::Rgba8(image::imageops::resize(&buffer, w, h, image::imageops::FilterType::Triangle).into_raw())
        }
        ImageData::Rgba16(d) => {
            let buffer = image::ImageBuffer::<image::Rgba<u16>, _>::from_raw(image.width, image.height, &d[..])?;
            ImageData::Rgba16(image::imageops::resize(&buffer, w, h, image::imageops::FilterType::Triangle).into_raw())
        }
    };
    Some(SceneImage { name: image.name.clone(), width: w, height: h, data })
}

/// Uploads one image in one colour space with its full mip chain, its level 0 streamed through
/// two small staging chunks (`stream_upload`). A linear 8-bit image of which only one or two of
/// `channels` are read is stored in those alone (`texture_channels`). Returns the image, the
/// channels it holds, and a warning when it had to be downscaled to the device limit.
pub(crate) fn upload_image(
    device: &Arc<Device>,
    source: &SceneImage,
    srgb: bool,
    channels: u8,
    mipgen: &dyn Fn() -> Result<Arc<MipGenerator>>,
) -> Result<(Image, u8, Option<String>)> {
    let values = match &source.data {
        ImageData::Rgba8(data) => data.len(),
        ImageData::Rgba16(data) => data.len(),
    };
    if source.width == 0 || source.height == 0 || values != source.width as usize * source.height as usize * 4 {
        return Err(Error::Unsupported(format!(
            "image '{}' holds {values} channel values, not the {}x{}x4 its size needs",
            source.name, source.width, source.height
        )));
    }
    let max = device.info.max_image_dimension_2d;
    let resized = fit(source, max);
    let warning = resized.is_some().then(|| {
        format!(
            "image '{}' ({}x{}) exceeds the device limit of {max} and was downscaled",
            source.name, source.width, source.height
        )
    });
    let source = resized.as_ref().unwrap_or(source);
    let (format, swizzle, texels, held) = texels(source, srgb, channels, device.info.packed_storage);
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
    let then = if compute_mips {
        ThenLevels::Level0(Access::COMPUTE_SAMPLED)
    } else {
        ThenLevels::BlitMips(Access::FRAGMENT_SAMPLED)
    };
    let width = source.width;
    stream_base_level(device, &image, CHUNK_BYTES, &mut |row, out| texels.write_rows(width, row, out), then, &name)?;
    if compute_mips {
        mipgen()?.generate(&image, Access::FRAGMENT_SAMPLED)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    const RGBA_ALL: u8 = texture_channels::RGBA;

    /// A 3×4 image whose every channel value is distinct: rows 1–2 written from each source.
    fn rows_1_and_2(data: ImageData, srgb: bool, channels: u8) -> (vk::Format, Vec<u8>) {
        let image = SceneImage { name: "rows".into(), width: 3, height: 4, data };
        let (format, _, texels, _) = texels(&image, srgb, channels, true);
        let texel = crate::gpu::format::bytes_per_texel(format).expect("a known format") as usize;
        let mut out = vec![0; 2 * 3 * texel];
        texels.write_rows(3, 1, &mut out);
        (format, out)
    }

    #[test]
    fn an_image_past_the_limit_is_halved_to_fit_and_one_within_it_is_left_alone() {
        let grey = SceneImage { name: "wide".into(), width: 8, height: 4, data: ImageData::Rgba8(vec![90; 8 * 4 * 4]) };
        let fitted = fit(&grey, 4).expect("8 texels wide is past a limit of 4");
        assert_eq!((fitted.width, fitted.height), (4, 2));
        assert_eq!(fitted.data, ImageData::Rgba8(vec![90; 4 * 2 * 4]), "a constant image stays constant");
        let deep = SceneImage { data: ImageData::Rgba16(vec![4000; 8 * 4 * 4]), ..grey.clone() };
        assert_eq!(fit(&deep, 4).expect("past the limit").data, ImageData::Rgba16(vec![4000; 4 * 2 * 4]));
        assert!(fit(&grey, 8).is_none());
    }

    #[test]
    fn each_texel_source_writes_the_rows_asked_for_in_its_format() {
        let rgba8: Vec<u8> = (0..48).collect();
        let rows8 = rgba8[12..36].to_vec(); // rows 1 and 2: values 12..35
        assert_eq!(
            rows_1_and_2(ImageData::Rgba8(rgba8.clone()), true, RGBA_ALL),
            (vk::Format::R8G8B8A8_SRGB, rows8.clone())
        );
        assert_eq!(rows_1_and_2(ImageData::Rgba8(rgba8.clone()), false, RGBA_ALL), (vk::Format::R8G8B8A8_UNORM, rows8));
        let green_blue: Vec<u8> = (3..9).flat_map(|t| [4 * t + 1, 4 * t + 2]).collect();
        let g_b = texture_channels::G | texture_channels::B;
        assert_eq!(rows_1_and_2(ImageData::Rgba8(rgba8), false, g_b), (vk::Format::R8G8_UNORM, green_blue));

        let rgba16: Vec<u16> = (0..48).map(|v| v * 1000 + 257).collect();
        let reduced: Vec<u8> = rgba16[12..36].iter().map(|&v| ((v as u32 * 255 + 32767) / 65535) as u8).collect();
        assert_eq!(
            rows_1_and_2(ImageData::Rgba16(rgba16.clone()), true, RGBA_ALL),
            (vk::Format::R8G8B8A8_SRGB, reduced)
        );
        let bytes: Vec<u8> = rgba16[12..36].iter().flat_map(|v| v.to_le_bytes()).collect();
        assert_eq!(rows_1_and_2(ImageData::Rgba16(rgba16), false, RGBA_ALL), (vk::Format::R16G16B16A16_UNORM, bytes));
    }
}
