//! `glint compare` against figures computed here from the definitions: identical images score
//! 0 (and pass), a one-pixel change gives exactly the expected PSNR, largest difference, dB and
//! FLIP (FLIP through the nv-flip crate directly), a swapped pair the same, a pixel covered in
//! one image only counts as maximal; bad inputs are one sentence and exit 2; and the dB metric
//! agrees with the fidelity harness's Python implementation on ten scenarios.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

fn compare(args: &[&str]) -> Output {
    common::glint_command("compare-cache").arg("compare").args(args).output().expect("run glint compare")
}

/// The one JSON line's numeric field `name` (None for null).
fn field(json: &str, name: &str) -> Option<f64> {
    let value: serde_json::Value = serde_json::from_str(json.trim()).unwrap_or_else(|e| panic!("{e}: {json}"));
    value[name].as_f64()
}

fn figures(expected: &Path, actual: &Path) -> (String, i32) {
    let out = compare(&["--json", expected.to_str().unwrap(), actual.to_str().unwrap()]);
    (String::from_utf8_lossy(&out.stdout).into_owned(), out.status.code().expect("exit status"))
}

fn save(dir: &Path, name: &str, w: u32, h: u32, rgba: &[u8]) -> PathBuf {
    let path = dir.join(name);
    image::save_buffer(&path, rgba, w, h, image::ExtendedColorType::Rgba8).expect("save png");
    path
}

/// A deterministic opaque 16×16 test card.
fn card() -> Vec<u8> {
    let mut rng = common::Rng::new(7);
    (0..16 * 16).flat_map(|_| [0, 1, 2].map(|_| (rng.next_f64() * 255.0) as u8).into_iter().chain([255])).collect()
}

/// The fidelity harness's YIQ distance (assets/fidelity/tools/fidelity_metric.py) of two opaque
/// 8-bit pixels.
fn yiq(a: [u8; 3], b: [u8; 3]) -> f64 {
    let d: Vec<f64> = (0..3).map(|c| a[c] as f64 - b[c] as f64).collect();
    let y = d[0] * 0.29889531 + d[1] * 0.58662247 + d[2] * 0.11448223;
    let i = d[0] * 0.59597799 - d[1] * 0.27417610 - d[2] * 0.32180189;
    let q = d[0] * 0.21147017 - d[1] * 0.52261711 + d[2] * 0.31114694;
    0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q
}

#[test]
fn identical_images_score_zero_and_pass_every_metric() {
    let dir = common::artefact_dir("compare");
    let a = save(&dir, "card.png", 16, 16, &card());
    let (json, code) = figures(&a, &a);
    assert_eq!(code, 0, "{json}");
    assert_eq!(field(&json, "flip"), Some(0.0));
    assert_eq!(field(&json, "max"), Some(0.0));
    assert_eq!(field(&json, "differing_pixels"), Some(0.0));
    // −∞ dB and ∞ PSNR are null in JSON.
    assert_eq!(field(&json, "db"), None);
    assert_eq!(field(&json, "psnr"), None);
    for metric in ["flip", "db", "psnr", "max"] {
        let out = compare(&["--metric", metric, a.to_str().unwrap(), a.to_str().unwrap()]);
        assert!(out.status.success(), "{metric}: {}", String::from_utf8_lossy(&out.stdout));
    }
}

