//! The KHR material extensions that change where light goes below the surface or how the
//! specular lobe is shaped: transmission, volume, diffuse transmission and anisotropy.

use glam::Vec3;

use super::material::TextureRef;

/// KHR_materials_anisotropy: anisotropic GGX whose roughness along the anisotropy direction is
/// raised towards 1 by the strength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anisotropy {
    /// Strength in [0, 1] (`anisotropyStrength`), × the blue channel of `texture`.
    pub strength: f32,
    /// Rotation of the direction in radians, counter-clockwise from the tangent (`anisotropyRotation`).
    pub rotation: f32,
    /// `anisotropyTexture`: red-green the direction in tangent space ([0, 1] → [−1, 1]), blue the strength.
    pub texture: Option<TextureRef>,
}

impl Default for Anisotropy {
    /// The extension's defaults: isotropic.
    fn default() -> Self {
        Self { strength: 0.0, rotation: 0.0, texture: None }
    }
}

/// KHR_materials_transmission: the share of the dielectric's non-reflected light that passes
/// through the surface (specular transmission) instead of being scattered diffusely.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Transmission {
    /// Share in [0, 1] (`transmissionFactor`), × the red channel of `texture`.
    pub factor: f32,
    /// `transmissionTexture`: red channel scales `factor`.
    pub texture: Option<TextureRef>,
}

/// KHR_materials_volume: the medium behind a transmissive surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Volume {
    /// Thickness of the volume below the surface, in the mesh's coordinate space
    /// (`thicknessFactor`), × the green channel of `thickness_texture`. 0: thin-walled.
    pub thickness: f32,
    /// `thicknessTexture`: green channel scales `thickness`.
    pub thickness_texture: Option<TextureRef>,
    /// Distance light travels in the medium before it is attenuated to `attenuation_color`
    /// (world units; infinite: no absorption).
    pub attenuation_distance: f32,
    /// Linear RGB colour that white light becomes after `attenuation_distance`.
    pub attenuation_color: Vec3,
}

impl Default for Volume {
    /// The extension's defaults: thin-walled, no absorption.
    fn default() -> Self {
        Self {
            thickness: 0.0,
            thickness_texture: None,
            attenuation_distance: f32::INFINITY,
            attenuation_color: Vec3::ONE,
        }
    }
}

/// KHR_materials_diffuse_transmission: the share of the dielectric's diffuse light that leaves
/// through the other side of the surface, tinted by `color`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffuseTransmission {
    /// Share in [0, 1] (`diffuseTransmissionFactor`), × the alpha channel of `texture`.
    pub factor: f32,
    /// `diffuseTransmissionTexture`: alpha channel scales `factor`.
    pub texture: Option<TextureRef>,
    /// Linear RGB tint of the transmitted light (`diffuseTransmissionColorFactor`).
    pub color: Vec3,
    /// `diffuseTransmissionColorTexture`: sRGB, scales `color`.
    pub color_texture: Option<TextureRef>,
}

impl Default for DiffuseTransmission {
    /// The extension's defaults: no transmission, white.
    fn default() -> Self {
        Self { factor: 0.0, texture: None, color: Vec3::ONE, color_texture: None }
    }
}
