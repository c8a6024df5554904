//! glTF import on the shared sample models and on mechanically broken copies of them:
//! every model imports and renders with zero validation messages; a corpus of mutated files
//! never panics or hangs; tiny hand-built files decode to known values.

mod common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use glam::Vec3;
use glint::scene::gltf::{load, load_slice};
use glint::{FrameSettings, OffscreenTarget, Renderer, Tonemap};

fn model_files(assets: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![assets.join("models")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap().flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if matches!(path.extension().and_then(|e| e.to_str()), Some("gltf" | "glb")) {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

#[test]
fn every_sample_model_renders_validation_clean() {
    let assets = common::assets();
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 96, 96).expect("target");
    let files = model_files(&assets);
    assert!(files.len() >= 20, "expected the shared sample models, found {}", files.len());
    for file in &files {
        let import = load(file).unwrap_or_else(|e| panic!("{e}"));
        let scene = &import.scene;
        let gpu_scene = renderer.upload(scene).expect("upload");
        let bounds = scene.bounds();
        assert!(!bounds.is_empty(), "{}: empty bounds", file.display());
        // Elevated three-quarter view: flat models (MorphPrimitivesTest's plane) are not edge-on.
        let camera = glint::Camera::framing(&bounds, 30.0, 60.0, 45f32.to_radians(), 1.0);
        let lights = [glint::Light::directional(Vec3::new(-0.3, -0.5, -1.0), Vec3::ONE, 3.0)];
        let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
        renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()).expect("render");
        let hdr = renderer.read_back_hdr().expect("read back");
        let covered = hdr.iter().filter(|p| p[3] > 0.0).count();
        assert!(covered > 96 * 96 / 50, "{}: the model covers only {covered} pixels", file.display());
        assert!(hdr.iter().all(|p| p.iter().all(|c| c.is_finite())), "{}: non-finite radiance", file.display());
        common::assert_validation_clean(&device);
    }
}

/// Deterministic mutations: byte flips, truncations, and JSON edits (fields deleted/retyped).
fn mutate(original: &[u8], i: usize, rng: &mut common::Rng) -> Vec<u8> {
    let mut bytes = original.to_vec();
    match i % 4 {
        0 => {
            for _ in 0..1 + i % 8 {
                let at = (rng.next_f64() * bytes.len() as f64) as usize % bytes.len();
                bytes[at] ^= 1 << (i % 8);
            }
        }
        1 => bytes.truncate((rng.next_f64() * bytes.len() as f64) as usize),
        _ => {
            // JSON edits on the text part (the whole .gltf or a .glb's JSON chunk).
            let text = String::from_utf8_lossy(&bytes).into_owned();
            let keys = [
                "\"bufferView\"",
                "\"count\"",
                "\"byteOffset\"",
                "\"indices\"",
                "\"POSITION\"",
                "\"source\"",
                "\"nodes\"",
                "\"mesh\"",
                "\"byteLength\"",
                "\"componentType\"",
            ];
            let key = keys[(rng.next_f64() * keys.len() as f64) as usize % keys.len()];
            if let Some(at) = text.find(key) {
                let replacement = if i % 4 == 2 { "\"deleted_field\"" } else { key };
                let mut edited = text.clone();
                edited.replace_range(at..at + key.len(), replacement);
                if i % 4 == 3 {
                    // Retype the value after the key: a number becomes a string, a string a number.
                    let after = at + key.len();
                    if let Some(colon) = edited[after..].find(':') {
                        let v = after + colon + 1;
                        edited.insert_str(v, "\"x\",\"_\":");
                    }
                }
                if bytes.starts_with(b"glTF") {
                    // Keep binary files binary: only replace when the length is unchanged.
                    if edited.len() == text.len() {
                        bytes = edited.into_bytes();
                    } else {
                        bytes.truncate(bytes.len() / 2);
                    }
                } else {
                    bytes = edited.into_bytes();
                }
            }
        }
    }
    bytes
}

#[test]
fn mutated_corpus_never_panics_or_hangs() {
    let assets = common::assets();
    let files: Vec<PathBuf> =
        model_files(&assets).into_iter().filter(|f| std::fs::metadata(f).is_ok_and(|m| m.len() < 600_000)).collect();
    assert!(!files.is_empty());
    let mut rng = common::Rng::new(12345);
    let (mut ok, mut errors, mut slowest) = (0, 0, Duration::ZERO);
    let total = 1200;
    for i in 0..total {
        let file = &files[i % files.len()];
        let original = std::fs::read(file).unwrap();
        let bytes = mutate(&original, i, &mut rng);
        let start = Instant::now();
        let result = std::panic::catch_unwind(|| load_slice(&bytes, file.parent(), file));
        let elapsed = start.elapsed();
        slowest = slowest.max(elapsed);
        match result {
            Ok(Ok(_)) => ok += 1,
            Ok(Err(e)) => {
                let message = e.to_string();
                assert!(message.contains(&*file.to_string_lossy()), "error does not name the file: {message}");
                assert!(!message.contains('\n'), "multi-line error: {message}");
                errors += 1;
            }
            Err(_) => panic!("mutation {i} of {} panicked", file.display()),
        }
        assert!(elapsed < Duration::from_secs(10), "mutation {i} of {} took {elapsed:?}", file.display());
    }
    println!("{total} mutated files: {ok} imported, {errors} rejected with an error, slowest {slowest:?}");
    assert_eq!(ok + errors, total);
    assert!(errors > total / 4, "the mutations should break many files ({errors} errors)");
}

/// A one-triangle glTF with a sparse POSITION accessor, u8 normalized texcoords and a node
/// hierarchy with translation × rotation × scale, all in a data: URI.
fn tiny_gltf() -> Vec<u8> {
    use base64::Engine as _;
    let mut bin = Vec::new();
    for v in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        for c in v {
            bin.extend_from_slice(&c.to_le_bytes());
        }
    }
    // texcoords: u8 normalized (KHR_mesh_quantization style), 3 × 2 bytes + 2 padding
    bin.extend_from_slice(&[0, 0, 255, 0, 0, 255, 0, 0]);
    // sparse: index 2 (u8) gets (0, 2, 0)
    bin.extend_from_slice(&[2, 0, 0, 0]);
    for c in [0.0f32, 2.0, 0.0] {
        bin.extend_from_slice(&c.to_le_bytes());
    }
    let uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bin));
    format!(
        r#"{{
  "asset": {{"version": "2.0"}},
  "extensionsUsed": ["KHR_mesh_quantization"],
  "extensionsRequired": ["KHR_mesh_quantization"],
  "buffers": [{{"byteLength": {len}, "uri": "{uri}"}}],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": 36}},
    {{"buffer": 0, "byteOffset": 36, "byteLength": 8}},
    {{"buffer": 0, "byteOffset": 44, "byteLength": 4}},
    {{"buffer": 0, "byteOffset": 48, "byteLength": 12}}
  ],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0],
      "sparse": {{"count": 1, "indices": {{"bufferView": 2, "componentType": 5121}}, "values": {{"bufferView": 3}}}}}},
    {{"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC2", "byteStride": 2}}
  ],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "TEXCOORD_0": 1}}}}]}}],
  "nodes": [
    {{"children": [1], "translation": [10, 0, 0]}},
    {{"mesh": 0, "rotation": [0, 0, 0.7071068, 0.7071068], "scale": [2, 2, 2]}}
  ],
  "scenes": [{{"nodes": [0]}}],
  "scene": 0
}}"#,
        len = bin.len()
    )
    .into_bytes()
}

