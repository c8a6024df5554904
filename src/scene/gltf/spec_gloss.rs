//! KHR_materials_pbrSpecularGlossiness (archived) converted to metallic-roughness on import,
//! texel by texel, with the conversion the extension's repository publishes ("Converting to
//! metallic-roughness": solve the metalness that reproduces the specular and diffuse
//! brightness, then blend the base colour from the diffuse and specular colours).

use glam::{Vec2, Vec3, Vec4};

use crate::scene::material::{Material, TextureRef};
use crate::scene::texture::{Image, ImageData, Texture};

const DIELECTRIC_SPECULAR: f32 = 0.04;

/// The extension's inputs for one material.
#[derive(Clone, Debug)]
pub struct SpecGloss {
    /// `diffuseFactor`: linear RGBA.
    pub diffuse: Vec4,
    /// `specularFactor`: linear RGB, the reflectance at normal incidence.
    pub specular: Vec3,
    /// `glossinessFactor`: 1 is perfectly smooth, 0 fully rough (roughness = 1 − glossiness).
    pub glossiness: f32,
    /// `diffuseTexture`: sRGB RGBA, multiplied by `diffuse`.
    pub diffuse_texture: Option<TextureRef>,
    /// `specularGlossinessTexture`: sRGB specular in RGB, linear glossiness in alpha; multiplies the factors.
    pub specular_glossiness_texture: Option<TextureRef>,
}

fn perceived_brightness(c: Vec3) -> f32 {
    (0.299 * c.x * c.x + 0.587 * c.y * c.y + 0.114 * c.z * c.z).sqrt()
}

fn solve_metallic(diffuse: f32, specular: f32, one_minus_specular_strength: f32) -> f32 {
    if specular < DIELECTRIC_SPECULAR {
        return 0.0;
    }
    let a = DIELECTRIC_SPECULAR;
    let b = diffuse * one_minus_specular_strength / (1.0 - DIELECTRIC_SPECULAR) + specular - 2.0 * DIELECTRIC_SPECULAR;
    let c = DIELECTRIC_SPECULAR - specular;
    let d = (b * b - 4.0 * a * c).max(0.0);
    ((-b + d.sqrt()) / (2.0 * a)).clamp(0.0, 1.0)
}

/// (linear base colour RGBA, metallic, roughness) for one set of specular-glossiness values.
pub fn to_metallic_roughness(diffuse: Vec4, specular: Vec3, glossiness: f32) -> (Vec4, f32, f32) {
    let one_minus = 1.0 - specular.max_element();
    let metallic = solve_metallic(perceived_brightness(diffuse.truncate()), perceived_brightness(specular), one_minus);
    let from_diffuse = diffuse.truncate() * (one_minus / (1.0 - DIELECTRIC_SPECULAR) / (1.0 - metallic).max(1e-4));
    let from_specular = (specular - Vec3::splat(DIELECTRIC_SPECULAR * (1.0 - metallic))) / metallic.max(1e-4);
    let base = from_diffuse.lerp(from_specular, metallic * metallic).clamp(Vec3::ZERO, Vec3::ONE);
    (base.extend(diffuse.w), metallic, (1.0 - glossiness).clamp(0.0, 1.0))
}

fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Nearest texel at UV `uv` (wrapping), normalised to [0, 1].
fn fetch(image: &Image, uv: Vec2) -> Vec4 {
    let x = ((uv.x.rem_euclid(1.0) * image.width as f32) as u32).min(image.width - 1);
    let y = ((uv.y.rem_euclid(1.0) * image.height as f32) as u32).min(image.height - 1);
    let i = 4 * (y * image.width + x) as usize;
    match &image.data {
        ImageData::Rgba8(d) if d.len() >= i + 4 => {
            Vec4::new(d[i] as f32, d[i + 1] as f32, d[i + 2] as f32, d[i + 3] as f32) / 255.0
        }
        ImageData::Rgba16(d) if d.len() >= i + 4 => {
            Vec4::new(d[i] as f32, d[i + 1] as f32, d[i + 2] as f32, d[i + 3] as f32) / 65535.0
        }
        _ => Vec4::ONE,
    }
}

