//! KHR_materials_variants on a generated file (a quad whose primitive maps variant "green"
//! and "blue" to other materials, unlit so each colour is exact): import, `glint render
//! --variant` and `glint info`, the bad-name error, and the live switch
//! (`GpuScene::set_instance_material`) against an upload of the scene with the variant chosen.

mod common;

use std::path::Path;

use glint::{Camera, FrameSettings, OffscreenTarget, Renderer};

fn variants_gltf() -> Vec<u8> {
    use base64::Engine as _;
    let mut bin = Vec::new();
    for p in [[-1.0f32, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]] {
        bin.extend(p.iter().flat_map(|c| c.to_le_bytes()));
    }
    bin.extend([0u16, 1, 2, 0, 2, 3].iter().flat_map(|i| i.to_le_bytes()));
    let uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bin));
    let unlit = |name: &str, rgb: &str| {
        format!(
            r#"{{"name": "{name}", "pbrMetallicRoughness": {{"baseColorFactor": [{rgb}, 1]}}, "extensions": {{"KHR_materials_unlit": {{}}}}}}"#
        )
    };
    format!(
        r#"{{
  "asset": {{"version": "2.0"}},
  "extensionsUsed": ["KHR_materials_variants", "KHR_materials_unlit"],
  "extensions": {{"KHR_materials_variants": {{"variants": [{{"name": "green"}}, {{"name": "blue"}}]}}}},
  "buffers": [{{"byteLength": {len}, "uri": "{uri}"}}],
  "bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": 48}}, {{"buffer": 0, "byteOffset": 48, "byteLength": 12}}],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]}},
    {{"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}}
  ],
  "materials": [{red}, {green}, {blue}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1, "material": 0,
    "extensions": {{"KHR_materials_variants": {{"mappings": [
      {{"material": 1, "variants": [0]}}, {{"material": 2, "variants": [1]}}, {{"material": 9, "variants": [7]}}]}}}}}}]}}],
  "nodes": [{{"mesh": 0}}],
  "scenes": [{{"nodes": [0]}}],
  "scene": 0
}}"#,
        len = bin.len(),
        red = unlit("red", "0.8, 0.05, 0.05"),
        green = unlit("green", "0.05, 0.8, 0.05"),
        blue = unlit("blue", "0.05, 0.05, 0.8"),
    )
    .into_bytes()
}

#[test]
fn variants_import_and_select_materials() {
    let import = glint::scene::gltf::load_slice(&variants_gltf(), None, Path::new("variants.gltf")).expect("load");
    let mut scene = import.scene;
    assert_eq!(scene.variants.names, ["green", "blue"]);
    assert_eq!(scene.variants.find("blue"), Some(1));
    assert_eq!(scene.variants.find("1"), Some(1));
    assert_eq!(scene.variants.find("purple"), None);
    assert!(import.report.warnings.iter().any(|w| w.contains("variant Some(7)")), "{:?}", import.report.warnings);
    assert_eq!(scene.instances[0].material, 0);
    scene.select_variant(Some(1));
    assert_eq!(scene.instances[0].material, 2);
    scene.select_variant(None);
    assert_eq!(scene.instances[0].material, 0);
}

/// The mean RGB of the covered pixels of a `glint render` of the file with `args`.
fn render_mean(file: &Path, args: &[&str]) -> [f64; 3] {
    let out = common::artefact_dir("variants").join(format!("render{}.png", args.join("_")));
    let result = common::glint_command("variants-cache")
        .arg("render")
        .arg(file)
        .args(args)
        .args(["--size", "64x64", "--env", "none", "--tonemap", "linear", "-o", out.to_str().unwrap()])
        .output()
        .expect("run glint");
    assert!(result.status.success(), "{}", String::from_utf8_lossy(&result.stderr));
    let image = image::open(&out).expect("read render").to_rgba8();
    let covered: Vec<_> = image.pixels().filter(|p| p[3] == 255).collect();
    assert!(covered.len() > 1000, "the quad covers {} pixels", covered.len());
    let mean = |c: usize| covered.iter().map(|p| p[c] as f64).sum::<f64>() / covered.len() as f64;
    [mean(0), mean(1), mean(2)]
}

#[test]
fn render_and_info_take_a_variant() {
    common::gpu();
    let file = common::artefact_dir("variants").join("variants.gltf");
    std::fs::write(&file, variants_gltf()).unwrap();
    let dominant = |rgb: [f64; 3]| (0..3).max_by(|&a, &b| rgb[a].total_cmp(&rgb[b])).unwrap();
    assert_eq!(dominant(render_mean(&file, &[])), 0, "no variant: red");
    assert_eq!(dominant(render_mean(&file, &["--variant", "green"])), 1);
    assert_eq!(dominant(render_mean(&file, &["--variant", "1"])), 2);
    let never = common::artefact_dir("variants").join("never.png");
    let bad = common::glint_command("variants-cache")
        .args(["render", file.to_str().unwrap(), "--variant", "purple", "-o", never.to_str().unwrap()])
        .output()
        .expect("run glint");
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        !bad.status.success()
            && err.contains("'green', 'blue'")
            && err.lines().filter(|l| l.starts_with("glint: ")).count() == 1,
        "{err}"
    );
    assert!(!never.exists(), "a refused render writes nothing");
    let info = common::glint_command("variants-cache").args(["info", file.to_str().unwrap()]).output().expect("info");
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(text.contains("material variants 2") && text.contains("[1] blue"), "{text}");
}

#[test]
fn switching_a_variant_live_equals_uploading_it() {
    let device = common::gpu();
    let scene = glint::scene::gltf::load_slice(&variants_gltf(), None, Path::new("variants.gltf")).expect("load").scene;
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 64, 64).expect("target");
    let camera = Camera::framing(&scene.bounds(), 0.0, 90.0, 45f32.to_radians(), 1.0);
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    let mut live = renderer.upload(&scene).expect("upload");
    let materials = live.material_handles();
    for handle in live.instance_handles() {
        let mesh = live.instance_mesh(handle).expect("live instance").index();
        let material = scene.variants.material(mesh, Some(1)).expect("mapped");
        live.set_instance_material(handle, materials[material]).expect("switch");
    }
    renderer.render(&live, &camera, &[], &settings, &target.target()).expect("render");
    let switched = target.read_back(&device).expect("read back");
    let mut chosen = scene.clone();
    chosen.select_variant(Some(1));
    let uploaded = renderer.upload(&chosen).expect("upload");
    renderer.render(&uploaded, &camera, &[], &settings, &target.target()).expect("render");
    assert!(switched == target.read_back(&device).expect("read back"), "live switch differs from the upload");
    common::assert_validation_clean(&device);
}