#[test]
fn tiny_file_decodes_sparse_quantized_and_composes_transforms() {
    let import = load_slice(&tiny_gltf(), None, Path::new("tiny.gltf")).unwrap_or_else(|e| panic!("{e}"));
    let scene = &import.scene;
    let mesh = &scene.meshes[0];
    // Sparse substitution replaced vertex 2.
    assert_eq!(mesh.positions[2], Vec3::new(0.0, 2.0, 0.0));
    // u8 normalized: 255 → 1.0.
    assert_eq!(mesh.uv0[1], glam::Vec2::new(1.0, 0.0));
    // Missing normals → flat normals (+Z for this counter-clockwise triangle).
    assert!(mesh.normals.iter().all(|n| (*n - Vec3::Z).length() < 1e-6));
    // World = parent.translate(10,0,0) × child.(rotate 90° about Z · scale 2): vertex (1,0,0)
    // → scale (2,0,0) → rotate (0,2,0) → translate (10,2,0).
    let world = scene.instances[0].transform;
    let p = world.transform_point3(mesh.positions[1]);
    assert!((p - Vec3::new(10.0, 2.0, 0.0)).length() < 1e-5, "{p:?}");
    assert_eq!(import.report.extensions_required, vec!["KHR_mesh_quantization".to_string()]);
}

