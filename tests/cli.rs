//! The `glint` command line as a user meets it: help, bad input, outputs, determinism.
//! GPU-using runs set GLINT_VALIDATION=1, under which any validation message fails the run.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn glint(args: &[&str]) -> Output {
    common::glint_command("cli-cache-home").args(args).output().expect("run the glint binary")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[track_caller]
fn assert_one_sentence_error(args: &[&str], expect_in_message: &str) {
    let out = glint(args);
    let err = stderr(&out);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(!err.contains("panicked") && !err.contains("backtrace"), "{args:?} panicked: {err}");
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{args:?}: expected one line on stderr, got:\n{err}");
    assert!(lines[0].starts_with("glint: "), "{args:?}: {err}");
    assert!(lines[0].contains(expect_in_message), "{args:?}: '{}' does not mention '{expect_in_message}'", lines[0]);
}

#[test]
fn bad_options_give_one_sentence_and_fail() {
    let dir = common::artefact_dir("cli-bad-input");
    let out = dir.join("never.png");
    let out = out.to_str().unwrap();
    assert_one_sentence_error(&["render", "-o", out, "--tonemap", "filmic"], "filmic");
    assert_one_sentence_error(&["render", "-o", out, "--size", "0x0"], "at least 1 pixel");
    assert_one_sentence_error(&["render", "-o", out, "--size", "wide"], "WIDTHxHEIGHT");
    assert_one_sentence_error(&["render", "-o", out, "--msaa", "3"], "1, 2, 4 or 8");
    assert_one_sentence_error(&["render", "-o", out, "--brdf", "phong"], "phong");
    assert_one_sentence_error(&["render", "-o", out, "--light", "dir:0,0,0:3"], "non-zero direction");
    assert_one_sentence_error(&["render", "-o", out, "--fov", "180"], "field of view");
    assert_one_sentence_error(&["render", "-o", out, "--shadow-size", "10"], "64..=8192");
    assert_one_sentence_error(&["render", "-o", out, "--ground-strength", "2"], "between 0 and 1");
    assert_one_sentence_error(&["render", "-o", out, "--light", "dir:0,-1,0:3:soft"], "noshadow");
    assert_one_sentence_error(&["render", "-o", out, "--ground", "--no-ground"], "--no-ground");
    assert_one_sentence_error(&["render", "-o", out, "--orbit", "0,90,1", "--eye", "0,0,3"], "--eye");
    assert_one_sentence_error(&["render", "-o", out, "--env", "no-such-sky.exr"], "no-such-sky.exr");
    assert_one_sentence_error(&["render", "-o", out, "--env", "picture.png"], ".hdr or .exr");
    assert_one_sentence_error(&["render", "-o", &dir.join("x.jpg").to_string_lossy()], ".png or .exr");
    assert_one_sentence_error(&["render", "-o", "/proc/glint-no-such-dir/out.png"], "/proc/glint-no-such-dir/out.png");
    assert_one_sentence_error(&["render", "-o", "/proc/out.png"], "cannot write '/proc/out.png'");
    assert_one_sentence_error(&["render", "missing.glb", "-o", out], "missing.glb");
    assert_one_sentence_error(&["render"], "--output");
    assert!(!Path::new(out).exists(), "a failed run left an output file");
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().flatten().collect();
    assert!(leftovers.is_empty(), "temporary files left behind: {leftovers:?}");
}

#[test]
fn failed_run_keeps_existing_output() {
    let dir = common::artefact_dir("cli-keep-output");
    let path = dir.join("precious.png");
    std::fs::write(&path, b"user data").unwrap();
    assert_one_sentence_error(&["render", "-o", path.to_str().unwrap(), "--env", "park.hdr"], "park.hdr");
    assert_eq!(std::fs::read(&path).unwrap(), b"user data");
}

#[test]
fn help_documents_every_option() {
    let top = glint(&["--help"]);
    assert!(top.status.success());
    let text = String::from_utf8_lossy(&top.stdout);
    for word in ["render", "bench", "GLINT_VALIDATION", "GLINT_DEVICE"] {
        assert!(text.contains(word), "glint --help lacks {word}");
    }
    let render = glint(&["render", "--help"]);
    assert!(render.status.success());
    let text = String::from_utf8_lossy(&render.stdout);
    for option in [
        "--size",
        "--env",
        "--orbit",
        "--eye",
        "--target",
        "--fov",
        "--exposure",
        "--tonemap",
        "--brdf",
        "--msaa",
        "--light",
        "--no-lights",
        "--no-shadows",
        "--shadow-size",
        "--ground",
        "--background",
        "--stats",
        "--output",
        "aces",
        "neutral",
        "agx",
        "linear",
        "khronos",
        "seed",
    ] {
        assert!(text.contains(option), "glint render --help lacks {option}");
    }
}

