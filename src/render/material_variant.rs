//! What of a material selects its forward pipeline variant: the specialization constants that
//! let a pipeline leave out what the material does not use, since llvmpipe runs every side of a
//! runtime branch and pays for every texture read.

use super::gpu_types::GpuMaterial;
use crate::scene::{AlphaMode, Material, TextureRef, TextureSlot, UvTransform};

/// A material's pipeline-variant bits. Texture-slot masks have bit i for slot i (`TextureSlot`
/// order, the shaders' `TEX_*`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(crate) struct MaterialVariant {
    /// `MATERIAL_FEATURE_*`: the material extensions it evaluates (`SPEC_MATERIAL_FEATURES`).
    pub features: u32,
    /// The slots that name a texture (`SPEC_TEXTURED_SLOTS`).
    pub textured: u32,
    /// The textured slots read through UV set 0 untransformed (`SPEC_PLAIN_UV_SLOTS`).
    pub plain_uv: u32,
    /// The slots read through the vertex stage's UV channels A and B (`SPEC_UV_CHANNEL_*`).
    pub uv_channels: [u32; 2],
    /// Occlusion and metallic-roughness are one texture read the same way (a packed ORM map):
    /// the occlusion comes from the metallic-roughness sample's red channel, one texture read
    /// less per pixel (`SPEC_OCCLUSION_IN_METALLIC_ROUGHNESS`).
    pub occlusion_in_metallic_roughness: bool,
}

/// The base-colour slot's bit in the slot masks.
const BASE_COLOR_SLOT_BIT: u32 = 1 << TextureSlot::BaseColor as u32;

impl MaterialVariant {
    pub fn of(m: &Material) -> Self {
        let slots = m.texture_slots();
        let occlusion = slots[TextureSlot::Occlusion as usize].1;
        Self {
            features: GpuMaterial::features(m),
            textured: slot_bits(m, |_| true),
            plain_uv: slot_bits(m, plain),
            uv_channels: uv_channel_slots(m),
            occlusion_in_metallic_roughness: occlusion.is_some()
                && occlusion == slots[TextureSlot::MetallicRoughness as usize].1,
        }
    }

    /// The variant an alphaMode MASK draw uses: after its `discard` a quad's derivatives are
    /// undefined where a neighbour was cut out, so only the base colour, sampled before it,
    /// samples with implicit derivatives.
    pub fn alpha_tested(self) -> Self {
        Self {
            plain_uv: self.plain_uv & BASE_COLOR_SLOT_BIT,
            uv_channels: self.uv_channels.map(|bits| bits & BASE_COLOR_SLOT_BIT),
            ..self
        }
    }
}

/// What of a draw selects its forward pipeline besides the frame's settings: its material's
/// variant and alpha mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MaterialShading {
    pub variant: MaterialVariant,
    /// alphaMode BLEND.
    pub blend: bool,
    /// alphaMode MASK.
    pub alpha_masked: bool,
}

impl MaterialShading {
    pub fn of(m: &Material) -> Self {
        Self {
            variant: MaterialVariant::of(m),
            blend: m.alpha_mode == AlphaMode::Blend,
            alpha_masked: matches!(m.alpha_mode, AlphaMode::Mask(_)),
        }
    }
}

/// A slot read through UV set 0 with no KHR_texture_transform.
fn plain(r: &TextureRef) -> bool {
    r.tex_coord == 0 && r.transform == UvTransform::default()
}

/// The textured slots that are not plain, grouped by (UV set, transform) in slot order; the
/// first two groups become the vertex stage's UV channels A and B, the rest keep explicit
/// gradients.
fn uv_channel_slots(m: &Material) -> [u32; 2] {
    let mut groups: Vec<((u32, UvTransform), u32)> = Vec::new();
    for (i, (_, r)) in m.texture_slots().iter().enumerate() {
        let Some(r) = r.filter(|r| !plain(r)) else { continue };
        // The shaders read set min(tex_coord, 1).
        let key = (r.tex_coord.min(1), r.transform);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, bits)) => *bits |= 1 << i,
            None => groups.push((key, 1 << i)),
        }
    }
    [groups.first().map_or(0, |g| g.1), groups.get(1).map_or(0, |g| g.1)]
}

/// Bit i set when texture slot i names a texture that `keep` accepts.
fn slot_bits(m: &Material, keep: impl Fn(&TextureRef) -> bool) -> u32 {
    m.texture_slots()
        .iter()
        .enumerate()
        .filter(|(_, (_, r))| r.as_ref().is_some_and(&keep))
        .fold(0, |bits, (i, _)| bits | 1 << i)
}

#[cfg(test)]
mod tests {
    use super::MaterialVariant;
    use crate::scene::material::{TextureRef, TextureSlot, UvTransform};
    use crate::scene::Material;
    use glam::{Vec2, Vec3};

    fn set(m: &mut Material, slot: TextureSlot, texture: usize, tex_coord: u32, transform: UvTransform) {
        *m.texture_slot_mut(slot).expect("a core slot") = Some(TextureRef { texture, tex_coord, transform });
    }

    fn bit(slot: TextureSlot) -> u32 {
        1 << slot as u32
    }

    #[test]
    fn uv_channels_group_slots_by_set_and_transform() {
        let tiled = UvTransform { scale: Vec2::splat(30.0), ..Default::default() };
        let shifted = UvTransform { offset: Vec2::new(0.5, 0.0), ..Default::default() };
        let mut m = Material::new("m", Vec3::ONE, 0.0, 1.0);
        set(&mut m, TextureSlot::BaseColor, 0, 0, tiled);
        set(&mut m, TextureSlot::MetallicRoughness, 1, 0, UvTransform::default()); // plain
        set(&mut m, TextureSlot::Normal, 2, 0, tiled);
        set(&mut m, TextureSlot::Occlusion, 3, 1, tiled); // another set: another channel
        set(&mut m, TextureSlot::Emissive, 4, 0, shifted); // a third pair keeps explicit gradients
        let v = MaterialVariant::of(&m);
        assert_eq!(v.plain_uv, bit(TextureSlot::MetallicRoughness));
        assert_eq!(
            v.uv_channels,
            [bit(TextureSlot::BaseColor) | bit(TextureSlot::Normal), bit(TextureSlot::Occlusion)]
        );
        assert!(!v.occlusion_in_metallic_roughness);
        let masked = v.alpha_tested();
        assert_eq!((masked.plain_uv, masked.uv_channels), (0, [bit(TextureSlot::BaseColor), 0]));
    }

    #[test]
    fn a_packed_orm_texture_is_read_once_only_when_both_slots_read_it_alike() {
        let mut m = Material::new("m", Vec3::ONE, 0.0, 1.0);
        set(&mut m, TextureSlot::MetallicRoughness, 7, 0, UvTransform::default());
        set(&mut m, TextureSlot::Occlusion, 7, 0, UvTransform::default());
        assert!(MaterialVariant::of(&m).occlusion_in_metallic_roughness);
        set(&mut m, TextureSlot::Occlusion, 7, 1, UvTransform::default());
        assert!(!MaterialVariant::of(&m).occlusion_in_metallic_roughness, "another UV set");
        set(&mut m, TextureSlot::Occlusion, 8, 0, UvTransform::default());
        assert!(!MaterialVariant::of(&m).occlusion_in_metallic_roughness, "another texture");
        *m.texture_slot_mut(TextureSlot::Occlusion).expect("core") = None;
        *m.texture_slot_mut(TextureSlot::MetallicRoughness).expect("core") = None;
        assert!(!MaterialVariant::of(&m).occlusion_in_metallic_roughness, "no textures");
    }
}
