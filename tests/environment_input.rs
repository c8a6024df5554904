//! Loading the shared environment panoramas: Radiance .hdr, OpenEXR scanline PIZ (B/G/R half),
//! tiled + mip-mapped ZIP (largest level, non-power-of-two 1000×500, with and without alpha).

mod common;

use std::path::PathBuf;

use glint::scene::environment::EnvironmentImage;

fn environments() -> PathBuf {
    common::assets().join("environments")
}

#[test]
fn shared_panoramas_load_with_their_sizes() {
    let dir = environments();
    for (file, size) in [
        ("studio_small_03_1k/studio_small_03_1k.hdr", (1024, 512)),
        ("rooitou_park_1k/rooitou_park_1k.hdr", (1024, 512)),
        ("venice_sunset_1k/venice_sunset_1k.exr", (1024, 512)),
        ("StageEnvLatLong/StageEnvLatLong.exr", (1000, 500)),
        ("OrientationLatLong/OrientationLatLong.exr", (1024, 512)),
    ] {
        let image = EnvironmentImage::load(&dir.join(file)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((image.width, image.height), size, "{file}");
        let mean: f64 = image.pixels.iter().flatten().map(|&c| c as f64).sum::<f64>() / (image.pixels.len() * 3) as f64;
        let max = image.pixels.iter().flatten().fold(0f32, |m, &c| m.max(c));
        println!("{file}: {}x{}, mean radiance {mean:.3}, max {max:.1}", image.width, image.height);
        assert!(mean > 0.01 && mean.is_finite(), "{file}: mean {mean}");
        assert!(image.pixels.iter().flatten().all(|c| *c >= 0.0), "{file}: negative radiance");
    }
}

#[test]
fn outdoor_sky_is_brighter_above_than_below() {
    // An independent orientation check on real data: the sky (top rows) of the park panorama
    // carries far more radiance than the ground (bottom rows).
    let dir = environments();
    let image = EnvironmentImage::load(&dir.join("rooitou_park_1k/rooitou_park_1k.hdr")).unwrap();
    let band = |rows: std::ops::Range<u32>| -> f64 {
        let mut sum = 0.0;
        for y in rows.clone() {
            for x in 0..image.width {
                sum += image.pixels[(y * image.width + x) as usize].iter().map(|&c| c as f64).sum::<f64>();
            }
        }
        sum / (rows.len() as f64 * image.width as f64)
    };
    let (sky, ground) = (band(0..image.height / 8), band(image.height * 7 / 8..image.height));
    println!("sky band {sky:.3}, ground band {ground:.3}");
    assert!(sky > 2.0 * ground, "sky {sky} vs ground {ground}: is the image upside down?");
}

#[test]
fn bad_environment_files_are_one_sentence_errors() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("environment-bad");
    std::fs::create_dir_all(&dir).unwrap();
    let fake = dir.join("broken.exr");
    std::fs::write(&fake, b"not an exr at all").unwrap();
    let e = EnvironmentImage::load(&fake).unwrap_err().to_string();
    assert!(e.contains("broken.exr") && !e.contains('\n'), "{e}");
    let e = EnvironmentImage::load(&dir.join("missing.hdr")).unwrap_err().to_string();
    assert!(e.contains("missing.hdr"), "{e}");
    let e = EnvironmentImage::load(&dir.join("picture.png")).unwrap_err().to_string();
    assert!(e.contains(".hdr or .exr"), "{e}");
}