#[test]
fn a_one_pixel_change_gives_the_expected_figures_either_way_round() {
    let dir = common::artefact_dir("compare");
    let original = card();
    let mut changed = original.clone();
    let k = 4 * (5 * 16 + 9);
    let before = [original[k], original[k + 1], original[k + 2]];
    changed[k] = if before[0] > 127 { before[0] - 40 } else { before[0] + 40 };
    let after = [changed[k], changed[k + 1], changed[k + 2]];
    let a = save(&dir, "one-a.png", 16, 16, &original);
    let b = save(&dir, "one-b.png", 16, 16, &changed);

    let step: f64 = 40.0 / 255.0;
    let psnr = 10.0 * (1.0 / (step * step / (3.0 * 256.0))).log10();
    let ratio = (yiq(before, after).powi(2) / 256.0).sqrt() / 35215.0;
    let db = 10.0 * ratio.log10();
    let flip_of = |x: &[u8], y: &[u8]| {
        let rgb = |v: &[u8]| v.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect::<Vec<u8>>();
        let e = nv_flip::flip(
            nv_flip::FlipImageRgb8::with_data(16, 16, &rgb(x)),
            nv_flip::FlipImageRgb8::with_data(16, 16, &rgb(y)),
            nv_flip::DEFAULT_PIXELS_PER_DEGREE,
        );
        nv_flip::FlipPool::from_image(&e).mean() as f64
    };
    let flip = flip_of(&original, &changed);
    let (ab, code) = figures(&a, &b);
    let (ba, _) = figures(&b, &a);
    println!("a→b {ab}b→a {ba}expected psnr {psnr:.6}, db {db:.6}, flip {flip:.6}");
    // One pixel in 256: FLIP's mean stays under its default 0.01.
    assert_eq!(code, i32::from(flip > 0.01), "{ab}");
    assert!(flip > 0.0);
    for json in [&ab, &ba] {
        let close = |name: &str, want: f64, tolerance: f64| {
            let got = field(json, name).unwrap_or(f64::NAN);
            assert!((got - want).abs() <= tolerance, "{name}: {got} against {want}");
        };
        close("max", step, 1e-6);
        close("psnr", psnr, 1e-4);
        close("db", db, 1e-4);
        close("flip", flip, 1e-4);
        close("differing_pixels", 1.0, 0.0);
    }
    // The figures pass a threshold above them and fail one below.
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());
    assert_eq!(compare(&["--metric", "max", a, b]).status.code(), Some(1), "40 steps are over the default 1/255");
    let t = |v: f64| format!("{v}");
    assert!(compare(&["--metric", "psnr", "--threshold", &t(psnr - 0.01), a, b]).status.success());
    assert_eq!(compare(&["--metric", "psnr", "--threshold", &t(psnr + 0.01), a, b]).status.code(), Some(1));
    assert!(compare(&["--metric", "max", "--threshold", &t(step + 1e-4), a, b]).status.success());
    assert_eq!(compare(&["--metric", "db", "--threshold", &t(db - 0.01), a, b]).status.code(), Some(1));
}

#[test]
fn a_pixel_covered_in_one_image_only_counts_as_maximal_and_the_heatmap_shows_it() {
    let dir = common::artefact_dir("compare");
    let original = card();
    let mut holed = original.clone();
    let k = 4 * (3 * 16 + 3);
    holed[k + 3] = 0;
    let a = save(&dir, "covered.png", 16, 16, &original);
    let b = save(&dir, "holed.png", 16, 16, &holed);
    let heat = dir.join("holed-diff.png");
    let out = compare(&["--json", "--heatmap", heat.to_str().unwrap(), a.to_str().unwrap(), b.to_str().unwrap()]);
    let json = String::from_utf8_lossy(&out.stdout);
    assert_eq!(field(&json, "max"), Some(1.0), "{json}");
    let psnr = 10.0 * (1.0f64 / (3.0 / (3.0 * 256.0))).log10();
    assert!((field(&json, "psnr").unwrap() - psnr).abs() < 1e-4, "{json}");
    // FLIP's map is 1 at that pixel: its mean is at least 1/256.
    assert!(field(&json, "flip").unwrap() >= 1.0 / 256.0, "{json}");
    let map = image::open(&heat).expect("heat map").to_rgb8();
    assert_eq!(map.dimensions(), (16, 16));
    let hole = map.get_pixel(3, 3).0;
    let far = map.get_pixel(12, 12).0;
    assert!(hole.iter().map(|&c| c as u32).sum::<u32>() > 3 * 180, "the hole is not bright: {hole:?}");
    assert!(far.iter().map(|&c| c as u32).sum::<u32>() < 3 * 40, "an equal pixel is not dark: {far:?}");
}

