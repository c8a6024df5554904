//! Decoded images and the samplers that read them (CPU side, no ash).

/// Texel data of a decoded image, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub enum ImageData {
    /// 8 bits per channel, RGBA.
    Rgba8(Vec<u8>),
    /// 16 bits per channel, RGBA (from 16-bit PNGs).
    Rgba16(Vec<u16>),
}

/// A decoded image; the material slot that uses it decides whether it is sRGB or linear.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// The glTF image's name, or a generated one (`image N`); listed by `glint info`.
    pub name: String,
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// The texels: `width × height` RGBA, row-major.
    pub data: ImageData,
}

impl Image {
    /// A 1×1 image, used as the neutral fallback for missing or broken textures.
    pub fn solid(name: &str, rgba: [u8; 4]) -> Self {
        Self { name: name.into(), width: 1, height: 1, data: ImageData::Rgba8(rgba.to_vec()) }
    }
}

/// Texel filtering (glTF sampler `magFilter` / `minFilter`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Filter {
    /// The nearest texel (or, between mip levels, the nearest level).
    Nearest,
    /// Linear interpolation between neighbouring texels (or mip levels).
    #[default]
    Linear,
}

/// How texture coordinates outside [0, 1] wrap (glTF sampler `wrapS` / `wrapT`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Wrap {
    /// Tiles the image (glTF REPEAT, the default).
    #[default]
    Repeat,
    /// Tiles the image, mirrored on every other repetition (glTF MIRRORED_REPEAT).
    MirroredRepeat,
    /// Clamps to the edge texels (glTF CLAMP_TO_EDGE).
    ClampToEdge,
}

/// glTF sampler state. `mipmap: None` samples only the base level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerInfo {
    /// Magnification filter.
    pub mag: Filter,
    /// Minification filter within a mip level.
    pub min: Filter,
    /// Filter between mip levels; `None` samples only the base level.
    pub mipmap: Option<Filter>,
    /// Wrapping along U (glTF `wrapS`).
    pub wrap_u: Wrap,
    /// Wrapping along V (glTF `wrapT`).
    pub wrap_v: Wrap,
}

impl Default for SamplerInfo {
    /// glTF leaves undefined filters to the implementation: trilinear, repeat.
    fn default() -> Self {
        Self {
            mag: Filter::Linear,
            min: Filter::Linear,
            mipmap: Some(Filter::Linear),
            wrap_u: Wrap::Repeat,
            wrap_v: Wrap::Repeat,
        }
    }
}

/// A glTF texture: an image read through a sampler.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// Index into `Scene::images`.
    pub image: usize,
    /// How the image is filtered and wrapped.
    pub sampler: SamplerInfo,
}