/// Rewrites `material` in metallic-roughness terms. With textures, new base-colour (sRGB) and
/// metallic-roughness images are baked at the larger source resolution; the textures must share
/// UV set and transform (otherwise the diffuse texture's are used, with a warning).
pub fn apply(
    material: &mut Material,
    sg: &SpecGloss,
    textures: &mut Vec<Texture>,
    images: &mut Vec<Image>,
    warnings: &mut Vec<String>,
) {
    let image_of = |r: &Option<TextureRef>| r.and_then(|r| textures.get(r.texture)).map(|t| t.image);
    let (diffuse_image, sg_image) = (image_of(&sg.diffuse_texture), image_of(&sg.specular_glossiness_texture));
    if diffuse_image.is_none() && sg_image.is_none() {
        let (base, metallic, roughness) = to_metallic_roughness(sg.diffuse, sg.specular, sg.glossiness);
        material.base_color = base;
        material.metallic = metallic;
        material.roughness = roughness;
        material.base_color_texture = None;
        material.metallic_roughness_texture = None;
        return;
    }
    let layout = sg.diffuse_texture.or(sg.specular_glossiness_texture).expect("one texture exists");
    if let (Some(d), Some(s)) = (sg.diffuse_texture, sg.specular_glossiness_texture) {
        if d.tex_coord != s.tex_coord || d.transform != s.transform {
            warnings.push(format!(
                "material '{}': diffuse and specular-glossiness textures use different UVs; converted with the diffuse UVs",
                material.name
            ));
        }
    }
    let sampler = textures[layout.texture].sampler;
    let size = |i: Option<usize>| i.map_or((0, 0), |i| (images[i].width, images[i].height));
    let (dw, dh) = size(diffuse_image);
    let (sw, sh) = size(sg_image);
    let (w, h) = (dw.max(sw).max(1), dh.max(sh).max(1));
    let mut base = Vec::with_capacity((w * h * 4) as usize);
    let mut metal_rough = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h {
        for x in 0..w {
            let uv = Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
            let d = diffuse_image.map_or(Vec4::ONE, |i| fetch(&images[i], uv));
            let s = sg_image.map_or(Vec4::ONE, |i| fetch(&images[i], uv));
            let diffuse = Vec4::new(srgb_to_linear(d.x), srgb_to_linear(d.y), srgb_to_linear(d.z), d.w) * sg.diffuse;
            let specular = Vec3::new(srgb_to_linear(s.x), srgb_to_linear(s.y), srgb_to_linear(s.z)) * sg.specular;
            let (b, metallic, roughness) = to_metallic_roughness(diffuse, specular, s.w * sg.glossiness);
            base.extend(
                [linear_to_srgb(b.x), linear_to_srgb(b.y), linear_to_srgb(b.z), b.w].map(|c| (c * 255.0).round() as u8),
            );
            metal_rough.extend([0, (roughness * 255.0).round() as u8, (metallic * 255.0).round() as u8, 255]);
        }
    }
    let mut add = |name: String, data: Vec<u8>| {
        images.push(Image { name, width: w, height: h, data: ImageData::Rgba8(data) });
        textures.push(Texture { image: images.len() - 1, sampler });
        TextureRef { texture: textures.len() - 1, ..layout }
    };
    material.base_color_texture = Some(add(format!("{} (base colour from spec-gloss)", material.name), base));
    material.metallic_roughness_texture =
        Some(add(format!("{} (metallic-roughness from spec-gloss)", material.name), metal_rough));
    material.base_color = Vec4::ONE;
    material.metallic = 1.0;
    material.roughness = 1.0;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dielectric_and_metal_round_trip() {
        // A dielectric: specular 0.04 → metallic 0, base colour = diffuse (scaled by 0.96/0.96).
        let (base, metallic, roughness) = to_metallic_roughness(Vec4::new(0.5, 0.2, 0.1, 1.0), Vec3::splat(0.04), 0.75);
        assert_eq!(metallic, 0.0);
        assert!((base.truncate() - Vec3::new(0.5, 0.2, 0.1)).length() < 1e-4, "{base:?}");
        assert!((roughness - 0.25).abs() < 1e-6);
        // A metal: black diffuse, gold specular → metallic 1, base colour = the specular colour.
        let gold = Vec3::new(1.0, 0.71, 0.29);
        let (base, metallic, _) = to_metallic_roughness(Vec4::new(0.0, 0.0, 0.0, 1.0), gold, 1.0);
        assert!(metallic > 0.99, "{metallic}");
        assert!((base.truncate() - gold).length() < 0.02, "{base:?}");
    }
}
