//! Golden images: `glint render` of shared sample models at 256×256, compared with NVIDIA FLIP
//! (mean error over the image, per-test threshold) against tests/goldens/. Every golden was
//! checked by eye against the model's Khronos screenshot (its pass/fail markers read "pass")
//! before it was committed. On failure, `-actual` and `-diff` PNGs go to target/golden/.
//! A missing golden fails, unless GLINT_BLESS=1, which (re)writes the goldens.

mod common;

use std::path::Path;

const SIZE: u32 = 256;

struct Case {
    name: &'static str,
    /// Relative to `assets/models`.
    file: &'static str,
    /// Largest accepted mean FLIP error.
    max_mean_flip: f32,
    /// Extra `glint render` options (animation poses).
    args: &'static [&'static str],
}

// Re-blessed when screen-space ambient occlusion became the default, each with its fidelity
// score against Cycles without → with it (dB, lower is closer): TextureSettingsTest −18.66 →
// −19.02, TextureCoordinateTest −24.76 → −27.41, AlphaBlendModeTest −13.41 → −13.34,
// VertexColorTest −25.89 → −28.20, OrientationTest −18.11 → −18.09, NormalTangentTest −18.06 →
// −18.06, ClearCoatTest −11.35 → −11.45, SheenCloth −16.23 → −18.22, TransmissionTest −15.45 →
// −15.51, AttenuationTest −20.45 → −20.46, AnisotropyStrengthTest −14.59 → −14.60; the others
// stayed within their limits. The figures in the comments below are those at first blessing.
const CASES: &[Case] = &[
    Case {
        name: "texture_settings",
        file: "TextureSettingsTest/glTF/TextureSettingsTest.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    Case {
        name: "texture_transform",
        file: "TextureTransformTest/glTF/TextureTransformTest.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    Case {
        name: "texture_coordinate",
        file: "TextureCoordinateTest/glTF/TextureCoordinateTest.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    Case {
        name: "alpha_blend_mode",
        file: "AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb",
        max_mean_flip: 0.01,
        args: &[],
    },
    Case { name: "vertex_color", file: "VertexColorTest/glTF/VertexColorTest.gltf", max_mean_flip: 0.01, args: &[] },
    Case { name: "orientation", file: "OrientationTest/glTF/OrientationTest.gltf", max_mean_flip: 0.01, args: &[] },
    Case {
        name: "normal_tangent_mirror",
        file: "NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    // Generated tangents (the file has no TANGENT): compared with its screenshot-larger.png.
    Case {
        name: "normal_tangent",
        file: "NormalTangentTest/glTF/NormalTangentTest.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    Case { name: "multi_uv", file: "MultiUVTest/glTF/MultiUVTest.gltf", max_mean_flip: 0.01, args: &[] },
    Case { name: "box_textured_glb", file: "BoxTextured/glTF-Binary/BoxTextured.glb", max_mean_flip: 0.01, args: &[] },
    Case { name: "duck", file: "Duck/glTF/Duck.gltf", max_mean_flip: 0.01, args: &[] },
    // Material extensions: blessed with their render-fidelity scores (ClearCoatTest −11.35 dB
    // against Cycles, peers' median −11.30; SpecularTest −15.41 dB, every peer above −15.32)
    // after a side-by-side look at the Cycles images.
    Case { name: "clearcoat", file: "ClearCoatTest/glTF/ClearCoatTest.gltf", max_mean_flip: 0.01, args: &[] },
    Case { name: "specular", file: "SpecularTest/glTF-Binary/SpecularTest.glb", max_mean_flip: 0.01, args: &[] },
    // SheenCloth −16.23 dB against Cycles (−15.39 without sheen, −15.93 before its normal
    // map's KHR_texture_transform was applied; the peers reach −18.2 to −21.6, their framing
    // differs from the scenario's camera), re-blessed after a look at both.
    Case { name: "sheen_cloth", file: "SheenCloth/glTF/SheenCloth.gltf", max_mean_flip: 0.01, args: &[] },
    // IridescenceLamp −13.48 dB against Cycles (−13.22 with neither the film nor the glass's
    // transmission; peers' median −13.30); the shade's purple-to-green interior matches the
    // Sample Viewer's image.
    Case {
        name: "iridescence_lamp",
        file: "IridescenceLamp/glTF/IridescenceLamp.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    // TransmissionTest −15.45 dB against Cycles (−14.35 opaque; peers' median −15.34) and
    // AttenuationTest −20.45 dB (−12.22 opaque; peers' median −20.36), blessed after a look at
    // the Cycles images side by side.
    Case {
        name: "transmission",
        file: "TransmissionTest/glTF-Binary/TransmissionTest.glb",
        max_mean_flip: 0.01,
        args: &[],
    },
    Case { name: "attenuation", file: "AttenuationTest/glTF/AttenuationTest.gltf", max_mean_flip: 0.01, args: &[] },
    // AnisotropyStrengthTest −14.59 dB against Cycles (−18.50 isotropic; peers' median −16.83):
    // the extension's α_t = mix(α, 1, strength²) stretches even a mirror (roughness 0) at
    // strength 1, which the Cycles image (and every peer's) does not show — its roughness-0
    // column is the same at every strength. The punctual lobe is held to the f64 oracle
    // (tests/material_layers.rs); this golden keeps the environment-lit look.
    Case {
        name: "anisotropy",
        file: "AnisotropyStrengthTest/glTF/AnisotropyStrengthTest.gltf",
        max_mean_flip: 0.01,
        args: &[],
    },
    // Animated: poses at fixed times (node rotation; skinning; morph targets at their default
    // weights), each compared by eye with the model's Khronos screenshot before committing.
    Case {
        name: "animated_cube_t0.25",
        file: "AnimatedCube/glTF/AnimatedCube.gltf",
        max_mean_flip: 0.01,
        args: &["--time", "0.25", "--orbit", "30,60,6"],
    },
    Case {
        name: "fox_walk_t0.4",
        file: "Fox/glTF-Binary/Fox.glb",
        max_mean_flip: 0.01,
        args: &["--animation", "Walk", "--time", "0.4", "--orbit", "60,80,220"],
    },
    Case {
        name: "morph_primitives",
        file: "MorphPrimitivesTest/glTF-Binary/MorphPrimitivesTest.glb",
        max_mean_flip: 0.01,
        args: &["--orbit", "20,70,1.8"],
    },
];

fn render(model: &Path, out: &Path, args: &[&str]) {
    let result = common::glint_command("golden-cache-home")
        .arg("render")
        .arg(model)
        .args(args)
        .args(["-o", out.to_str().unwrap(), "--size", &format!("{SIZE}x{SIZE}"), "--background", "0.18,0.18,0.18"])
        .output()
        .expect("run glint");
    assert!(result.status.success(), "{}: {}", model.display(), String::from_utf8_lossy(&result.stderr));
}

#[test]
fn sample_models_match_goldens() {
    let assets = common::assets();
    if common::gpu().is_none() {
        return;
    }
    let bless = std::env::var("GLINT_BLESS").as_deref() == Ok("1");
    let goldens = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/goldens");
    let out = common::artefact_dir("golden");
    let mut failures = Vec::new();
    for case in CASES {
        let actual = out.join(format!("{}-actual.png", case.name));
        render(&assets.join("models").join(case.file), &actual, case.args);
        let golden = goldens.join(format!("{}.png", case.name));
        if bless {
            std::fs::copy(&actual, &golden).expect("write golden");
            println!("{}: blessed {}", case.name, golden.display());
            continue;
        }
        if !golden.exists() {
            failures.push(format!("{}: no golden at {} (GLINT_BLESS=1 writes it)", case.name, golden.display()));
            continue;
        }
        let (w, h, test) = common::rgb(&actual);
        let (gw, gh, reference) = common::rgb(&golden);
        assert_eq!((w, h), (gw, gh), "{}: size differs from the golden", case.name);
        let error = nv_flip::flip(
            nv_flip::FlipImageRgb8::with_data(gw, gh, &reference),
            nv_flip::FlipImageRgb8::with_data(w, h, &test),
            nv_flip::DEFAULT_PIXELS_PER_DEGREE,
        );
        let mean = nv_flip::FlipPool::from_image(&error).mean();
        println!("{}: mean FLIP {mean:.5} (limit {})", case.name, case.max_mean_flip);
        if mean > case.max_mean_flip {
            let diff = error.apply_color_lut(&nv_flip::magma_lut());
            let diff_path = out.join(format!("{}-diff.png", case.name));
            image::RgbImage::from_raw(w, h, diff.to_vec()).expect("diff image").save(&diff_path).expect("write diff");
            failures.push(format!(
                "{}: mean FLIP {mean:.4} > {} (see {})",
                case.name,
                case.max_mean_flip,
                diff_path.display()
            ));
        } else {
            let _ = std::fs::remove_file(&actual);
        }
    }
    assert!(failures.is_empty(), "golden mismatches:\n{}", failures.join("\n"));
}

#[test]
fn flip_detects_a_changed_image() {
    // The metric itself: identical images score 0, a visibly altered one does not.
    let (w, h) = (64, 64);
    let a: Vec<u8> = (0..w * h * 3).map(|i| (i % 251) as u8).collect();
    let mut b = a.clone();
    for v in b.iter_mut().take((w * h * 3 / 4) as usize) {
        *v = 255 - *v;
    }
    let score = |x: &[u8], y: &[u8]| {
        let e = nv_flip::flip(
            nv_flip::FlipImageRgb8::with_data(w, h, x),
            nv_flip::FlipImageRgb8::with_data(w, h, y),
            nv_flip::DEFAULT_PIXELS_PER_DEGREE,
        );
        nv_flip::FlipPool::from_image(&e).mean()
    };
    assert_eq!(score(&a, &a), 0.0);
    assert!(score(&a, &b) > 0.05, "{}", score(&a, &b));
}