#[test]
fn demo_renders_are_bit_identical() {
    common::gpu();
    let dir = common::artefact_dir("cli-determinism");
    let (a, b) = (dir.join("a.png"), dir.join("b.png"));
    for path in [&a, &b] {
        let out = glint(&["render", "-o", path.to_str().unwrap()]);
        assert!(out.status.success(), "render failed: {}", stderr(&out));
    }
    let (img_a, img_b) = (image::open(&a).unwrap().to_rgba8(), image::open(&b).unwrap().to_rgba8());
    assert_eq!(img_a.dimensions(), (1280, 720), "the default size is 1280x720");
    assert!(img_a.as_raw() == img_b.as_raw(), "two renders of the demo differ");
    // Not a blank frame: the demo's grey background and lit spheres give many distinct colours.
    let distinct: std::collections::HashSet<_> = img_a.pixels().map(|p| p.0).collect();
    assert!(distinct.len() > 1000, "only {} distinct colours", distinct.len());
}

#[test]
fn exr_holds_linear_radiance_times_exposure() {
    common::gpu();
    let dir = common::artefact_dir("cli-exr");
    let path = dir.join("demo.exr");
    let out = glint(&[
        "render",
        "-o",
        path.to_str().unwrap(),
        "--size",
        "160x90",
        "--background",
        "0.25,0.5,1",
        "--exposure",
        "2",
        "--tonemap",
        "aces",
    ]);
    assert!(out.status.success(), "render failed: {}", stderr(&out));
    let image = exr::prelude::read_first_rgba_layer_from_file(
        &path,
        |resolution, _| vec![[0f32; 4]; resolution.width() * resolution.height()],
        |pixels, position, (r, g, b, a): (f32, f32, f32, f32)| pixels[position.y() * 160 + position.x()] = [r, g, b, a],
    )
    .expect("read the EXR back");
    let pixels = &image.layer_data.channel_data.pixels;
    // A background corner: exactly background × exposure, before any tone mapping.
    assert_eq!(pixels[0], [0.5, 1.0, 2.0, 1.0]);
    // The image centre is a sphere, lit, and not the background.
    let centre = pixels[45 * 160 + 80];
    assert!(centre[3] == 1.0 && centre != pixels[0], "centre pixel {centre:?}");
}

#[test]
fn transparent_background_gives_coverage_alpha() {
    common::gpu();
    let dir = common::artefact_dir("cli-alpha");
    let path = dir.join("alpha.png");
    let out = glint(&["render", "-o", path.to_str().unwrap(), "--size", "320x180", "--background", "transparent"]);
    assert!(out.status.success(), "render failed: {}", stderr(&out));
    let img = image::open(&path).unwrap().to_rgba8();
    assert_eq!(img.get_pixel(0, 0).0, [0, 0, 0, 0], "background is transparent black");
    assert_eq!(img.get_pixel(160, 90).0[3], 255, "a sphere covers the centre");
    let partial = img.pixels().filter(|p| p.0[3] > 0 && p.0[3] < 255).count();
    assert!(partial > 100, "4x MSAA gives partially covered silhouette pixels ({partial})");
}

