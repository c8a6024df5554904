//! Decoded images and the samplers that read them (CPU side, no ash).

/// Texel data of a decoded image, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub enum ImageData {
    Rgba8(Vec<u8>),
    Rgba16(Vec<u16>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub name: String,
    pub width: u32,
    pub height: u32,
    pub data: ImageData,
}

impl Image {
    /// A 1×1 image, used as the neutral fallback for missing or broken textures.
    pub fn solid(name: &str, rgba: [u8; 4]) -> Self {
        Self { name: name.into(), width: 1, height: 1, data: ImageData::Rgba8(rgba.to_vec()) }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Filter {
    Nearest,
    #[default]
    Linear,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Wrap {
    #[default]
    Repeat,
    MirroredRepeat,
    ClampToEdge,
}

/// glTF sampler state. `mipmap: None` samples only the base level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerInfo {
    pub mag: Filter,
    pub min: Filter,
    pub mipmap: Option<Filter>,
    pub wrap_u: Wrap,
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

#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// Index into `Scene::images`.
    pub image: usize,
    pub sampler: SamplerInfo,
}
