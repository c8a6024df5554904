//! Textures that hold only the channels their materials read. A linear texture read for one or
//! two channels (occlusion in red; roughness and metalness in green and blue) is stored as
//! R8 or R8G8 instead of RGBA8, with a view swizzle that puts each channel back where the
//! shader reads it: a quarter or half of the memory, and the same texels (the mip generator
//! filters each channel alike in every format).

use ash::vk;

use crate::scene::TextureSlot;

/// Channel bits: red, green, blue, alpha.
pub(crate) const R: u8 = 1;
pub(crate) const G: u8 = 2;
pub(crate) const B: u8 = 4;
pub(crate) const A: u8 = 8;
pub(crate) const RGBA: u8 = R | G | B | A;

/// The channels the forward pass reads of a slot's texture (pbr_forward.frag and the
/// extensions' includes; the scene's `TextureSlot` docs say the same). A packed ORM map is
/// both the occlusion and the metallic-roughness texture, so it keeps red, green and blue.
pub(crate) fn slot_channels(slot: TextureSlot) -> u8 {
    use TextureSlot as S;
    match slot {
        S::BaseColor => RGBA,
        S::MetallicRoughness => G | B,
        S::Normal | S::ClearcoatNormal | S::Anisotropy => R | G | B,
        S::Emissive | S::SpecularColor | S::SheenColor | S::DiffuseTransmissionColor => R | G | B,
        S::Occlusion | S::Clearcoat | S::Iridescence | S::Transmission => R,
        S::ClearcoatRoughness | S::IridescenceThickness | S::Thickness => G,
        S::Specular | S::SheenRoughness | S::DiffuseTransmission => A,
    }
}

/// An RGBA8 image's level 0 packed to the channels read of it.
pub(crate) struct Packed {
    pub format: vk::Format,
    /// The default view's mapping: each read channel from where it was packed, ONE elsewhere.
    pub swizzle: [vk::ComponentSwizzle; 4],
    /// The texels, tightly packed.
    pub texels: Vec<u8>,
}

/// Packs a linear RGBA8 image read for one or two `channels` into R8 or R8G8 (`None` for more).
pub(crate) fn pack(width: u32, height: u32, rgba: &[u8], channels: u8) -> Option<Packed> {
    let picked: Vec<usize> = (0..4).filter(|c| channels & (1 << c) != 0).collect();
    let format = match picked.len() {
        1 => vk::Format::R8_UNORM,
        2 => vk::Format::R8G8_UNORM,
        _ => return None,
    };
    if rgba.len() != width as usize * height as usize * 4 {
        return None;
    }
    let mut swizzle = [vk::ComponentSwizzle::ONE; 4];
    let sources = [vk::ComponentSwizzle::R, vk::ComponentSwizzle::G];
    for (&channel, &source) in picked.iter().zip(&sources) {
        swizzle[channel] = source;
    }
    let base: Vec<u8> = match picked[..] {
        [c] => rgba.chunks_exact(4).map(|texel| texel[c]).collect(),
        [c0, c1] => {
            let mut out = Vec::with_capacity(rgba.len() / 2);
            for texel in rgba.chunks_exact(4) {
                out.extend_from_slice(&[texel[c0], texel[c1]]);
            }
            out
        }
        _ => unreachable!("one or two channels"),
    };
    Some(Packed { format, swizzle, texels: base })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_or_two_read_channels_are_packed_with_a_swizzle_that_reads_them_back() {
        // 2×2 RGBA texels; the occlusion reads red only, metallic-roughness green and blue.
        let rgba = [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160];
        let occlusion = pack(2, 2, &rgba, R).expect("one channel");
        assert_eq!(occlusion.format, vk::Format::R8_UNORM);
        assert_eq!(occlusion.texels, vec![10, 50, 90, 130]);
        assert_eq!(occlusion.swizzle[0], vk::ComponentSwizzle::R);
        let mr = pack(2, 2, &rgba, G | B).expect("two channels");
        assert_eq!(mr.format, vk::Format::R8G8_UNORM);
        assert_eq!(mr.texels, vec![20, 30, 60, 70, 100, 110, 140, 150]);
        assert_eq!(&mr.swizzle[1..3], &[vk::ComponentSwizzle::R, vk::ComponentSwizzle::G]);
        assert!(pack(2, 2, &rgba, R | G | B).is_none(), "three channels stay RGBA8");
    }

    #[test]
    fn each_slot_reads_what_its_scene_docs_say() {
        assert_eq!(slot_channels(TextureSlot::Occlusion), R);
        assert_eq!(slot_channels(TextureSlot::MetallicRoughness), G | B);
        assert_eq!(slot_channels(TextureSlot::SheenRoughness), A);
        // Every sRGB slot keeps its colour.
        for (slot, _) in crate::scene::Material::default().texture_slots() {
            if slot.is_srgb() {
                assert_eq!(slot_channels(slot) & (R | G | B), R | G | B, "{slot:?}");
            }
        }
    }
}
