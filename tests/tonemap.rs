//! The GPU tone-map pass against the published formulas (`glint::reference::tonemap`, f64):
//! every operator over a ramp of known inputs, to 1/255 after the sRGB encode.

mod common;

use glam::DVec3;
use glint::reference::tonemap::display_u8;
use glint::{Renderer, Tonemap};

const WIDTH: u32 = 256;

/// Rows: grey, warm, cool and saturated ramps, log-spaced from 1e-4 to 64, plus a zero.
fn ramp() -> Vec<DVec3> {
    let tints = [DVec3::ONE, DVec3::new(1.0, 0.5, 0.1), DVec3::new(0.1, 0.6, 1.0), DVec3::new(1.0, 0.02, 0.3)];
    let mut pixels = Vec::new();
    for tint in tints {
        for i in 0..WIDTH {
            let x = if i == 0 { 0.0 } else { 1e-4 * (64.0f64 / 1e-4).powf((i - 1) as f64 / (WIDTH - 2) as f64) };
            pixels.push(tint * x);
        }
    }
    pixels
}

#[test]
fn tone_mappers_match_published_formulas() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let inputs = ramp();
    let height = inputs.len() as u32 / WIDTH;
    // Inputs go up as f32; the reference sees the same f32-rounded values.
    let pixels: Vec<[f32; 4]> = inputs.iter().map(|c| [c.x as f32, c.y as f32, c.z as f32, 1.0]).collect();
    for op in Tonemap::ALL {
        let out = renderer.tonemap_pixels(&pixels, WIDTH, height, op).expect("tonemap");
        let mut worst = 0;
        for (i, p) in pixels.iter().enumerate() {
            let input = DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64);
            let expected = display_u8(op, input);
            for c in 0..3 {
                let diff = (out[4 * i + c] as i32 - expected[c] as i32).abs();
                worst = worst.max(diff);
                assert!(
                    diff <= 1,
                    "{op:?}: input {input:?} channel {c}: GPU {} vs formula {}",
                    out[4 * i + c],
                    expected[c]
                );
            }
            assert_eq!(out[4 * i + 3], 255, "opaque input keeps alpha 255");
        }
        println!("{op:?}: max |GPU − formula| = {worst}/255 over {} pixels", pixels.len());
    }
    common::assert_validation_clean(&device);
}

#[test]
fn coverage_is_unpremultiplied_before_tone_mapping() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    // A half-covered pixel holds 0.5 × radiance; its colour must be that of full radiance.
    let radiance = [0.6f32, 0.3, 0.1];
    let pixels = [
        [radiance[0], radiance[1], radiance[2], 1.0],
        [radiance[0] * 0.5, radiance[1] * 0.5, radiance[2] * 0.5, 0.5],
        [0.0; 4],
    ];
    let out = renderer.tonemap_pixels(&pixels, 3, 1, Tonemap::Neutral).expect("tonemap");
    assert_eq!(&out[0..3], &out[4..7], "half coverage changes the colour");
    assert_eq!((out[3], out[7], out[11]), (255, 128, 0), "alpha is coverage");
    common::assert_validation_clean(&device);
}
