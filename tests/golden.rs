//! Golden images: shared sample models at 256×256 as `glint render` draws them (its camera,
//! lights and defaults, a grey background), rendered and compared through `glint::testing`
//! (NVIDIA FLIP, mean error over the image, per-test threshold) against tests/goldens/. Every
//! golden was checked by eye against the model's Khronos screenshot (its pass/fail markers read
//! "pass") before it was committed. On failure, `-actual` and `-diff` PNGs go to
//! target/tmp/golden/. A missing golden fails, unless GLINT_BLESS=1, which (re)writes the goldens.

mod common;

use std::path::Path;
use std::sync::Arc;

use glam::Vec3;
use glint::scene::environment::EnvironmentImage;
use glint::testing::{render_matches, Verdict};
use glint::{Camera, Environment, FrameSettings, FrameView, Renderer};

const SIZE: u32 = 256;

struct Case {
    name: &'static str,
    /// Relative to `assets/models`.
    file: &'static str,
    /// Largest accepted mean FLIP error.
    max_mean_flip: f64,
    /// `--orbit θ,φ,r` (about the bounds' centre) instead of the automatic camera.
    orbit: Option<(f32, f32, f32)>,
    /// `--animation NAME --time T` (the first animation without a name).
    pose: Option<(Option<&'static str>, f32)>,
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
        orbit: None,
        pose: None,
    },
    Case {
        name: "texture_transform",
        file: "TextureTransformTest/glTF/TextureTransformTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "texture_coordinate",
        file: "TextureCoordinateTest/glTF/TextureCoordinateTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "alpha_blend_mode",
        file: "AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "vertex_color",
        file: "VertexColorTest/glTF/VertexColorTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "orientation",
        file: "OrientationTest/glTF/OrientationTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "normal_tangent_mirror",
        file: "NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    // Generated tangents (the file has no TANGENT): compared with its screenshot-larger.png.
    Case {
        name: "normal_tangent",
        file: "NormalTangentTest/glTF/NormalTangentTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case { name: "multi_uv", file: "MultiUVTest/glTF/MultiUVTest.gltf", max_mean_flip: 0.01, orbit: None, pose: None },
    Case {
        name: "box_textured_glb",
        file: "BoxTextured/glTF-Binary/BoxTextured.glb",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case { name: "duck", file: "Duck/glTF/Duck.gltf", max_mean_flip: 0.01, orbit: None, pose: None },
    // Material extensions: blessed with their render-fidelity scores (ClearCoatTest −11.35 dB
    // against Cycles, peers' median −11.30; SpecularTest −15.41 dB, every peer above −15.32)
    // after a side-by-side look at the Cycles images.
    Case {
        name: "clearcoat",
        file: "ClearCoatTest/glTF/ClearCoatTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "specular",
        file: "SpecularTest/glTF-Binary/SpecularTest.glb",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    // SheenCloth −16.23 dB against Cycles (−15.39 without sheen, −15.93 before its normal
    // map's KHR_texture_transform was applied; the peers reach −18.2 to −21.6, their framing
    // differs from the scenario's camera), re-blessed after a look at both.
    Case { name: "sheen_cloth", file: "SheenCloth/glTF/SheenCloth.gltf", max_mean_flip: 0.01, orbit: None, pose: None },
    // IridescenceLamp −13.48 dB against Cycles (−13.22 with neither the film nor the glass's
    // transmission; peers' median −13.30); the shade's purple-to-green interior matches the
    // Sample Viewer's image.
    Case {
        name: "iridescence_lamp",
        file: "IridescenceLamp/glTF/IridescenceLamp.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    // TransmissionTest −15.45 dB against Cycles (−14.35 opaque; peers' median −15.34) and
    // AttenuationTest −20.45 dB (−12.22 opaque; peers' median −20.36), blessed after a look at
    // the Cycles images side by side.
    Case {
        name: "transmission",
        file: "TransmissionTest/glTF-Binary/TransmissionTest.glb",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    Case {
        name: "attenuation",
        file: "AttenuationTest/glTF/AttenuationTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    // AnisotropyStrengthTest −14.59 dB against Cycles (−18.50 isotropic; peers' median −16.83):
    // the extension's α_t = mix(α, 1, strength²) stretches even a mirror (roughness 0) at
    // strength 1, which the Cycles image (and every peer's) does not show — its roughness-0
    // column is the same at every strength. The punctual lobe is held to the f64 oracle
    // (tests/material_layers.rs); this golden keeps the environment-lit look.
    Case {
        name: "anisotropy",
        file: "AnisotropyStrengthTest/glTF/AnisotropyStrengthTest.gltf",
        max_mean_flip: 0.01,
        orbit: None,
        pose: None,
    },
    // Animated: poses at fixed times (node rotation; skinning; morph targets at their default
    // weights), each compared by eye with the model's Khronos screenshot before committing.
    Case {
        name: "animated_cube_t0.25",
        file: "AnimatedCube/glTF/AnimatedCube.gltf",
        max_mean_flip: 0.01,
        orbit: Some((30.0, 60.0, 6.0)),
        pose: Some((None, 0.25)),
    },
    Case {
        name: "fox_walk_t0.4",
        file: "Fox/glTF-Binary/Fox.glb",
        max_mean_flip: 0.01,
        orbit: Some((60.0, 80.0, 220.0)),
        pose: Some((Some("Walk"), 0.4)),
    },
    Case {
        name: "morph_primitives",
        file: "MorphPrimitivesTest/glTF-Binary/MorphPrimitivesTest.glb",
        max_mean_flip: 0.01,
        orbit: Some((20.0, 70.0, 1.8)),
        pose: None,
    },
];

/// Draws `case` as `glint render MODEL --size 256x256 --background 0.18,0.18,0.18` (with its
/// orbit and pose) draws it, and compares it with its golden.
fn check(renderer: &mut Renderer, case: &Case, golden: &Path) -> Verdict {
    let path = common::assets().join("models").join(case.file);
    let import = glint::scene::gltf::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let scene = &import.scene;
    let bounds = scene.bounds();
    let fov = 45f32.to_radians();
    // The command line's camera: --orbit about the bounds' centre, else the file's first camera,
    // else a front view (from 45° above for flat models).
    let camera = match (case.orbit, scene.cameras.first()) {
        (Some((theta, phi, radius)), _) => Camera::orbit(bounds.center(), theta, phi, radius, fov),
        (None, Some(camera)) => *camera,
        (None, None) => {
            let size = bounds.size();
            let phi = if size.y < 0.05 * size.x.max(size.z) { 45.0 } else { 90.0 };
            Camera::framing(&bounds, 0.0, phi, fov, 1.0)
        }
    };
    let mut gpu = renderer.upload(scene).expect("upload");
    if let Some((name, time)) = case.pose {
        let index = name.map_or(0, |n| scene.animations.iter().position(|a| a.name == n).expect("the animation"));
        gpu.pose(Some((index, time)));
    }
    let settings = FrameSettings { background: Some(Vec3::splat(0.18)), ..Default::default() };
    let view = FrameView { camera: &camera, lights: &scene.lights, settings: &settings };
    render_matches(renderer, &gpu, &view, (SIZE, SIZE), golden, case.max_mean_flip)
        .unwrap_or_else(|e| panic!("{}: {e}", case.name))
}

#[test]
fn sample_models_match_goldens() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    // The environment `glint render` lights with by default, through the same bake cache.
    let cache = common::artefact_dir("golden-cache-home").join("glint");
    let (environment, _) =
        Environment::load_or_bake(&device, &EnvironmentImage::studio(1024), Some(&cache)).expect("bake");
    renderer.set_environment(Some(Arc::new(environment)));
    // Renders and heat maps of failures go under target/.
    std::env::set_var("GLINT_TEST_ARTEFACTS", common::artefact_dir("golden"));
    let goldens = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/goldens");
    let mut failures = Vec::new();
    for case in CASES {
        let golden = goldens.join(format!("{}.png", case.name));
        match check(&mut renderer, case, &golden) {
            Verdict::Matches(flip) => println!("{}: mean FLIP {flip:.5} (limit {})", case.name, case.max_mean_flip),
            Verdict::Blessed => println!("{}: blessed {}", case.name, golden.display()),
            Verdict::Differs { comparison, heatmap, .. } => failures.push(format!(
                "{}: mean FLIP {:.4} > {} (see {})",
                case.name,
                comparison.flip,
                case.max_mean_flip,
                heatmap.display()
            )),
        }
    }
    assert!(failures.is_empty(), "golden mismatches:\n{}", failures.join("\n"));
    common::assert_validation_clean(&device);
}

#[test]
fn assert_render_matches_passes_a_match_and_panics_over_the_threshold() {
    // Blessing would write this test's box over the duck's golden.
    if std::env::var("GLINT_BLESS").as_deref() == Ok("1") {
        return;
    }
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let box_case = CASES.iter().find(|c| c.name == "box_textured_glb").expect("case");
    let import = glint::scene::gltf::load(&common::assets().join("models").join(box_case.file)).expect("load");
    let gpu = renderer.upload(&import.scene).expect("upload");
    let camera = Camera::framing(&import.scene.bounds(), 30.0, 70.0, 45f32.to_radians(), 1.0);
    let settings = FrameSettings { background: Some(Vec3::splat(0.18)), ..Default::default() };
    let view = FrameView { camera: &camera, lights: &import.scene.lights, settings: &settings };
    // A golden of this very view (read back here), then the view against it and against another
    // model's golden.
    let own = common::artefact_dir("golden-helper").join("own.png");
    let target = glint::OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    renderer.render(&gpu, &camera, &import.scene.lights, &settings, &target.target()).expect("render");
    renderer.finish().expect("finish");
    let rgba = target.read_back(&device).expect("read back");
    image::save_buffer(&own, &rgba, SIZE, SIZE, image::ExtendedColorType::Rgba8).expect("save");
    glint::testing::assert_render_matches(&mut renderer, &gpu, &view, (SIZE, SIZE), &own, 0.0);
    let duck = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/goldens/duck.png");
    let mismatch = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        glint::testing::assert_render_matches(&mut renderer, &gpu, &view, (SIZE, SIZE), &duck, 0.01)
    }));
    let message = mismatch.expect_err("a box against a duck passed");
    let text = message.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(text.contains("mean FLIP") && text.contains("duck-diff.png"), "{text}");
    common::assert_validation_clean(&device);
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
