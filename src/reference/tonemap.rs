//! The display transforms in f64, written from their published sources (not from our GLSL):
//! matrices are given row-major here, as the sources print them.

use glam::{DMat3, DVec3};

use crate::settings::Tonemap;

/// Stephen Hill's ACES fit (BakingLab ACES.hlsl), with three.js's 1/0.6 exposure scale.
pub fn aces(color: DVec3) -> DVec3 {
    let input =
        DMat3::from_cols_array(&[0.59719, 0.35458, 0.04823, 0.07600, 0.90834, 0.01566, 0.02840, 0.13383, 0.83777])
            .transpose();
    let output = DMat3::from_cols_array(&[
        1.60475, -0.53108, -0.07367, -0.10208, 1.10813, -0.00605, -0.00327, -0.07276, 1.07602,
    ])
    .transpose();
    let v = input * (color / 0.6);
    let rrt_odt = |x: f64| (x * (x + 0.0245786) - 0.000090537) / (x * (0.983729 * x + 0.4329510) + 0.238081);
    (output * DVec3::new(rrt_odt(v.x), rrt_odt(v.y), rrt_odt(v.z))).clamp(DVec3::ZERO, DVec3::ONE)
}

/// Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral).
pub fn neutral(color: DVec3) -> DVec3 {
    const START_COMPRESSION: f64 = 0.8 - 0.04;
    const DESATURATION: f64 = 0.15;
    let x = color.min_element();
    let offset = if x < 0.08 { x - 6.25 * x * x } else { 0.04 };
    let color = color - DVec3::splat(offset);
    let peak = color.max_element();
    if peak < START_COMPRESSION {
        return color.clamp(DVec3::ZERO, DVec3::ONE);
    }
    let d = 1.0 - START_COMPRESSION;
    let new_peak = 1.0 - d * d / (peak + d - START_COMPRESSION);
    let color = color * (new_peak / peak);
    let g = 1.0 - 1.0 / (DESATURATION * (peak - new_peak) + 1.0);
    color.lerp(DVec3::splat(new_peak), g).clamp(DVec3::ZERO, DVec3::ONE)
}

/// Rows of the AgX inset matrix (three.js / Filament), applied to linear Rec.2020.
const AGX_INSET_ROWS: [f64; 9] = [
    0.856627153315983,
    0.0951212405381588,
    0.0482516061458583,
    0.137318972929847,
    0.761241990602591,
    0.101439036467562,
    0.11189821299995,
    0.0767994186031903,
    0.811302368396859,
];
/// Rows of the inverse of the AgX outset matrix.
const AGX_OUTSET_INV_ROWS: [f64; 9] = [
    0.899796955911611,
    0.0871996192028351,
    0.013003424885555,
    0.11142098895748,
    0.875575586156966,
    0.0130034248855548,
    0.11142098895748,
    0.0871996192028349,
    0.801379391839686,
];
/// ITU-R BT.2407 linear Rec.2020 → linear Rec.709, row-major.
const REC2020_TO_REC709_ROWS: [f64; 9] = [1.6605, -0.5876, -0.0728, -0.1246, 1.1329, -0.0083, -0.0182, -0.1006, 1.1187];

fn rows(r: &[f64; 9]) -> DMat3 {
    DMat3::from_cols_array(r).transpose()
}

/// AgX as three.js implements Blender's: inset, log2 encode over [−12.47393, 4.026069] EV,
/// 6th-order sigmoid fit, outset, 2.2 power, back to Rec.709, clamp.
pub fn agx(color: DVec3) -> DVec3 {
    const MIN_EV: f64 = -12.47393;
    const MAX_EV: f64 = 4.026069;
    let to_709 = rows(&REC2020_TO_REC709_ROWS);
    let v = (to_709.inverse() * color).max(DVec3::ZERO);
    let v = rows(&AGX_INSET_ROWS) * v;
    let encode = |x: f64| ((x.max(1e-10).log2() - MIN_EV) / (MAX_EV - MIN_EV)).clamp(0.0, 1.0);
    let sigmoid = |x: f64| {
        15.5 * x.powi(6) - 40.14 * x.powi(5) + 31.96 * x.powi(4) - 6.868 * x.powi(3) + 0.4298 * x.powi(2) + 0.1191 * x
            - 0.00232
    };
    let v = DVec3::new(sigmoid(encode(v.x)), sigmoid(encode(v.y)), sigmoid(encode(v.z)));
    let v = rows(&AGX_OUTSET_INV_ROWS).inverse() * v;
    let v = DVec3::new(v.x.max(0.0).powf(2.2), v.y.max(0.0).powf(2.2), v.z.max(0.0).powf(2.2));
    (to_709 * v).clamp(DVec3::ZERO, DVec3::ONE)
}

pub fn apply(op: Tonemap, color: DVec3) -> DVec3 {
    match op {
        Tonemap::Aces => aces(color),
        Tonemap::Neutral => neutral(color),
        Tonemap::Agx => agx(color),
        Tonemap::Linear => color.clamp(DVec3::ZERO, DVec3::ONE),
    }
}

/// The exact sRGB OETF (IEC 61966-2-1).
pub fn srgb_encode(linear: f64) -> f64 {
    let c = linear.clamp(0.0, 1.0);
    if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Tone map, encode and quantise to 8 bits (round to nearest).
pub fn display_u8(op: Tonemap, color: DVec3) -> [u8; 3] {
    let c = apply(op, color);
    [c.x, c.y, c.z].map(|v| (srgb_encode(v) * 255.0).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_preserve_white() {
        // Transcription check: the AgX inset/outset and colour-space matrices map white to
        // white (each row sums to 1), which catches a transposed table.
        for m in [&AGX_INSET_ROWS, &AGX_OUTSET_INV_ROWS, &REC2020_TO_REC709_ROWS] {
            let white = rows(m) * DVec3::ONE;
            assert!((white - DVec3::ONE).abs().max_element() < 2e-4, "{white:?}");
        }
    }

    #[test]
    fn neutral_is_identity_below_compression() {
        let c = DVec3::new(0.5, 0.3, 0.2);
        // offset is 0.04 for min ≥ 0.08, so the output is the input minus 0.04.
        assert!((neutral(c) - (c - DVec3::splat(0.04))).abs().max_element() < 1e-12);
    }

    #[test]
    fn srgb_endpoints() {
        assert_eq!(srgb_encode(0.0), 0.0);
        assert!((srgb_encode(1.0) - 1.0).abs() < 1e-12);
        assert!((srgb_encode(0.18) - 0.4614).abs() < 1e-3);
    }
}
