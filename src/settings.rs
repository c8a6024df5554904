//! Shading settings shared by the renderer, the CPU reference and the CLI (no `ash`).

use crate::shader_interface as si;

/// Which BRDF the forward pass evaluates (DESIGN.md, "Shading").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BrdfVariant {
    /// glTF 2.0 Appendix B: GGX, height-correlated Smith, Schlick, dielectric `fresnel_mix`.
    #[default]
    Khronos,
    /// The design notes' listing: Schlick-GGX G with k = (r + 1)² / 8, kD = (1 − F)(1 − m).
    Seed,
}

impl BrdfVariant {
    /// The value of the `SPEC_BRDF_VARIANT` specialization constant.
    pub fn shader_id(self) -> u32 {
        match self {
            BrdfVariant::Khronos => si::BRDF_KHRONOS,
            BrdfVariant::Seed => si::BRDF_SEED,
        }
    }
}

/// Display transform applied after exposure (DESIGN.md, "Conventions").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Tonemap {
    /// Stephen Hill's fit of the ACES RRT + ODT (as three.js and model-viewer apply it).
    Aces,
    /// Khronos PBR Neutral: base colours reproduce unchanged up to its compression knee.
    #[default]
    Neutral,
    /// Blender's AgX (minimal AgX with the Filament look-up, as three.js implements it).
    Agx,
    /// Clamp only.
    Linear,
}

impl Tonemap {
    /// Every tone mapper, in the order the command line and viewer list them.
    pub const ALL: [Tonemap; 4] = [Tonemap::Aces, Tonemap::Neutral, Tonemap::Agx, Tonemap::Linear];

    /// The value of the tone-map pass's `SPEC_TONEMAP_OPERATOR` specialization constant.
    pub fn shader_id(self) -> u32 {
        match self {
            Tonemap::Aces => si::TONEMAP_ACES,
            Tonemap::Neutral => si::TONEMAP_NEUTRAL,
            Tonemap::Agx => si::TONEMAP_AGX,
            Tonemap::Linear => si::TONEMAP_LINEAR,
        }
    }
}

/// Which part of the shading a frame shows (debugging and term-by-term tests).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum DebugView {
    /// The final image.
    #[default]
    None,
    /// The IBL Lambert term: irradiance × diffuse colour, before the Fresnel split.
    Diffuse,
    /// The IBL specular term.
    Specular,
    /// Punctual lights only.
    Lights,
    /// Image-based lighting only.
    Ibl,
    /// Material inputs as data (tone-mapped with `linear`, no exposure): the base colour
    /// (factor × texture × vertex colour, linear).
    BaseColor,
    /// The shading normal (after normal mapping), world space, mapped from [−1, 1] to [0, 1].
    Normal,
    /// Metalness (factor × texture blue channel).
    Metallic,
    /// Perceptual roughness (factor × texture green channel).
    Roughness,
    /// Ambient occlusion (texture red channel, by strength).
    Occlusion,
    /// Emitted radiance (factor × texture × strength).
    Emissive,
    /// KHR_materials_clearcoat's reflection (punctual + IBL, weighted by the coat's blend).
    Clearcoat,
    /// KHR_materials_sheen's lobe (punctual + IBL).
    Sheen,
    /// What KHR_materials_transmission and KHR_materials_diffuse_transmission let through
    /// (punctual + what lies behind, volume attenuation included).
    Transmission,
    /// KHR_materials_iridescence's thin-film Fresnel at the view angle, × its strength (data:
    /// no lighting, no exposure).
    Iridescence,
    /// How lit each point is by the lights' shadow maps (1 lit, 0 shadowed; the mean over the
    /// lights that cast), tinted per directional cascade near to far: red, green, blue, yellow.
    Shadows,
    /// The screen-space ambient occlusion that dims the environment light (1 open, 0 hidden;
    /// 1 on glass and blended surfaces, which do not use it).
    AmbientOcclusion,
}