#[test]
fn bad_inputs_are_one_sentence_and_exit_2() {
    let dir = common::artefact_dir("compare");
    let a = save(&dir, "card16.png", 16, 16, &card());
    let small = save(&dir, "card8.png", 8, 8, &card()[..8 * 8 * 4]);
    let text = dir.join("not-an-image.png");
    std::fs::write(&text, "plain text").unwrap();
    let missing = dir.join("missing.png");
    let cases = [
        (a.clone(), small.clone(), "16×16", "size"),
        (a.clone(), missing.clone(), "missing.png", "missing"),
        (text.clone(), a.clone(), "not-an-image.png", "not an image"),
    ];
    for (x, y, names, what) in cases {
        let out = compare(&[x.to_str().unwrap(), y.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{what}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{what}: {stderr}");
        assert!(stderr.contains(names), "{what}: {stderr}");
    }
    let out = compare(&["--heatmap", dir.join("heat.jpg").to_str().unwrap(), a.to_str().unwrap(), a.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn the_db_metric_agrees_with_the_fidelity_harness_on_ten_scenarios() {
    // `rms_distance(filament, cycles)` of assets/fidelity/tools/fidelity_metric.py, printed to
    // four decimals (candidate: the Filament golden; reference: the Cycles golden).
    let harness = [
        ("AlphaBlendModeTest", -14.1600),
        ("AnimatedCube", -15.9406),
        ("Avocado", -25.3579),
        ("Box", -31.3916),
        ("ClearCoatTest", -11.2867),
        ("DamagedHelmet", -15.5070),
        ("Duck", -24.0633),
        ("IridescenceLamp", -13.1582),
        ("SheenCloth", -21.5812),
        ("TextureSettingsTest", -18.5520),
    ];
    let goldens = common::assets().join("fidelity/goldens");
    for (scenario, want) in harness {
        let dir = goldens.join(format!("khronos-{scenario}"));
        let (json, _) = figures(&dir.join("blender-cycles-golden.thumb.webp"), &dir.join("filament-golden.thumb.webp"));
        let db = field(&json, "db").expect("db");
        println!("{scenario}: {db:.4} dB, harness {want:.4}");
        assert!((db - want).abs() < 0.01, "{scenario}: {db} dB against the harness's {want}");
    }
}

#[test]
fn one_8bit_step_is_within_the_default_max_threshold_for_every_value() {
    let dir = common::artefact_dir("compare");
    // Every 8-bit value next to its successor, in the red channel.
    let a: Vec<u8> = (0..255u32).flat_map(|v| [v as u8, 0, 0, 255]).collect();
    let b: Vec<u8> = (0..255u32).flat_map(|v| [v as u8 + 1, 0, 0, 255]).collect();
    let (pa, pb) = (save(&dir, "steps-a.png", 255, 1, &a), save(&dir, "steps-b.png", 255, 1, &b));
    let out = compare(&["--metric", "max", pa.to_str().unwrap(), pb.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stdout));
}

#[test]
fn an_exr_is_compared_as_the_straight_alpha_image_it_stands_for() {
    let dir = common::artefact_dir("compare");
    // Linear 0.5 grey at alpha 0.5 and 1, premultiplied as OpenEXR stores it.
    let exr = dir.join("half.exr");
    let pixels = [(0.25f32, 0.5f32), (0.5, 1.0)];
    exr::prelude::write_rgba_file(&exr, 2, 1, |x, _| {
        let (c, a) = pixels[x];
        (c, c, c, a)
    })
    .expect("write exr");
    // The same as straight sRGB: 0.5 linear is 188/255.
    let png = save(&dir, "half.png", 2, 1, &[188, 188, 188, 128, 188, 188, 188, 255]);
    let (json, code) = figures(&png, &exr);
    assert!(field(&json, "max").unwrap() <= 1.0 / 255.0, "{json}");
    assert!(code == 0 || code == 1, "{json}");
}
