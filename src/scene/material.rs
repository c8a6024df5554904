//! glTF metallic-roughness materials, with their texture references.

use glam::{Mat3, Vec2, Vec3, Vec4};

pub use super::material_transport::{Anisotropy, DiffuseTransmission, Transmission, Volume};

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
    /// KHR_materials_clearcoat: a clear dielectric coat over the whole material.
    pub clearcoat: Option<Clearcoat>,
    /// KHR_materials_specular: the strength and colour of the dielectric specular reflection.
    pub specular: Option<Specular>,
    /// KHR_materials_sheen: a retro-reflective fabric lobe over the material.
    pub sheen: Option<Sheen>,
    /// KHR_materials_iridescence: a thin film between the surface and the air.
    pub iridescence: Option<Iridescence>,
    /// KHR_materials_anisotropy: a specular lobe stretched along a direction on the surface.
    pub anisotropy: Option<Anisotropy>,
    /// KHR_materials_transmission: the dielectric lets light through instead of scattering it
    /// diffusely.
    pub transmission: Option<Transmission>,
    /// KHR_materials_volume: the transmissive surface bounds a refracting, absorbing volume
    /// (thin-walled without it).
    pub volume: Option<Volume>,
    /// KHR_materials_dispersion: the volume's IOR spread over wavelength, as 20 / Abbe number
    /// (0: none).
    pub dispersion: f32,
    /// KHR_materials_diffuse_transmission: light scattered diffusely through the surface.
    pub diffuse_transmission: Option<DiffuseTransmission>,
}

/// KHR_materials_iridescence: a dielectric thin film whose interference tints the Fresnel
/// reflectance (Belcour & Barla 2017, in the extension's approximation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iridescence {
    /// Strength in [0, 1] (`iridescenceFactor`), × the red channel of `texture`.
    pub factor: f32,
    /// `iridescenceTexture`: red channel scales `factor`.
    pub texture: Option<TextureRef>,
    /// Index of refraction of the film (`iridescenceIor`).
    pub ior: f32,
    /// Film thickness in nanometres where the thickness texture reads 0 and 1
    /// (`iridescenceThicknessMinimum` / `Maximum`).
    pub thickness_range: [f32; 2],
    /// `iridescenceThicknessTexture`: green channel picks the thickness in the range (1 without).
    pub thickness_texture: Option<TextureRef>,
}

impl Default for Iridescence {
    /// The extension's defaults: no effect (factor 0), IOR 1.3, 100–400 nm.
    fn default() -> Self {
        Self { factor: 0.0, texture: None, ior: 1.3, thickness_range: [100.0, 400.0], thickness_texture: None }
    }
}

/// KHR_materials_sheen: the Charlie sheen lobe (Estevez & Kulla 2017) added over the base
/// material, which it scales down by the sheen's directional albedo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sheen {
    /// Linear RGB sheen colour (`sheenColorFactor`), × `color_texture`. Black: no sheen.
    pub color: Vec3,
    /// `sheenColorTexture`: sRGB, scales `color`.
    pub color_texture: Option<TextureRef>,
    /// Perceptual sheen roughness (`sheenRoughnessFactor`), × `roughness_texture`'s alpha.
    pub roughness: f32,
    /// `sheenRoughnessTexture`: alpha channel scales `roughness`.
    pub roughness_texture: Option<TextureRef>,
}

impl Default for Sheen {
    /// The extension's defaults: black (no sheen), smooth.
    fn default() -> Self {
        Self { color: Vec3::ZERO, color_texture: None, roughness: 0.0, roughness_texture: None }
    }
}

/// KHR_materials_clearcoat: a GGX coat of IOR 1.5 over the base material, which it attenuates
/// by the coat's Fresnel reflectance at the view angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clearcoat {
    /// Coat weight in [0, 1] (`clearcoatFactor`), × the red channel of `texture`.
    pub factor: f32,
    /// `clearcoatTexture`: red channel scales `factor`.
    pub texture: Option<TextureRef>,
    /// Perceptual roughness of the coat (`clearcoatRoughnessFactor`), × `roughness_texture`'s green.
    pub roughness: f32,
    /// `clearcoatRoughnessTexture`: green channel scales `roughness`.
    pub roughness_texture: Option<TextureRef>,
    /// `clearcoatNormalTexture`: the coat's own tangent-space normal map (the base normal without one).
    pub normal_texture: Option<TextureRef>,
    /// `clearcoatNormalTexture.scale`.
    pub normal_scale: f32,
}

impl Default for Clearcoat {
    /// The extension's defaults: no coat (factor 0), smooth.
    fn default() -> Self {
        Self {
            factor: 0.0,
            texture: None,
            roughness: 0.0,
            roughness_texture: None,
            normal_texture: None,
            normal_scale: 1.0,
        }
    }
}

