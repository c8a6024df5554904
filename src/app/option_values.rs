//! The values of the options that pick one of a few choices (`--tonemap`, `--brdf`,
//! `--debug-view`, `--ssao-resolution`), each with its library counterpart.

use clap::ValueEnum;

use glint::{BrdfVariant, SsaoResolution, Tonemap};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TonemapArg {
    Aces,
    Neutral,
    Agx,
    Linear,
}

impl From<TonemapArg> for Tonemap {
    fn from(t: TonemapArg) -> Self {
        match t {
            TonemapArg::Aces => Tonemap::Aces,
            TonemapArg::Neutral => Tonemap::Neutral,
            TonemapArg::Agx => Tonemap::Agx,
            TonemapArg::Linear => Tonemap::Linear,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BrdfArg {
    /// glTF 2.0 Appendix B (height-correlated Smith)
    Khronos,
    /// the design notes' listing (Schlick-GGX, k = (r+1)²/8)
    Seed,
}

impl From<BrdfArg> for BrdfVariant {
    fn from(b: BrdfArg) -> Self {
        match b {
            BrdfArg::Khronos => BrdfVariant::Khronos,
            BrdfArg::Seed => BrdfVariant::Seed,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DebugViewArg {
    /// the final image
    None,
    /// IBL Lambert term (irradiance × diffuse colour)
    Diffuse,
    /// IBL specular term
    Specular,
    /// punctual lights only
    Lights,
    /// image-based lighting only
    Ibl,
    /// base colour (material data, shown unlit and without tone curve)
    BaseColor,
    /// world-space shading normal × 0.5 + 0.5
    Normal,
    /// metalness
    Metallic,
    /// perceptual roughness (after clamping)
    Roughness,
    /// ambient occlusion (with occlusion strength)
    Occlusion,
    /// emitted radiance
    Emissive,
    /// KHR_materials_clearcoat's reflection
    Clearcoat,
    /// KHR_materials_sheen's lobe
    Sheen,
    /// light through KHR_materials_transmission / _diffuse_transmission
    Transmission,
    /// KHR_materials_iridescence's thin-film Fresnel (data)
    Iridescence,
    /// how lit each point is by the shadow maps, tinted per directional cascade (data)
    Shadows,
    /// the screen-space ambient occlusion of the environment light (data)
    AmbientOcclusion,
}

impl From<DebugViewArg> for glint::DebugView {
    fn from(d: DebugViewArg) -> Self {
        match d {
            DebugViewArg::None => glint::DebugView::None,
            DebugViewArg::Diffuse => glint::DebugView::Diffuse,
            DebugViewArg::Specular => glint::DebugView::Specular,
            DebugViewArg::Lights => glint::DebugView::Lights,
            DebugViewArg::Ibl => glint::DebugView::Ibl,
            DebugViewArg::BaseColor => glint::DebugView::BaseColor,
            DebugViewArg::Normal => glint::DebugView::Normal,
            DebugViewArg::Metallic => glint::DebugView::Metallic,
            DebugViewArg::Roughness => glint::DebugView::Roughness,
            DebugViewArg::Occlusion => glint::DebugView::Occlusion,
            DebugViewArg::Emissive => glint::DebugView::Emissive,
            DebugViewArg::Clearcoat => glint::DebugView::Clearcoat,
            DebugViewArg::Sheen => glint::DebugView::Sheen,
            DebugViewArg::Transmission => glint::DebugView::Transmission,
            DebugViewArg::Iridescence => glint::DebugView::Iridescence,
            DebugViewArg::Shadows => glint::DebugView::Shadows,
            DebugViewArg::AmbientOcclusion => glint::DebugView::AmbientOcclusion,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SsaoResolutionArg {
    /// half from 1280×720 pixels up, full below
    Auto,
    /// one occlusion texel per pixel
    Full,
    /// one occlusion texel per 2×2 pixels
    Half,
}

impl From<SsaoResolutionArg> for SsaoResolution {
    fn from(r: SsaoResolutionArg) -> Self {
        match r {
            SsaoResolutionArg::Auto => SsaoResolution::Auto,
            SsaoResolutionArg::Full => SsaoResolution::Full,
            SsaoResolutionArg::Half => SsaoResolution::Half,
        }
    }
}
