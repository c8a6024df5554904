//! glTF materials, textures and samplers → `scene::Material`, `scene::Texture`.

use glam::{Vec2, Vec3, Vec4};

use super::spec_gloss::SpecGloss;
use crate::scene::material::{AlphaMode, Material, TextureRef, UvTransform};
use crate::scene::texture::{Filter, SamplerInfo, Texture, Wrap};

fn wrap(mode: gltf::texture::WrappingMode) -> Wrap {
    match mode {
        gltf::texture::WrappingMode::ClampToEdge => Wrap::ClampToEdge,
        gltf::texture::WrappingMode::MirroredRepeat => Wrap::MirroredRepeat,
        gltf::texture::WrappingMode::Repeat => Wrap::Repeat,
    }
}

pub fn sampler(s: &gltf::texture::Sampler<'_>) -> SamplerInfo {
    use gltf::texture::{MagFilter, MinFilter};
    let default = SamplerInfo::default();
    let mag = match s.mag_filter() {
        Some(MagFilter::Nearest) => Filter::Nearest,
        Some(MagFilter::Linear) => Filter::Linear,
        None => default.mag,
    };
    let (min, mipmap) = match s.min_filter() {
        Some(MinFilter::Nearest) => (Filter::Nearest, None),
        Some(MinFilter::Linear) => (Filter::Linear, None),
        Some(MinFilter::NearestMipmapNearest) => (Filter::Nearest, Some(Filter::Nearest)),
        Some(MinFilter::LinearMipmapNearest) => (Filter::Linear, Some(Filter::Nearest)),
        Some(MinFilter::NearestMipmapLinear) => (Filter::Nearest, Some(Filter::Linear)),
        Some(MinFilter::LinearMipmapLinear) => (Filter::Linear, Some(Filter::Linear)),
        None => (default.min, default.mipmap),
    };
    SamplerInfo { mag, min, mipmap, wrap_u: wrap(s.wrap_s()), wrap_v: wrap(s.wrap_t()) }
}

/// glTF textures whose image decoded; index i is `Some(scene texture index)`.
pub fn textures(
    document: &gltf::Document,
    image_ok: &[bool],
    out: &mut Vec<Texture>,
    warnings: &mut Vec<String>,
) -> Vec<Option<usize>> {
    document
        .textures()
        .map(|t| {
            let image = t.source().index();
            if !image_ok.get(image).copied().unwrap_or(false) {
                warnings.push(format!("texture {} uses image {image}, which could not be loaded", t.index()));
                return None;
            }
            out.push(Texture { image, sampler: sampler(&t.sampler()) });
            Some(out.len() - 1)
        })
        .collect()
}

fn texture_ref(
    texture: gltf::Texture<'_>,
    tex_coord: u32,
    transform: Option<gltf::texture::TextureTransform<'_>>,
    map: &[Option<usize>],
) -> Option<TextureRef> {
    let scene_texture = (*map.get(texture.index())?)?;
    let (transform, tex_coord) = match transform {
        Some(t) => (
            UvTransform { offset: Vec2::from(t.offset()), rotation: t.rotation(), scale: Vec2::from(t.scale()) },
            t.tex_coord().unwrap_or(tex_coord),
        ),
        None => (UvTransform::default(), tex_coord),
    };
    Some(TextureRef { texture: scene_texture, tex_coord, transform })
}

/// A texture reference whose KHR_texture_transform is raw JSON (normal and occlusion textures).
fn raw_ref(
    texture: gltf::Texture<'_>,
    tex_coord: u32,
    transform: Option<&gltf::json::Value>,
    map: &[Option<usize>],
) -> Option<TextureRef> {
    let scene_texture = (*map.get(texture.index())?)?;
    let (transform, set) = transform.map(super::material_extensions::texture_transform).unwrap_or_default();
    Some(TextureRef { texture: scene_texture, tex_coord: set.unwrap_or(tex_coord), transform })
}