#[test]
fn unsupported_required_extension_is_named() {
    let text = String::from_utf8(tiny_gltf()).unwrap().replace(
        r#""extensionsRequired": ["KHR_mesh_quantization"]"#,
        r#""extensionsRequired": ["KHR_draco_mesh_compression"]"#,
    );
    let err = load_slice(text.as_bytes(), None, Path::new("draco.gltf")).err().expect("must fail").to_string();
    assert!(err.contains("KHR_draco_mesh_compression") && err.contains("draco.gltf"), "{err}");
}

#[test]
fn lights_keep_khr_units() {
    let text = String::from_utf8(tiny_gltf()).unwrap().replace(
        r#""nodes": ["#,
        r#""extensions": {"KHR_lights_punctual": {"lights": [{"type": "spot", "intensity": 42, "color": [1, 0.5, 0.25], "range": 7, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}}]}},
  "nodes": ["#,
    )
    .replace(r#"{"children": [1], "translation": [10, 0, 0]}"#, r#"{"children": [1], "translation": [10, 0, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}}"#);
    let import = load_slice(text.as_bytes(), None, Path::new("light.gltf")).unwrap_or_else(|e| panic!("{e}"));
    let light = import.scene.lights[0];
    assert_eq!(light.intensity, 42.0, "candela are kept as given");
    assert_eq!(light.range, Some(7.0));
    assert_eq!(light.position, Vec3::new(10.0, 0.0, 0.0));
    assert!((light.direction - Vec3::NEG_Z).length() < 1e-6, "spots point down the node's −Z");
    assert_eq!(light.kind, glint::scene::LightKind::Spot { inner_cone: 0.2, outer_cone: 0.5 });
}

#[test]
fn mirrored_node_stays_visible() {
    // A single-sided triangle facing the camera, under a node with scale (−1, 1, 1): the
    // negative determinant reverses the winding (glTF 2.0 §3.7.4), so it must still be drawn.
    let device = common::gpu();
    let text = String::from_utf8(tiny_gltf()).unwrap().replace(
        r#"{"mesh": 0, "rotation": [0, 0, 0.7071068, 0.7071068], "scale": [2, 2, 2]}"#,
        r#"{"mesh": 0, "scale": [-1, 1, 1]}"#,
    );
    let import = load_slice(text.as_bytes(), None, Path::new("mirrored.gltf")).unwrap_or_else(|e| panic!("{e}"));
    assert!(import.scene.instances[0].transform.determinant() < 0.0);
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 64, 64).expect("target");
    let gpu_scene = renderer.upload(&import.scene).expect("upload");
    let bounds = import.scene.bounds();
    let camera = glint::Camera::framing(&bounds, 0.0, 90.0, 45f32.to_radians(), 1.0);
    let lights = [glint::Light::directional(Vec3::NEG_Z, Vec3::ONE, 3.0)];
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
    renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()).expect("render");
    let covered = renderer.read_back_hdr().expect("read back").iter().filter(|p| p[3] > 0.0).count();
    assert!(covered > 200, "the mirrored triangle was culled ({covered} pixels)");
    common::assert_validation_clean(&device);
}

