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

/// How an RGBA8 image is stored packed to the channels read of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Packing {
    pub format: vk::Format,
    /// The default view's mapping: each read channel from where it was packed, ONE elsewhere.
    pub swizzle: [vk::ComponentSwizzle; 4],
    /// The RGBA channels kept, in the packed texel's order (`count` of them).
    picked: [usize; 2],
    count: usize,
}

/// The packing for an image read for `channels`, or `None` where it stays RGBA8 (three or
/// four channels read).
pub(crate) fn packing(channels: u8) -> Option<Packing> {
    let picked: Vec<usize> = (0..4).filter(|c| channels & (1 << c) != 0).collect();
    let format = match picked.len() {
        1 => vk::Format::R8_UNORM,
        2 => vk::Format::R8G8_UNORM,
        _ => return None,
    };
    let mut swizzle = [vk::ComponentSwizzle::ONE; 4];
    let sources = [vk::ComponentSwizzle::R, vk::ComponentSwizzle::G];
    for (&channel, &source) in picked.iter().zip(&sources) {
        swizzle[channel] = source;
    }
    Some(Packing { format, swizzle, picked: [picked[0], *picked.last().expect("one or two")], count: picked.len() })
}

impl Packing {
    /// Bytes per packed texel.
    pub fn texel_bytes(&self) -> usize {
        self.count
    }

    /// Writes the kept channels of the RGBA8 texels `rgba` into `out` (`texel_bytes` each).
    pub fn pick_into(&self, rgba: &[u8], out: &mut [u8]) {
        match self.count {
            1 => {
                for (texel, o) in rgba.chunks_exact(4).zip(out.iter_mut()) {
                    *o = texel[self.picked[0]];
                }
            }
            _ => {
                for (texel, o) in rgba.chunks_exact(4).zip(out.chunks_exact_mut(2)) {
                    o[0] = texel[self.picked[0]];
                    o[1] = texel[self.picked[1]];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_or_two_read_channels_are_packed_with_a_swizzle_that_reads_them_back() {
        // 2×2 RGBA texels; the occlusion reads red only, metallic-roughness green and blue.
        let rgba = [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160];
        let picked = |packing: Packing| {
            let mut out = vec![0; 4 * packing.texel_bytes()];
            packing.pick_into(&rgba, &mut out);
            out
        };
        let occlusion = packing(R).expect("one channel");
        assert_eq!(occlusion.format, vk::Format::R8_UNORM);
        assert_eq!(picked(occlusion), vec![10, 50, 90, 130]);
        assert_eq!(occlusion.swizzle[0], vk::ComponentSwizzle::R);
        let mr = packing(G | B).expect("two channels");
        assert_eq!(mr.format, vk::Format::R8G8_UNORM);
        assert_eq!(picked(mr), vec![20, 30, 60, 70, 100, 110, 140, 150]);
        assert_eq!(&mr.swizzle[1..3], &[vk::ComponentSwizzle::R, vk::ComponentSwizzle::G]);
        let alpha = packing(A).expect("one channel");
        assert_eq!(picked(alpha), vec![40, 80, 120, 160]);
        assert!(packing(R | G | B).is_none(), "three channels stay RGBA8");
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
