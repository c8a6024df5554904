//! The four figures of a comparison of EXPECTED with ACTUAL.
//!
//! A pixel is covered where its alpha is above 0. Where one image covers a pixel and the other
//! does not, FLIP, PSNR and the largest difference count the pixel as maximally wrong (1); the
//! render-fidelity dB metric follows its own definition (below). FLIP and PSNR see each image
//! composited over white by its own alpha, as the dB metric does.

use super::image::RgbaImage;

/// Largest value of the YIQ colour distance below (pixelmatch's), for 8-bit channels.
const MAX_YIQ_DISTANCE: f64 = 35215.0;

/// Every figure, and the per-pixel maps a heat map shows.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Width of both images.
    pub width: u32,
    /// Height of both images.
    pub height: u32,
    /// Mean FLIP error (Andersson et al. 2020, LDR), 0 = identical, 1 = maximally different.
    pub flip: f64,
    /// The render-fidelity metric (model-viewer / Khronos glTF-Render-Fidelity): the RMS of the
    /// per-pixel YIQ distance over ACTUAL's covered pixels, over its maximum, in dB (10·log10);
    /// lower is closer, −∞ when identical, NaN when ACTUAL covers no pixel.
    pub db: f64,
    /// Peak signal-to-noise ratio over the RGB channels, dB; higher is closer, ∞ when identical.
    pub psnr: f64,
    /// The largest difference of any RGBA channel of a pixel covered in either image, in [0, 1].
    pub max: f64,
    /// Pixels that differ in any channel (covered in either image).
    pub differing: u64,
    /// Per pixel: FLIP's error.
    pub flip_map: Vec<f32>,
    /// Per pixel: the largest channel difference.
    pub difference_map: Vec<f32>,
}

fn covered(p: [f32; 4]) -> bool {
    p[3] > 0.0
}

/// `p` composited over white by its alpha.
fn over_white(p: [f32; 4]) -> [f32; 3] {
    [0, 1, 2].map(|c| 1.0 + (p[c] - 1.0) * p[3])
}

/// Compares two images of the same size (the caller checks).
pub fn compare(expected: &RgbaImage, actual: &RgbaImage) -> Comparison {
    assert_eq!((expected.width, expected.height), (actual.width, actual.height), "compare: sizes differ");
    let n = expected.pixels.len();
    let (mut squared, mut max, mut differing) = (0.0f64, 0.0f64, 0u64);
    let mut difference_map = vec![0.0f32; n];
    let (mut yiq_sum, mut yiq_counted) = (0.0f64, 0u64);
    for ((&e, &a), slot) in expected.pixels.iter().zip(&actual.pixels).zip(difference_map.iter_mut()) {
        let (ce, ca) = (covered(e), covered(a));
        if ca {
            yiq_sum += yiq_distance(e, a).powi(2);
            yiq_counted += 1;
        }
        let d = if ce != ca {
            squared += 3.0;
            1.0
        } else if ce {
            let (we, wa) = (over_white(e), over_white(a));
            squared += (0..3).map(|c| ((we[c] - wa[c]) as f64).powi(2)).sum::<f64>();
            (0..4).map(|c| (e[c] - a[c]).abs()).fold(0.0f32, f32::max)
        } else {
            0.0
        };
        if d > 0.0 {
            differing += 1;
        }
        *slot = d;
        max = max.max(d as f64);
    }
    let mse = squared / (3 * n) as f64;
    let psnr = if mse > 0.0 { 10.0 * (1.0 / mse).log10() } else { f64::INFINITY };
    let db = if yiq_counted == 0 {
        f64::NAN
    } else {
        let ratio = (yiq_sum / yiq_counted as f64).sqrt() / MAX_YIQ_DISTANCE;
        if ratio > 0.0 {
            10.0 * ratio.log10()
        } else {
            f64::NEG_INFINITY
        }
    };
    let flip_map = flip_map(expected, actual);
    let flip = flip_map.iter().map(|&v| v as f64).sum::<f64>() / n as f64;
    Comparison {
        width: expected.width,
        height: expected.height,
        flip,
        db,
        psnr,
        max,
        differing,
        flip_map,
        difference_map,
    }
}

/// The YIQ colour distance of pixelmatch (Kotsarenko & Ramos 2010) between two pixels, each
/// composited over white, on the 0–255 scale the metric is defined on.
fn yiq_distance(expected: [f32; 4], actual: [f32; 4]) -> f64 {
    let blend = |p: [f32; 4]| [0, 1, 2].map(|c| 255.0 + (p[c] as f64 * 255.0 - 255.0) * p[3] as f64);
    let (e, a) = (blend(expected), blend(actual));
    let d = [a[0] - e[0], a[1] - e[1], a[2] - e[2]];
    let y = d[0] * 0.29889531 + d[1] * 0.58662247 + d[2] * 0.11448223;
    let i = d[0] * 0.59597799 - d[1] * 0.27417610 - d[2] * 0.32180189;
    let q = d[0] * 0.21147017 - d[1] * 0.52261711 + d[2] * 0.31114694;
    0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q
}

/// FLIP's per-pixel error of the images composited over white (8-bit sRGB, the LDR FLIP's
/// input), with 1 where only one image covers the pixel.
fn flip_map(expected: &RgbaImage, actual: &RgbaImage) -> Vec<f32> {
    let rgb8 = |image: &RgbaImage| -> Vec<u8> {
        image.pixels.iter().flat_map(|&p| over_white(p).map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)).collect()
    };
    let (w, h) = (expected.width, expected.height);
    let error = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(w, h, &rgb8(expected)),
        nv_flip::FlipImageRgb8::with_data(w, h, &rgb8(actual)),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let mut map = error.to_vec();
    for (i, v) in map.iter_mut().enumerate() {
        if covered(expected.pixels[i]) != covered(actual.pixels[i]) {
            *v = 1.0;
        }
    }
    map
}

/// An 8-bit RGB heat map of a per-pixel error in [0, 1] through FLIP's magma colour map.
pub fn heatmap(errors: &[f32]) -> Vec<u8> {
    let lut = nv_flip::magma_lut().to_vec();
    let entries = lut.len() / 3;
    errors
        .iter()
        .flat_map(|&e| {
            let k = ((e.clamp(0.0, 1.0) * (entries - 1) as f32).round() as usize).min(entries - 1);
            [lut[3 * k], lut[3 * k + 1], lut[3 * k + 2]]
        })
        .collect()
}