#[test]
fn specular_glossiness_textures_convert_per_texel() {
    use base64::Engine as _;
    // 2×1 textures: texel 0 a dielectric (specular 0.04), texel 1 gold metal (black diffuse).
    let png = |pixels: [[u8; 4]; 2]| {
        let image = image::RgbaImage::from_raw(2, 1, pixels.concat()).unwrap();
        let mut bytes = std::io::Cursor::new(Vec::new());
        image.write_to(&mut bytes, image::ImageFormat::Png).unwrap();
        format!("data:image/png;base64,{}", base64::engine::general_purpose::STANDARD.encode(bytes.into_inner()))
    };
    let srgb =
        |c: f32| ((if c <= 0.0031308 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }) * 255.0).round() as u8;
    let diffuse = png([[srgb(0.5), srgb(0.2), srgb(0.1), 255], [0, 0, 0, 255]]);
    let spec_gloss = png([[srgb(0.04), srgb(0.04), srgb(0.04), 191], [srgb(1.0), srgb(0.71), srgb(0.29), 255]]);
    let text = String::from_utf8(tiny_gltf())
        .unwrap()
        .replace(
            r#""meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}],"#,
            &format!(
                r#""meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "TEXCOORD_0": 1}}, "material": 0}}]}}],
  "images": [{{"uri": "{diffuse}"}}, {{"uri": "{spec_gloss}"}}],
  "textures": [{{"source": 0}}, {{"source": 1}}],
  "materials": [{{"extensions": {{"KHR_materials_pbrSpecularGlossiness": {{
      "diffuseTexture": {{"index": 0}}, "specularGlossinessTexture": {{"index": 1}} }}}}}}],"#
            ),
        )
        .replace(
            r#""extensionsUsed": ["KHR_mesh_quantization"]"#,
            r#""extensionsUsed": ["KHR_mesh_quantization", "KHR_materials_pbrSpecularGlossiness"]"#,
        );
    let import = load_slice(text.as_bytes(), None, Path::new("specgloss.gltf")).unwrap_or_else(|e| panic!("{e}"));
    let scene = &import.scene;
    let m = &scene.materials[0];
    let texel = |slot: Option<glint::scene::TextureRef>, i: usize| {
        let image = &scene.images[scene.textures[slot.expect("converted texture").texture].image];
        match &image.data {
            glint::scene::ImageData::Rgba8(d) => [d[4 * i], d[4 * i + 1], d[4 * i + 2], d[4 * i + 3]],
            _ => panic!("8-bit"),
        }
    };
    let (mr0, mr1) = (texel(m.metallic_roughness_texture, 0), texel(m.metallic_roughness_texture, 1));
    assert_eq!(mr0[2], 0, "dielectric texel: metallic 0");
    assert!(mr1[2] >= 250, "gold texel: metallic ≈ 1 ({})", mr1[2]);
    // Roughness = 1 − glossiness: alpha 191/255 → 0.25.
    assert!((mr0[1] as i32 - 64).abs() <= 1, "roughness {}", mr0[1]);
    let (b0, b1) = (texel(m.base_color_texture, 0), texel(m.base_color_texture, 1));
    assert!((b0[0] as i32 - srgb(0.5) as i32).abs() <= 2 && (b0[2] as i32 - srgb(0.1) as i32).abs() <= 2, "{b0:?}");
    assert!((b1[0] as i32 - 255).abs() <= 3 && (b1[1] as i32 - srgb(0.71) as i32).abs() <= 6, "{b1:?}");
    assert_eq!((m.metallic, m.roughness), (1.0, 1.0), "factors are folded into the textures");
}