/// KHR_materials_specular: scales the dielectric Fresnel (F0 by `color`, the whole lobe by
/// `factor`); metals are unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Specular {
    /// Strength of the dielectric specular lobe (`specularFactor`), × the alpha of `texture`.
    pub factor: f32,
    /// `specularTexture`: alpha channel scales `factor`.
    pub texture: Option<TextureRef>,
    /// Linear RGB tint of the dielectric F0 (`specularColorFactor`), × `color_texture`.
    pub color: Vec3,
    /// `specularColorTexture`: sRGB, scales `color`.
    pub color_texture: Option<TextureRef>,
}

impl Default for Specular {
    /// The extension's defaults: the core material's reflection.
    fn default() -> Self {
        Self { factor: 1.0, texture: None, color: Vec3::ONE, color_texture: None }
    }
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
            clearcoat: None,
            specular: None,
            sheen: None,
            iridescence: None,
            anisotropy: None,
            transmission: None,
            volume: None,
            dispersion: 0.0,
            diffuse_transmission: None,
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

    /// Every texture slot with its reference (None where unused), in `TextureSlot` order.
    pub fn texture_slots(&self) -> [(TextureSlot, Option<TextureRef>); TextureSlot::COUNT] {
        let coat = self.clearcoat.unwrap_or_default();
        let specular = self.specular.unwrap_or_default();
        let sheen = self.sheen.unwrap_or_default();
        let iridescence = self.iridescence.unwrap_or_default();
        let anisotropy = self.anisotropy.unwrap_or_default();
        let transmission = self.transmission.unwrap_or_default();
        let volume = self.volume.unwrap_or_default();
        let diffuse_transmission = self.diffuse_transmission.unwrap_or_default();
        [
            (TextureSlot::BaseColor, self.base_color_texture),
            (TextureSlot::MetallicRoughness, self.metallic_roughness_texture),
            (TextureSlot::Normal, self.normal_texture),
            (TextureSlot::Occlusion, self.occlusion_texture),
            (TextureSlot::Emissive, self.emissive_texture),
            (TextureSlot::Clearcoat, coat.texture),
            (TextureSlot::ClearcoatRoughness, coat.roughness_texture),
            (TextureSlot::ClearcoatNormal, coat.normal_texture),
            (TextureSlot::Specular, specular.texture),
            (TextureSlot::SpecularColor, specular.color_texture),
            (TextureSlot::SheenColor, sheen.color_texture),
            (TextureSlot::SheenRoughness, sheen.roughness_texture),
            (TextureSlot::Iridescence, iridescence.texture),
            (TextureSlot::IridescenceThickness, iridescence.thickness_texture),
            (TextureSlot::Anisotropy, anisotropy.texture),
            (TextureSlot::Transmission, transmission.texture),
            (TextureSlot::Thickness, volume.thickness_texture),
            (TextureSlot::DiffuseTransmission, diffuse_transmission.texture),
            (TextureSlot::DiffuseTransmissionColor, diffuse_transmission.color_texture),
        ]
    }

    /// The reference in `slot`, to be changed in place; `None` for an extension's slot when the
    /// material does not use the extension.
    pub fn texture_slot_mut(&mut self, slot: TextureSlot) -> Option<&mut Option<TextureRef>> {
        Some(match slot {
            TextureSlot::BaseColor => &mut self.base_color_texture,
            TextureSlot::MetallicRoughness => &mut self.metallic_roughness_texture,
            TextureSlot::Normal => &mut self.normal_texture,
            TextureSlot::Occlusion => &mut self.occlusion_texture,
            TextureSlot::Emissive => &mut self.emissive_texture,
            TextureSlot::Clearcoat => &mut self.clearcoat.as_mut()?.texture,
            TextureSlot::ClearcoatRoughness => &mut self.clearcoat.as_mut()?.roughness_texture,
            TextureSlot::ClearcoatNormal => &mut self.clearcoat.as_mut()?.normal_texture,
            TextureSlot::Specular => &mut self.specular.as_mut()?.texture,
            TextureSlot::SpecularColor => &mut self.specular.as_mut()?.color_texture,
            TextureSlot::SheenColor => &mut self.sheen.as_mut()?.color_texture,
            TextureSlot::SheenRoughness => &mut self.sheen.as_mut()?.roughness_texture,
            TextureSlot::Iridescence => &mut self.iridescence.as_mut()?.texture,
            TextureSlot::IridescenceThickness => &mut self.iridescence.as_mut()?.thickness_texture,
            TextureSlot::Anisotropy => &mut self.anisotropy.as_mut()?.texture,
            TextureSlot::Transmission => &mut self.transmission.as_mut()?.texture,
            TextureSlot::Thickness => &mut self.volume.as_mut()?.thickness_texture,
            TextureSlot::DiffuseTransmission => &mut self.diffuse_transmission.as_mut()?.texture,
            TextureSlot::DiffuseTransmissionColor => &mut self.diffuse_transmission.as_mut()?.color_texture,
        })
    }

