//! glTF metallic-roughness materials, with their texture references.

use glam::{Mat3, Vec2, Vec3, Vec4};

/// KHR_texture_transform: uv' = T(offset) · R(rotation) · S(scale) · uv.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvTransform {
    /// UV offset, applied last.
    pub offset: Vec2,
    /// Rotation in radians, counter-clockwise in UV space.
    pub rotation: f32,
    /// Per-axis UV scale, applied first.
    pub scale: Vec2,
}

impl Default for UvTransform {
    fn default() -> Self {
        Self { offset: Vec2::ZERO, rotation: 0.0, scale: Vec2::ONE }
    }
}

impl UvTransform {
    /// The 3×3 matrix of the extension's README (column-major): translation · rotation · scale,
    /// where the rotation is counter-clockwise in UV space.
    pub fn matrix(&self) -> Mat3 {
        let (s, c) = self.rotation.sin_cos();
        let translation = Mat3::from_cols(Vec3::X, Vec3::Y, self.offset.extend(1.0));
        let rotation = Mat3::from_cols(Vec3::new(c, -s, 0.0), Vec3::new(s, c, 0.0), Vec3::Z);
        let scale = Mat3::from_diagonal(self.scale.extend(1.0));
        translation * rotation * scale
    }
}

/// A material's use of a texture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureRef {
    /// Index into `Scene::textures`.
    pub texture: usize,
    /// Which TEXCOORD_n set (0 or 1).
    pub tex_coord: u32,
    /// The reference's KHR_texture_transform (identity when it has none).
    pub transform: UvTransform,
}

/// How base-colour alpha is used (glTF `material.alphaMode`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum AlphaMode {
    /// Alpha is ignored; the surface is fully opaque.
    #[default]
    Opaque,
    /// Discard below the cutoff.
    Mask(f32),
    /// Blended over what is behind, drawn after opaque geometry, sorted back to front.
    Blend,
}

/// A glTF 2.0 metallic-roughness material, with the KHR material extensions Glint supports.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// The glTF material's name, or `material N` (its index) when it has none.
    pub name: String,
    /// Linear RGBA factor.
    pub base_color: Vec4,
    /// Metalness factor: 0 dielectric, 1 metal.
    pub metallic: f32,
    /// Perceptual (artist) roughness; the GGX width is its square.
    pub roughness: f32,
    /// Linear emitted radiance factor (× KHR_materials_emissive_strength).
    pub emissive: Vec3,
    /// sRGB RGBA texture, multiplied by `base_color`.
    pub base_color_texture: Option<TextureRef>,
    /// Green = roughness, blue = metalness (linear).
    pub metallic_roughness_texture: Option<TextureRef>,
    /// Tangent-space normal map (glTF convention: +Y is the bitangent, OpenGL style).
    pub normal_texture: Option<TextureRef>,
    /// Scales the normal map's X and Y (glTF `normalTexture.scale`).
    pub normal_scale: f32,
    /// Red channel; applies to image-based lighting only.
    pub occlusion_texture: Option<TextureRef>,
    /// How much occlusion applies: 0 none, 1 full (glTF `occlusionTexture.strength`).
    pub occlusion_strength: f32,
    /// sRGB texture, multiplied by `emissive`.
    pub emissive_texture: Option<TextureRef>,
    /// Opaque, masked (with its cutoff) or blended.
    pub alpha_mode: AlphaMode,
    /// Whether back faces are drawn too, with flipped normals, instead of being culled (glTF `doubleSided`).
    pub double_sided: bool,
    /// KHR_materials_unlit: output base colour as radiance.
    pub unlit: bool,
    /// KHR_materials_ior; the dielectric F0 is ((ior − 1)/(ior + 1))², 0.04 at the default 1.5.
    pub ior: f32,
}

impl Default for Material {
    /// glTF 2.0's default material (§3.9.6): white, fully metallic, fully rough.
    fn default() -> Self {
        Self {
            name: "default".into(),
            base_color: Vec4::ONE,
            metallic: 1.0,
            roughness: 1.0,
            emissive: Vec3::ZERO,
            base_color_texture: None,
            metallic_roughness_texture: None,
            normal_texture: None,
            normal_scale: 1.0,
            occlusion_texture: None,
            occlusion_strength: 1.0,
            emissive_texture: None,
            alpha_mode: AlphaMode::Opaque,
            double_sided: false,
            unlit: false,
            ior: 1.5,
        }
    }
}

impl Material {
    /// An opaque, untextured material with a constant linear base colour; everything else at the default.
    pub fn new(name: impl Into<String>, base_color: Vec3, metallic: f32, roughness: f32) -> Self {
        Self { name: name.into(), base_color: base_color.extend(1.0), metallic, roughness, ..Default::default() }
    }

    /// Dielectric reflectance at normal incidence from the index of refraction.
    pub fn dielectric_f0(&self) -> f32 {
        let r = (self.ior - 1.0) / (self.ior + 1.0);
        r * r
    }

    /// The texture references in use: base colour, metallic-roughness, normal, occlusion, emissive, in that order.
    pub fn textures(&self) -> impl Iterator<Item = &TextureRef> {
        [
            &self.base_color_texture,
            &self.metallic_roughness_texture,
            &self.normal_texture,
            &self.occlusion_texture,
            &self.emissive_texture,
        ]
        .into_iter()
        .flatten()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_transform_matches_extension_readme() {
        // KHR_texture_transform README: rotation by π/2 maps (1, 0) to (0, -1) — rows
        // [cos, sin; -sin, cos] — then offset.
        let t = UvTransform {
            offset: Vec2::new(0.5, 0.25),
            rotation: std::f32::consts::FRAC_PI_2,
            scale: Vec2::new(2.0, 3.0),
        };
        let uv = t.matrix() * Vec3::new(1.0, 0.0, 1.0);
        // scale → (2, 0); rotate → (2cos, -2sin) = (0, -2); translate → (0.5, -1.75)
        assert!((uv.truncate() - Vec2::new(0.5, -1.75)).length() < 1e-5, "{uv:?}");
        assert_eq!(UvTransform::default().matrix(), Mat3::IDENTITY);
    }

    #[test]
    fn ior_gives_f0() {
        assert!((Material::default().dielectric_f0() - 0.04).abs() < 1e-6);
        let water = Material { ior: 1.33, ..Default::default() };
        assert!((water.dielectric_f0() - 0.02006).abs() < 1e-4);
    }
}