/// An outside reference for generated tangents: NormalTangentMirrorTest ships tangents written
/// by its authoring tool, mirrored UV islands included. Glint's MikkTSpace tangents for the same
/// geometry (TANGENT dropped) must agree in direction and handedness.
#[test]
fn generated_tangents_match_the_authored_ones_of_normal_tangent_mirror_test() {
    let assets = common::assets();
    let file = assets.join("models/NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf");
    let import = load(&file).unwrap_or_else(|e| panic!("{e}"));
    let (mut corners, mut same_sign, mut aligned) = (0usize, 0usize, 0usize);
    for mesh in import.scene.meshes.iter().filter(|m| !m.tangents.is_empty()) {
        let authored = mesh.unindexed();
        let mut stripped = authored.clone();
        stripped.tangents.clear();
        let generated = glint::scene::tangents::generate_tangents(stripped, 0);
        for (a, g) in authored.tangents.iter().zip(&generated.tangents) {
            corners += 1;
            same_sign += usize::from(a.w.signum() == g.w.signum());
            aligned += usize::from(a.truncate().normalize().dot(g.truncate().normalize()) > 0.9);
        }
    }
    assert!(corners > 1000, "only {corners} tangent-carrying corners");
    let (sign, align) = (same_sign as f64 / corners as f64, aligned as f64 / corners as f64);
    println!(
        "{corners} corners: handedness agrees at {:.2} %, direction within 26° at {:.2} %",
        sign * 100.0,
        align * 100.0
    );
    assert!(sign > 0.99, "handedness agrees at only {:.2} % of corners", sign * 100.0);
    assert!(align > 0.95, "direction agrees at only {:.2} % of corners", align * 100.0);
}

/// A URI naming a device or a directory is an error naming it, not an endless read.
#[test]
fn uris_that_are_not_regular_files_are_refused() {
    for uri in ["/dev/zero", "/dev/urandom", "/tmp"] {
        let json = format!(
            r#"{{"asset": {{"version": "2.0"}}, "buffers": [{{"byteLength": 4, "uri": "{uri}"}}], "scenes": [{{"nodes": []}}]}}"#
        );
        let start = Instant::now();
        let error = load_slice(json.as_bytes(), Some(Path::new("/")), Path::new("device.gltf"))
            .err()
            .unwrap_or_else(|| panic!("{uri} was accepted as a buffer"));
        let message = error.to_string();
        assert!(message.contains(uri) && message.contains("not a regular file"), "{message}");
        assert!(start.elapsed() < Duration::from_secs(2), "{uri}: {:?}", start.elapsed());
    }
}

/// The tiny file with one material carrying `extensions` (a JSON object's inside).
fn tiny_with_material(extensions: &str) -> Vec<u8> {
    String::from_utf8(tiny_gltf())
        .unwrap()
        .replace(
            r#""meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}],"#,
            &format!(
                r#""materials": [{{"name": "varnish", "extensions": {{{extensions}}}}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "TEXCOORD_0": 1}}, "material": 0}}]}}],"#
            ),
        )
        .into_bytes()
}