    /// The texture references in use, in `TextureSlot` order.
    pub fn textures(&self) -> impl Iterator<Item = TextureRef> {
        self.texture_slots().into_iter().filter_map(|(_, r)| r)
    }

    /// Names of the KHR material extensions it uses, for reports.
    pub fn extensions(&self) -> Vec<&'static str> {
        let mut used = Vec::new();
        if self.unlit {
            used.push("KHR_materials_unlit");
        }
        if self.ior != 1.5 {
            used.push("KHR_materials_ior");
        }
        if self.clearcoat.is_some() {
            used.push("KHR_materials_clearcoat");
        }
        if self.specular.is_some() {
            used.push("KHR_materials_specular");
        }
        if self.sheen.is_some() {
            used.push("KHR_materials_sheen");
        }
        if self.iridescence.is_some() {
            used.push("KHR_materials_iridescence");
        }
        if self.anisotropy.is_some() {
            used.push("KHR_materials_anisotropy");
        }
        if self.transmission.is_some() {
            used.push("KHR_materials_transmission");
        }
        if self.volume.is_some() {
            used.push("KHR_materials_volume");
        }
        if self.dispersion > 0.0 {
            used.push("KHR_materials_dispersion");
        }
        if self.diffuse_transmission.is_some() {
            used.push("KHR_materials_diffuse_transmission");
        }
        used
    }
}

/// A material's texture slots: what each samples and how its texels are decoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TextureSlot {
    /// Base colour (sRGB RGBA).
    BaseColor,
    /// Roughness in green, metalness in blue (linear).
    MetallicRoughness,
    /// Tangent-space normal (linear).
    Normal,
    /// Ambient occlusion in red (linear).
    Occlusion,
    /// Emission (sRGB).
    Emissive,
    /// KHR_materials_clearcoat weight in red (linear).
    Clearcoat,
    /// KHR_materials_clearcoat roughness in green (linear).
    ClearcoatRoughness,
    /// KHR_materials_clearcoat normal (linear).
    ClearcoatNormal,
    /// KHR_materials_specular strength in alpha (linear).
    Specular,
    /// KHR_materials_specular colour (sRGB).
    SpecularColor,
    /// KHR_materials_sheen colour (sRGB).
    SheenColor,
    /// KHR_materials_sheen roughness in alpha (linear).
    SheenRoughness,
    /// KHR_materials_iridescence strength in red (linear).
    Iridescence,
    /// KHR_materials_iridescence thickness in green (linear).
    IridescenceThickness,
    /// KHR_materials_anisotropy direction in red-green, strength in blue (linear).
    Anisotropy,
    /// KHR_materials_transmission share in red (linear).
    Transmission,
    /// KHR_materials_volume thickness in green (linear).
    Thickness,
    /// KHR_materials_diffuse_transmission share in alpha (linear).
    DiffuseTransmission,
    /// KHR_materials_diffuse_transmission colour (sRGB).
    DiffuseTransmissionColor,
}

impl TextureSlot {
    /// Number of slots.
    pub const COUNT: usize = 19;

    /// Whether its texels are sRGB-encoded colour (decoded to linear when sampled); glTF 2.0
    /// §3.9 and each extension say which.
    pub fn is_srgb(self) -> bool {
        matches!(
            self,
            TextureSlot::BaseColor
                | TextureSlot::Emissive
                | TextureSlot::SpecularColor
                | TextureSlot::SheenColor
                | TextureSlot::DiffuseTransmissionColor
        )
    }

    /// What the slot is, for messages.
    pub fn label(self) -> &'static str {
        match self {
            TextureSlot::BaseColor => "base colour",
            TextureSlot::MetallicRoughness => "metallic-roughness",
            TextureSlot::Normal => "normal",
            TextureSlot::Occlusion => "occlusion",
            TextureSlot::Emissive => "emissive",
            TextureSlot::Clearcoat => "clearcoat",
            TextureSlot::ClearcoatRoughness => "clearcoat roughness",
            TextureSlot::ClearcoatNormal => "clearcoat normal",
            TextureSlot::Specular => "specular",
            TextureSlot::SpecularColor => "specular colour",
            TextureSlot::SheenColor => "sheen colour",
            TextureSlot::SheenRoughness => "sheen roughness",
            TextureSlot::Iridescence => "iridescence",
            TextureSlot::IridescenceThickness => "iridescence thickness",
            TextureSlot::Anisotropy => "anisotropy",
            TextureSlot::Transmission => "transmission",
            TextureSlot::Thickness => "thickness",
            TextureSlot::DiffuseTransmission => "diffuse transmission",
            TextureSlot::DiffuseTransmissionColor => "diffuse transmission colour",
        }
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