fn info_ref(info: Option<gltf::texture::Info<'_>>, map: &[Option<usize>]) -> Option<TextureRef> {
    let info = info?;
    texture_ref(info.texture(), info.tex_coord(), info.texture_transform(), map)
}

/// The material, and its KHR_materials_pbrSpecularGlossiness inputs when it has them (converted
/// afterwards by `spec_gloss::apply`, which needs the decoded images).
pub fn material(
    m: &gltf::Material<'_>,
    map: &[Option<usize>],
    warnings: &mut Vec<String>,
) -> (Material, Option<SpecGloss>) {
    let pbr = m.pbr_metallic_roughness();
    let mut out = Material {
        name: m.name().map_or_else(|| format!("material {}", m.index().unwrap_or(0)), str::to_string),
        base_color: Vec4::from(pbr.base_color_factor()),
        metallic: pbr.metallic_factor(),
        roughness: pbr.roughness_factor(),
        emissive: Vec3::from(m.emissive_factor()) * m.emissive_strength().unwrap_or(1.0),
        base_color_texture: info_ref(pbr.base_color_texture(), map),
        metallic_roughness_texture: info_ref(pbr.metallic_roughness_texture(), map),
        emissive_texture: info_ref(m.emissive_texture(), map),
        double_sided: m.double_sided(),
        unlit: m.unlit(),
        ior: m.ior().unwrap_or(1.5),
        ..Default::default()
    };
    // The crate types KHR_texture_transform on textureInfo only: the normal and occlusion
    // textures' transforms come from their raw JSON.
    if let Some(normal) = m.normal_texture() {
        out.normal_texture =
            raw_ref(normal.texture(), normal.tex_coord(), normal.extension_value("KHR_texture_transform"), map);
        out.normal_scale = normal.scale();
    }
    if let Some(occlusion) = m.occlusion_texture() {
        let transform = occlusion.extension_value("KHR_texture_transform");
        out.occlusion_texture = raw_ref(occlusion.texture(), occlusion.tex_coord(), transform, map);
        out.occlusion_strength = occlusion.strength();
    }
    out.alpha_mode = match m.alpha_mode() {
        gltf::material::AlphaMode::Opaque => AlphaMode::Opaque,
        gltf::material::AlphaMode::Mask => AlphaMode::Mask(m.alpha_cutoff().unwrap_or(0.5)),
        gltf::material::AlphaMode::Blend => AlphaMode::Blend,
    };
    let name = out.name.clone();
    let mut reader = super::material_extensions::Reader { material: &name, texture_map: map, warnings };
    out.clearcoat = m.extension_value("KHR_materials_clearcoat").map(|e| reader.clearcoat(e));
    out.specular = m.extension_value("KHR_materials_specular").map(|e| reader.specular(e));
    out.sheen = m.extension_value("KHR_materials_sheen").map(|e| reader.sheen(e));
    out.iridescence = m.extension_value("KHR_materials_iridescence").map(|e| reader.iridescence(e));
    out.anisotropy = m.extension_value("KHR_materials_anisotropy").map(|e| reader.anisotropy(e));
    out.transmission = m.extension_value("KHR_materials_transmission").map(|e| reader.transmission(e));
    out.volume = m.extension_value("KHR_materials_volume").map(|e| reader.volume(e));
    out.dispersion = m.extension_value("KHR_materials_dispersion").map_or(0.0, |e| reader.dispersion(e));
    out.diffuse_transmission =
        m.extension_value("KHR_materials_diffuse_transmission").map(|e| reader.diffuse_transmission(e));
    let spec_gloss = m.pbr_specular_glossiness().map(|sg| SpecGloss {
        diffuse: Vec4::from(sg.diffuse_factor()),
        specular: Vec3::from(sg.specular_factor()),
        glossiness: sg.glossiness_factor(),
        diffuse_texture: info_ref(sg.diffuse_texture(), map),
        specular_glossiness_texture: info_ref(sg.specular_glossiness_texture(), map),
    });
    (out, spec_gloss)
}