#[test]
fn clearcoat_and_specular_parameters_load_as_written() {
    // ClearCoatTest and SpecularTest against their JSON (read here with serde_json, apart from
    // the importer): factors, roughness, textures and the coat normal's scale.
    let assets = common::assets();
    let coat = load(&assets.join("models/ClearCoatTest/glTF/ClearCoatTest.gltf")).expect("ClearCoatTest").scene;
    let by_name = |scene: &glint::Scene, name: &str| {
        scene.materials.iter().find(|m| m.name == name).cloned().unwrap_or_else(|| panic!("no material {name}"))
    };
    let simple = by_name(&coat, "Simple_Coated").clearcoat.expect("Simple_Coated has a coat");
    assert_eq!((simple.factor, simple.roughness, simple.texture), (1.0, 0.03, None));
    assert!(by_name(&coat, "Partial_Coated").clearcoat.and_then(|c| c.texture).is_some());
    let rough = by_name(&coat, "RoughVariations_Coated").clearcoat.expect("coat");
    assert_eq!(rough.roughness, 1.0);
    assert!(rough.roughness_texture.is_some());
    let normal = by_name(&coat, "CoatNorm_Coated").clearcoat.expect("coat");
    assert!(normal.normal_texture.is_some() && normal.normal_scale == 1.0);
    assert!(by_name(&coat, "Simple_Base").clearcoat.is_none());
    assert_eq!(coat.materials.iter().filter(|m| m.clearcoat.is_some()).count(), 6);

    let specular = load(&assets.join("models/SpecularTest/glTF-Binary/SpecularTest.glb")).expect("SpecularTest").scene;
    let s = by_name(&specular, "M1.3_specFac").specular.expect("specular");
    assert_eq!((s.factor, s.color), (0.212231, Vec3::ONE));
    let s = by_name(&specular, "M5.4_yellowFac").specular.expect("specular");
    assert_eq!((s.factor, s.color), (1.0, Vec3::new(0.520996, 0.520996, 0.0)));
    assert_eq!(by_name(&specular, "M7.5_HDR").specular.expect("specular").color, Vec3::splat(25.0));
    assert!(by_name(&specular, "M4_whiteTex").specular.and_then(|s| s.color_texture).is_some());

    let lamp = load(&assets.join("models/IridescenceLamp/glTF/IridescenceLamp.gltf")).expect("IridescenceLamp").scene;
    let film = by_name(&lamp, "IridescenceLampIridescence").iridescence.expect("iridescence");
    assert_eq!((film.factor, film.ior, film.thickness_range), (1.0, 1.8, [485.0, 515.0]));
    assert!(film.thickness_texture.is_some() && film.texture.is_none());
}

#[test]
fn out_of_range_and_missing_extension_inputs_fall_back_with_warnings() {
    let file = tiny_with_material(
        r#""KHR_materials_clearcoat": {"clearcoatFactor": 2.5, "clearcoatRoughnessFactor": -1,
            "clearcoatTexture": {"index": 7}},
          "KHR_materials_specular": {"specularFactor": 1.5, "specularColorFactor": [1, -2, 0.5]}"#,
    );
    let import = load_slice(&file, None, Path::new("varnish.gltf")).unwrap_or_else(|e| panic!("{e}"));
    let m = &import.scene.materials[0];
    let coat = m.clearcoat.expect("coat");
    assert_eq!((coat.factor, coat.roughness, coat.texture), (1.0, 0.0, None));
    let specular = m.specular.expect("specular");
    assert_eq!((specular.factor, specular.color), (1.0, Vec3::new(1.0, 0.0, 0.5)));
    let warnings = import.report.warnings.join("\n");
    for expected in
        ["clearcoatFactor = 2.5", "clearcoatRoughnessFactor = -1", "texture Some(7)", "specularFactor = 1.5"]
    {
        assert!(warnings.contains(expected), "no warning with {expected:?} in:\n{warnings}");
    }
    assert!(warnings.contains("'varnish'"), "the warnings name the material:\n{warnings}");
    // Both are supported now, also when required.
    let required = String::from_utf8(file).unwrap().replace(
        r#""extensionsRequired": ["KHR_mesh_quantization"]"#,
        r#""extensionsRequired": ["KHR_mesh_quantization", "KHR_materials_clearcoat", "KHR_materials_specular"]"#,
    );
    if let Err(e) = load_slice(required.as_bytes(), None, Path::new("varnish.gltf")) {
        panic!("required clearcoat and specular are refused: {e}");
    }
}