impl DebugView {
    /// The value of `FrameUniforms::debug_view`.
    pub fn shader_id(self) -> u32 {
        match self {
            DebugView::None => si::DEBUG_VIEW_NONE,
            DebugView::Diffuse => si::DEBUG_VIEW_DIFFUSE,
            DebugView::Specular => si::DEBUG_VIEW_SPECULAR,
            DebugView::Lights => si::DEBUG_VIEW_LIGHTS,
            DebugView::Ibl => si::DEBUG_VIEW_IBL,
            DebugView::BaseColor => si::DEBUG_VIEW_BASE_COLOR,
            DebugView::Normal => si::DEBUG_VIEW_NORMAL,
            DebugView::Metallic => si::DEBUG_VIEW_METALLIC,
            DebugView::Roughness => si::DEBUG_VIEW_ROUGHNESS,
            DebugView::Occlusion => si::DEBUG_VIEW_OCCLUSION,
            DebugView::Emissive => si::DEBUG_VIEW_EMISSIVE,
            DebugView::Clearcoat => si::DEBUG_VIEW_CLEARCOAT,
            DebugView::Sheen => si::DEBUG_VIEW_SHEEN,
            DebugView::Transmission => si::DEBUG_VIEW_TRANSMISSION,
            DebugView::Iridescence => si::DEBUG_VIEW_IRIDESCENCE,
            DebugView::Shadows => si::DEBUG_VIEW_SHADOWS,
            DebugView::AmbientOcclusion => si::DEBUG_VIEW_AMBIENT_OCCLUSION,
        }
    }

    /// Every view, in menu order.
    pub const ALL: [DebugView; 17] = [
        DebugView::None,
        DebugView::BaseColor,
        DebugView::Normal,
        DebugView::Metallic,
        DebugView::Roughness,
        DebugView::Occlusion,
        DebugView::Emissive,
        DebugView::Diffuse,
        DebugView::Specular,
        DebugView::Ibl,
        DebugView::Lights,
        DebugView::Clearcoat,
        DebugView::Sheen,
        DebugView::Transmission,
        DebugView::Iridescence,
        DebugView::Shadows,
        DebugView::AmbientOcclusion,
    ];

    /// Views of material data rather than radiance.
    pub fn is_data(self) -> bool {
        (si::DEBUG_VIEW_FIRST_DATA..=si::DEBUG_VIEW_LAST_DATA).contains(&self.shader_id())
            || self == DebugView::Iridescence
            || self == DebugView::Shadows
            || self == DebugView::AmbientOcclusion
    }
}

/// The resolution screen-space ambient occlusion is computed at. Its denoiser always writes
/// one visibility per output pixel, weighing the computed texels by depth (a joint bilateral
/// upsample), so the choice trades the occlusion's detail for its cost.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SsaoResolution {
    /// Half for targets of at least `AUTO_HALF_FROM_PIXELS` pixels, full below. At half, the
    /// denoiser spans 8×8 output pixels, which washes out a contact shadow a few pixels wide:
    /// on a 256² image of a test board with raised labels (TextureSettingsTest) that moved the
    /// image by a mean FLIP of 0.04; from 720p up such shadows are wider than the span.
    #[default]
    Auto,
    /// One GTAO texel per pixel.
    Full,
    /// One GTAO texel per 2×2 pixels: a quarter of GTAO's cost, its largest part.
    Half,
}

impl SsaoResolution {
    /// The target size (in pixels) from which `Auto` computes at half resolution: 1280×720.
    pub const AUTO_HALF_FROM_PIXELS: u64 = 1280 * 720;

    /// Output pixels per GTAO texel along each axis, for a `width`×`height` target.
    pub fn scale(self, width: u32, height: u32) -> u32 {
        match self {
            SsaoResolution::Full => 1,
            SsaoResolution::Half => 2,
            SsaoResolution::Auto => {
                if width as u64 * height as u64 >= Self::AUTO_HALF_FROM_PIXELS {
                    2
                } else {
                    1
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::SsaoResolution;

    #[test]
    fn auto_ssao_resolution_halves_from_720p_up() {
        assert_eq!(SsaoResolution::Auto.scale(1280, 720), 2);
        assert_eq!(SsaoResolution::Auto.scale(720, 1280), 2);
        assert_eq!(SsaoResolution::Auto.scale(1279, 720), 1);
        assert_eq!(SsaoResolution::Auto.scale(256, 256), 1);
        assert_eq!(SsaoResolution::Full.scale(3840, 2160), 1);
        assert_eq!(SsaoResolution::Half.scale(16, 16), 2);
    }
}
