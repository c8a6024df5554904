//! The KHR material extensions read from a material's raw JSON (the `gltf` crate types only a
//! few of them): clearcoat, specular, sheen, iridescence, anisotropy, transmission, volume,
//! dispersion and diffuse transmission. Factors outside their
//! range are clamped with a warning naming the material; a texture that did not load leaves
//! its factor alone, with a warning.

use glam::{Vec2, Vec3};
use gltf::json::Value;

use crate::scene::material::{
    Anisotropy, Clearcoat, DiffuseTransmission, Iridescence, Sheen, Specular, TextureRef, Transmission, UvTransform,
    Volume,
};

/// A KHR_texture_transform object (its README: offset, rotation, scale, and the UV set it
/// overrides), from raw JSON.
pub fn texture_transform(t: &Value) -> (UvTransform, Option<u32>) {
    let pair = |key: &str, default: Vec2| {
        t.get(key)
            .and_then(Value::as_array)
            .filter(|a| a.len() == 2)
            .and_then(|a| Some(Vec2::new(a[0].as_f64()? as f32, a[1].as_f64()? as f32)))
            .unwrap_or(default)
    };
    let transform = UvTransform {
        offset: pair("offset", Vec2::ZERO),
        rotation: t.get("rotation").and_then(Value::as_f64).unwrap_or(0.0) as f32,
        scale: pair("scale", Vec2::ONE),
    };
    (transform, t.get("texCoord").and_then(Value::as_u64).map(|set| set as u32))
}

/// What reading one material's extensions needs: the texture map and where warnings go.
pub struct Reader<'a> {
    pub material: &'a str,
    pub texture_map: &'a [Option<usize>],
    pub warnings: &'a mut Vec<String>,
}