#[test]
fn transport_extensions_load_as_written_and_every_ratified_material_extension_is_accepted() {
    // The test models' JSON, read here by hand: AttenuationTest's volume, TransmissionTest's
    // transmission, AnisotropyStrengthTest's strengths.
    let assets = common::assets();
    let attenuation = load(&assets.join("models/AttenuationTest/glTF/AttenuationTest.gltf")).expect("load").scene;
    let volumes: Vec<_> = attenuation.materials.iter().filter_map(|m| m.volume).collect();
    assert!(volumes.iter().any(|v| v.thickness_texture.is_some()), "a thickness texture");
    assert!(volumes.iter().any(|v| v.attenuation_distance.is_finite() && v.attenuation_distance > 0.0));
    assert!(attenuation.materials.iter().filter(|m| m.volume.is_some()).all(|m| m.transmission.is_some()));
    let transmission =
        load(&assets.join("models/TransmissionTest/glTF-Binary/TransmissionTest.glb")).expect("load").scene;
    assert!(transmission.materials.iter().any(|m| m.transmission.is_some_and(|t| t.texture.is_some())));
    let anisotropy =
        load(&assets.join("models/AnisotropyStrengthTest/glTF/AnisotropyStrengthTest.gltf")).expect("load").scene;
    let mut strengths: Vec<f32> =
        anisotropy.materials.iter().filter_map(|m| m.anisotropy.map(|a| a.strength)).collect();
    strengths.dedup();
    assert_eq!(strengths.len(), 7 * 7, "one material per sphere");
    assert!(strengths.iter().all(|s| (0.0..=1.0).contains(s)));

    // Out of range and missing inputs, and all of them required.
    let file = tiny_with_material(
        r#""KHR_materials_transmission": {"transmissionFactor": 1.5},
          "KHR_materials_volume": {"thicknessFactor": 0.2, "attenuationDistance": -3,
            "attenuationColor": [0.5, 2.0, 0.25], "thicknessTexture": {"index": 9}},
          "KHR_materials_dispersion": {"dispersion": 0.4},
          "KHR_materials_anisotropy": {"anisotropyStrength": -0.5, "anisotropyRotation": 1.25},
          "KHR_materials_diffuse_transmission": {"diffuseTransmissionFactor": 0.3,
            "diffuseTransmissionColorFactor": [1, 0.5, 0.25]}"#,
    );
    let required = String::from_utf8(file).unwrap().replace(
        r#""extensionsRequired": ["KHR_mesh_quantization"]"#,
        r#""extensionsRequired": ["KHR_mesh_quantization", "KHR_materials_transmission", "KHR_materials_volume",
            "KHR_materials_dispersion", "KHR_materials_anisotropy", "KHR_materials_diffuse_transmission",
            "KHR_materials_clearcoat", "KHR_materials_sheen", "KHR_materials_specular",
            "KHR_materials_iridescence", "KHR_materials_variants", "KHR_materials_ior",
            "KHR_materials_emissive_strength", "KHR_materials_unlit"]"#,
    );
    let import = load_slice(required.as_bytes(), None, Path::new("glass.gltf")).unwrap_or_else(|e| panic!("{e}"));
    let m = &import.scene.materials[0];
    assert_eq!(m.transmission.map(|t| t.factor), Some(1.0));
    let volume = m.volume.expect("volume");
    assert_eq!((volume.thickness, volume.thickness_texture), (0.2, None));
    assert_eq!(volume.attenuation_distance, f32::INFINITY);
    assert_eq!(volume.attenuation_color, Vec3::new(0.5, 1.0, 0.25));
    assert_eq!(m.dispersion, 0.4);
    let anisotropy = m.anisotropy.expect("anisotropy");
    assert_eq!((anisotropy.strength, anisotropy.rotation), (0.0, 1.25));
    let diffuse = m.diffuse_transmission.expect("diffuse transmission");
    assert_eq!((diffuse.factor, diffuse.color), (0.3, Vec3::new(1.0, 0.5, 0.25)));
    let warnings = import.report.warnings.join("\n");
    for expected in [
        "transmissionFactor = 1.5",
        "attenuationDistance must be positive",
        "attenuationColor",
        "texture Some(9)",
        "anisotropyStrength = -0.5",
    ] {
        assert!(warnings.contains(expected), "no warning with {expected:?} in:\n{warnings}");
    }
    assert!(warnings.contains("'varnish'"), "the warnings name the material:\n{warnings}");
}