#[test]
fn stats_prints_one_json_line() {
    common::gpu();
    let dir = common::artefact_dir("cli-stats");
    let path = dir.join("s.png");
    let out = glint(&["render", "-o", path.to_str().unwrap(), "--size", "160x90", "--frames", "3", "--stats"]);
    assert!(out.status.success(), "render failed: {}", stderr(&out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout.lines().next().expect("a stats line");
    let mut values = std::collections::HashMap::new();
    let keys = ["load_ms", "upload_ms", "first_frame_ms", "frame_ms", "frame_cpu_ms", "peak_rss_mb"];
    for key in keys.into_iter().chain(["pipelines_ms", "readback_ms", "write_ms"]) {
        let value = line
            .split(&format!("\"{key}\":"))
            .nth(1)
            .and_then(|rest| rest.split([',', '}']).next())
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or_else(|| panic!("{key} missing in {line}"));
        assert!(value >= 0.0 && value.is_finite(), "{key} = {value}");
        values.insert(key, value);
    }
    assert!(line.contains("\"frames\":3"), "{line}");
    // A render creates its pipelines, and the count reaches the report.
    assert!(values["pipelines_ms"] > 0.0, "{line}");
}

#[test]
fn no_vulkan_device_says_how_to_install_lavapipe() {
    let dir = common::artefact_dir("cli-no-device");
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["render", "-o", dir.join("x.png").to_str().unwrap()])
        .env("VK_ICD_FILENAMES", "/nonexistent/icd.json")
        .env("VK_DRIVER_FILES", "/nonexistent/icd.json")
        .env("XDG_RUNTIME_DIR", common::runtime_dir())
        .output()
        .expect("run glint");
    assert!(!out.status.success());
    let err = stderr(&out);
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("glint: ")).collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].contains("mesa-vulkan-drivers"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn info_describes_a_model_and_rejects_bad_files() {
    assert_one_sentence_error(&["info", "no-such-model.glb"], "no-such-model.glb");
    let dir = common::artefact_dir("cli-info");
    let broken = dir.join("broken.glb");
    std::fs::write(&broken, b"glTF\x02\x00\x00\x00\x05\x00\x00\x00").unwrap();
    assert_one_sentence_error(&["info", broken.to_str().unwrap()], "broken.glb");
    let model = common::assets().join("models/BoxTextured/glTF-Binary/BoxTextured.glb");
    let out = glint(&["info", model.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    for expected in ["triangles 12", "materials 1", "textures 1", "x256 RGBA8", "warnings 0"] {
        assert!(text.contains(expected), "glint info lacks '{expected}':\n{text}");
    }
}

#[test]
fn info_counts_and_lists_material_extensions() {
    let model = common::assets().join("models/ClearCoatTest/glTF/ClearCoatTest.gltf");
    let out = glint(&["info", model.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    for expected in [
        "KHR_materials_clearcoat (supported)",
        "KHR_materials_clearcoat: 6 of 19 materials",
        "'Partial_Coated': clearcoat 1.000 × coat texture, roughness 0.030",
        "'CoatNorm_Coated': clearcoat 1.000, roughness 0.030, normal map (scale 1)",
    ] {
        assert!(text.contains(expected), "glint info lacks '{expected}':\n{text}");
    }
}

#[test]
fn bake_writes_readable_ktx2_files() {
    assert_one_sentence_error(&["bake", "no-such-panorama.hdr"], "no-such-panorama.hdr");
    common::gpu();
    let dir = common::artefact_dir("cli-bake");
    let out = glint(&["bake", "sky", "-o", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = String::from_utf8_lossy(&out.stdout);
    for stage in ["cube", "irradiance", "prefilter", "BRDF LUTs", "bake total"] {
        assert!(table.contains(stage), "no '{stage}' timing in:\n{table}");
    }
    for (name, faces, levels) in
        [("irradiance", 6, 1), ("prefiltered", 6, 9), ("lut-khronos", 1, 1), ("lut-seed", 1, 1)]
    {
        let bytes = std::fs::read(dir.join(format!("{name}.ktx2"))).expect("written");
        let ktx = glint::scene::ktx2::Ktx2Image::decode(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((ktx.faces, ktx.levels.len()), (faces, levels), "{name}");
        assert!(ktx.metadata("glint.checksum").is_some(), "{name} has no checksum");
    }
}

#[test]
fn negative_coordinates_as_separate_arguments_render_like_the_equals_form() {
    common::gpu();
    let dir = common::artefact_dir("cli-negative");
    let (spaced, joined) = (dir.join("spaced.png"), dir.join("joined.png"));
    let common_args = ["--size", "96x64", "--env", "none", "--msaa", "1"];
    let spaced_args = [
        "--eye",
        "-1.2,3,4",
        "--target",
        "-0.1,-0.2,0",
        "--light",
        "dir:-1,-1,-1:3",
        "--env-rotation",
        "-45",
        "--exposure",
        "1.5",
    ];
    let joined_args =
        ["--eye=-1.2,3,4", "--target=-0.1,-0.2,0", "--light=dir:-1,-1,-1:3", "--env-rotation=-45", "--exposure=1.5"];
    for (path, args) in [(&spaced, &spaced_args[..]), (&joined, &joined_args[..])] {
        let mut all = vec!["render", "-o", path.to_str().unwrap()];
        all.extend_from_slice(&common_args);
        all.extend_from_slice(args);
        let out = glint(&all);
        assert!(out.status.success(), "{all:?}: {}", stderr(&out));
    }
    let (a, b) = (common::rgb(&spaced), common::rgb(&joined));
    assert_eq!(a, b, "the two spellings give different images");
    // And the camera really moved: the default framing differs.
    let default_view = dir.join("default.png");
    let mut all = vec!["render", "-o", default_view.to_str().unwrap()];
    all.extend_from_slice(&common_args);
    assert!(glint(&all).status.success());
    assert_ne!(common::rgb(&default_view).2, a.2, "--eye had no effect");
}