impl Reader<'_> {
    /// A number property, `default` when absent; clamped to `range` with a warning.
    fn number(&mut self, ext: &Value, extension: &str, key: &str, default: f32, range: (f32, f32)) -> f32 {
        let Some(value) = ext.get(key).and_then(Value::as_f64) else { return default };
        let value = value as f32;
        let clamped = value.clamp(range.0, range.1);
        if clamped != value || !value.is_finite() {
            self.warnings.push(format!(
                "material '{}': {extension}.{key} = {value} is outside [{}, {}]; using {clamped}",
                self.material, range.0, range.1
            ));
        }
        if value.is_finite() {
            clamped
        } else {
            default
        }
    }

    /// An RGB property, `default` when absent or malformed; each channel clamped to `range`.
    fn color(&mut self, ext: &Value, extension: &str, key: &str, default: Vec3, range: (f32, f32)) -> Vec3 {
        let Some(values) = ext.get(key).and_then(Value::as_array) else { return default };
        let channels: Vec<f32> = values.iter().filter_map(Value::as_f64).map(|v| v as f32).collect();
        if channels.len() != 3 || channels.iter().any(|c| !c.is_finite()) {
            self.warnings
                .push(format!("material '{}': {extension}.{key} is not three numbers; ignored", self.material));
            return default;
        }
        let color = Vec3::from_slice(&channels);
        let clamped = color.clamp(Vec3::splat(range.0), Vec3::splat(range.1));
        if clamped != color {
            self.warnings.push(format!(
                "material '{}': {extension}.{key} = {color} is outside [{}, {}]; using {clamped}",
                self.material, range.0, range.1
            ));
        }
        clamped
    }

    /// A textureInfo property (index, texCoord, KHR_texture_transform), and for normal textures
    /// its `scale`. `None` (with a warning when one was named) if it does not resolve.
    fn texture(&mut self, ext: &Value, extension: &str, key: &str) -> (Option<TextureRef>, f32) {
        let Some(info) = ext.get(key) else { return (None, 1.0) };
        let scale = info.get("scale").and_then(Value::as_f64).map_or(1.0, |s| s as f32);
        let index = info.get("index").and_then(Value::as_u64).map(|i| i as usize);
        let Some(texture) = index.and_then(|i| self.texture_map.get(i).copied().flatten()) else {
            self.warnings.push(format!(
                "material '{}': {extension}.{key} names texture {index:?}, which did not load; using the factor alone",
                self.material
            ));
            return (None, scale);
        };
        let mut tex_coord = info.get("texCoord").and_then(Value::as_u64).unwrap_or(0) as u32;
        let mut transform = UvTransform::default();
        if let Some(t) = info.get("extensions").and_then(|e| e.get("KHR_texture_transform")) {
            let (parsed, set) = texture_transform(t);
            transform = parsed;
            tex_coord = set.unwrap_or(tex_coord);
        }
        (Some(TextureRef { texture, tex_coord, transform }), scale)
    }

    /// KHR_materials_clearcoat (its README, "Properties").
    pub fn clearcoat(&mut self, ext: &Value) -> Clearcoat {
        const NAME: &str = "KHR_materials_clearcoat";
        let (texture, _) = self.texture(ext, NAME, "clearcoatTexture");
        let (roughness_texture, _) = self.texture(ext, NAME, "clearcoatRoughnessTexture");
        let (normal_texture, normal_scale) = self.texture(ext, NAME, "clearcoatNormalTexture");
        Clearcoat {
            factor: self.number(ext, NAME, "clearcoatFactor", 0.0, (0.0, 1.0)),
            texture,
            roughness: self.number(ext, NAME, "clearcoatRoughnessFactor", 0.0, (0.0, 1.0)),
            roughness_texture,
            normal_texture,
            normal_scale,
        }
    }

    /// KHR_materials_specular (its README, "Properties"). specularColorFactor may exceed 1
    /// (the F0 it scales is clamped to 1 when shading); it cannot be negative.
    pub fn specular(&mut self, ext: &Value) -> Specular {
        const NAME: &str = "KHR_materials_specular";
        let (texture, _) = self.texture(ext, NAME, "specularTexture");
        let (color_texture, _) = self.texture(ext, NAME, "specularColorTexture");
        Specular {
            factor: self.number(ext, NAME, "specularFactor", 1.0, (0.0, 1.0)),
            texture,
            color: self.color(ext, NAME, "specularColorFactor", Vec3::ONE, (0.0, f32::MAX)),
            color_texture,
        }
    }

    /// KHR_materials_sheen (its README, "Properties").
    pub fn sheen(&mut self, ext: &Value) -> Sheen {
        const NAME: &str = "KHR_materials_sheen";
        let (color_texture, _) = self.texture(ext, NAME, "sheenColorTexture");
        let (roughness_texture, _) = self.texture(ext, NAME, "sheenRoughnessTexture");
        Sheen {
            color: self.color(ext, NAME, "sheenColorFactor", Vec3::ZERO, (0.0, 1.0)),
            color_texture,
            roughness: self.number(ext, NAME, "sheenRoughnessFactor", 0.0, (0.0, 1.0)),
            roughness_texture,
        }
    }

    /// KHR_materials_iridescence (its README, "Properties"); thicknesses in nanometres.
    pub fn iridescence(&mut self, ext: &Value) -> Iridescence {
        const NAME: &str = "KHR_materials_iridescence";
        let (texture, _) = self.texture(ext, NAME, "iridescenceTexture");
        let (thickness_texture, _) = self.texture(ext, NAME, "iridescenceThicknessTexture");
        Iridescence {
            factor: self.number(ext, NAME, "iridescenceFactor", 0.0, (0.0, 1.0)),
            texture,
            ior: self.number(ext, NAME, "iridescenceIor", 1.3, (1.0, f32::MAX)),
            thickness_range: [
                self.number(ext, NAME, "iridescenceThicknessMinimum", 100.0, (0.0, f32::MAX)),
                self.number(ext, NAME, "iridescenceThicknessMaximum", 400.0, (0.0, f32::MAX)),
            ],
            thickness_texture,
        }
    }

    /// KHR_materials_anisotropy (its README, "Properties").
    pub fn anisotropy(&mut self, ext: &Value) -> Anisotropy {
        const NAME: &str = "KHR_materials_anisotropy";
        let (texture, _) = self.texture(ext, NAME, "anisotropyTexture");
        Anisotropy {
            strength: self.number(ext, NAME, "anisotropyStrength", 0.0, (0.0, 1.0)),
            rotation: self.number(ext, NAME, "anisotropyRotation", 0.0, (f32::MIN, f32::MAX)),
            texture,
        }
    }

    /// KHR_materials_transmission (its README, "Properties").
    pub fn transmission(&mut self, ext: &Value) -> Transmission {
        const NAME: &str = "KHR_materials_transmission";
        let (texture, _) = self.texture(ext, NAME, "transmissionTexture");
        Transmission { factor: self.number(ext, NAME, "transmissionFactor", 0.0, (0.0, 1.0)), texture }
    }

    /// KHR_materials_volume (its README, "Properties"): a distance of 0 or less is invalid
    /// (the schema's exclusive minimum) and read as infinite.
    pub fn volume(&mut self, ext: &Value) -> Volume {
        const NAME: &str = "KHR_materials_volume";
        let (thickness_texture, _) = self.texture(ext, NAME, "thicknessTexture");
        let mut distance = self.number(ext, NAME, "attenuationDistance", f32::INFINITY, (0.0, f32::INFINITY));
        if distance <= 0.0 {
            self.warnings.push(format!(
                "material '{}': {NAME}.attenuationDistance must be positive; no attenuation",
                self.material
            ));
            distance = f32::INFINITY;
        }
        Volume {
            thickness: self.number(ext, NAME, "thicknessFactor", 0.0, (0.0, f32::MAX)),
            thickness_texture,
            attenuation_distance: distance,
            attenuation_color: self.color(ext, NAME, "attenuationColor", Vec3::ONE, (0.0, 1.0)),
        }
    }

    /// KHR_materials_dispersion (its README, "Properties"): 20 / Abbe number, 0 for none.
    pub fn dispersion(&mut self, ext: &Value) -> f32 {
        self.number(ext, "KHR_materials_dispersion", "dispersion", 0.0, (0.0, f32::MAX))
    }

    /// KHR_materials_diffuse_transmission (its README, "Properties").
    pub fn diffuse_transmission(&mut self, ext: &Value) -> DiffuseTransmission {
        const NAME: &str = "KHR_materials_diffuse_transmission";
        let (texture, _) = self.texture(ext, NAME, "diffuseTransmissionTexture");
        let (color_texture, _) = self.texture(ext, NAME, "diffuseTransmissionColorTexture");
        DiffuseTransmission {
            factor: self.number(ext, NAME, "diffuseTransmissionFactor", 0.0, (0.0, 1.0)),
            texture,
            color: self.color(ext, NAME, "diffuseTransmissionColorFactor", Vec3::ONE, (0.0, 1.0)),
            color_texture,
        }
    }
}