#[test]
fn normal_and_occlusion_textures_keep_their_texture_transforms() {
    // TextureTransformMultiTest's JSON: NormalTest1Mat / OcclusionTest1Mat transform their
    // textures (offset 0.705, 0.285; rotation π/2; scale 0.35) on UV set 1.
    let assets = common::assets();
    let scene = load(&assets.join("models/TextureTransformMultiTest/glTF-Binary/TextureTransformMultiTest.glb"))
        .expect("load")
        .scene;
    let by_name = |name: &str| scene.materials.iter().find(|m| m.name == name).unwrap_or_else(|| panic!("{name}"));
    for reference in [by_name("NormalTest1Mat").normal_texture, by_name("OcclusionTest1Mat").occlusion_texture] {
        let r = reference.expect("a texture");
        assert_eq!(r.tex_coord, 1);
        assert!((r.transform.offset - glam::Vec2::new(0.705, 0.285)).length() < 1e-4, "{:?}", r.transform);
        assert!((r.transform.rotation - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((r.transform.scale - glam::Vec2::splat(0.35)).length() < 1e-6);
    }
    let plain = by_name("NormalSampleMat").normal_texture.expect("a texture");
    assert_eq!((plain.tex_coord, plain.transform), (0, glint::scene::UvTransform::default()));
}

#[test]
fn a_normal_map_whose_image_fails_to_decode_generates_no_tangents() {
    // The meshes are built while the images decode, for the materials as if every image
    // decoded; a primitive whose normal map then has no image is built again without tangents.
    let with_image = |image_uri: &str| {
        String::from_utf8(tiny_with_material(""))
            .unwrap()
            .replace(
                r#""materials": [{"name": "varnish", "extensions": {}}],"#,
                &format!(
                    r#""materials": [{{"name": "varnish", "normalTexture": {{"index": 0}}}}],
  "textures": [{{"source": 0}}],
  "images": [{{"uri": "{image_uri}"}}],"#
                ),
            )
            .into_bytes()
    };
    let png = {
        let mut bytes = Vec::new();
        let flat = image::RgbaImage::from_pixel(2, 2, image::Rgba([128, 128, 255, 255]));
        flat.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png).expect("encode");
        use base64::Engine as _;
        format!("data:image/png;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bytes))
    };
    let good = load_slice(&with_image(&png), None, Path::new("good.gltf")).unwrap_or_else(|e| panic!("{e}"));
    assert!(good.scene.materials[0].normal_texture.is_some(), "the decoded normal map is read");
    assert_eq!(good.scene.meshes[0].tangents.len(), good.scene.meshes[0].positions.len(), "tangents were generated");

    let broken = with_image("data:image/png;base64,AAAAAAAA");
    let import = load_slice(&broken, None, Path::new("broken.gltf")).unwrap_or_else(|e| panic!("{e}"));
    assert!(import.report.warnings.iter().any(|w| w.contains("image")), "{:?}", import.report.warnings);
    assert!(import.scene.materials[0].normal_texture.is_none(), "a normal map without an image is read");
    assert!(import.scene.meshes[0].tangents.is_empty(), "tangents were generated for a normal map without an image");
    assert_eq!(import.scene.meshes[0].positions.len(), 3, "the mesh was unindexed for tangents");
}
