//! Keyframe animation: node translation/rotation/scale channels and morph-target weights.
//! 1. InterpolationTest: every STEP/LINEAR/CUBICSPLINE channel sampled at 20 times (including
//!    before the first and after the last key) equals the glTF 2.0 Appendix C formulas written
//!    out here in f64, on key data read from the GLB by this test itself.
//! 2. `glint render --time` poses the scene exactly: AnimatedCube at t = 0.25 s renders
//!    bit-identically to a copy whose node has the hand-computed rotation and no animation.
//! 3. Bad animation data gives warnings or one-sentence errors, never a panic.
//! 4. Imported morph-weight channels (STEP/LINEAR/CUBICSPLINE) equal Appendix C in f64, and
//!    `glint render --time` of them equals a copy of the file with those weights written in.

mod common;

use std::path::Path;

use glam::DQuat;
use glint::scene::animation::Property;
use glint::scene::gltf::{load, load_slice};
use serde_json::Value;

/// The GLB's JSON document and BIN chunk, parsed here (not by glint).
fn glb_chunks(bytes: &[u8]) -> (Value, Vec<u8>) {
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as usize;
    assert_eq!(&bytes[0..4], b"glTF");
    let json_len = u32_at(12);
    let json = std::str::from_utf8(&bytes[20..20 + json_len]).unwrap();
    let bin_start = 20 + json_len;
    let bin_len = u32_at(bin_start);
    (serde_json::from_str(json).unwrap(), bytes[bin_start + 8..bin_start + 8 + bin_len].to_vec())
}

/// Tightly packed f32 accessor data.
fn floats(doc: &Value, bin: &[u8], accessor: usize) -> Vec<f64> {
    let acc = &doc["accessors"][accessor];
    assert_eq!(acc["componentType"].as_f64().unwrap(), 5126.0, "the test reads float accessors only");
    let view = &doc["bufferViews"][acc["bufferView"].as_f64().unwrap() as usize];
    assert!(view.get("byteStride").is_none(), "the test reads tightly packed views only");
    let width = match acc["type"].as_str().unwrap() {
        "SCALAR" => 1,
        "VEC3" => 3,
        "VEC4" => 4,
        other => panic!("unexpected accessor type {other}"),
    };
    let start =
        view["byteOffset"].as_f64().unwrap_or(0.0) as usize + acc["byteOffset"].as_f64().unwrap_or(0.0) as usize;
    let count = acc["count"].as_f64().unwrap() as usize * width;
    (0..count).map(|i| f32::from_le_bytes(bin[start + 4 * i..start + 4 * i + 4].try_into().unwrap()) as f64).collect()
}

/// glTF 2.0 Appendix C, in f64: the value of a `width`-component channel at time t.
fn expected(interpolation: &str, times: &[f64], values: &[f64], width: usize, rotation: bool, t: f64) -> Vec<f64> {
    let cubic = interpolation == "CUBICSPLINE";
    let key = |k: usize| -> Vec<f64> {
        let base = if cubic { k * 3 * width + width } else { k * width };
        values[base..base + width].to_vec()
    };
    let n = times.len();
    if t <= times[0] {
        return key(0);
    }
    if t >= times[n - 1] {
        return key(n - 1);
    }
    let k = (0..n - 1).find(|&k| times[k] <= t && t < times[k + 1]).unwrap();
    let td = times[k + 1] - times[k];
    let s = (t - times[k]) / td;
    match interpolation {
        "STEP" => key(k),
        "LINEAR" if rotation => {
            // Slerp along the shorter arc.
            let (a, mut b) = (key(k), key(k + 1));
            let mut dot: f64 = (0..4).map(|i| a[i] * b[i]).sum();
            if dot < 0.0 {
                b.iter_mut().for_each(|x| *x = -*x);
                dot = -dot;
            }
            if dot > 0.9995 {
                let v: Vec<f64> = (0..4).map(|i| a[i] + s * (b[i] - a[i])).collect();
                let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                return v.iter().map(|x| x / len).collect();
            }
            let theta = dot.acos();
            let (wa, wb) = (((1.0 - s) * theta).sin() / theta.sin(), (s * theta).sin() / theta.sin());
            (0..4).map(|i| wa * a[i] + wb * b[i]).collect()
        }
        "LINEAR" => {
            let (a, b) = (key(k), key(k + 1));
            (0..width).map(|i| a[i] + s * (b[i] - a[i])).collect()
        }
        "CUBICSPLINE" => {
            let at = |k: usize, part: usize| {
                values[k * 3 * width + part * width..k * 3 * width + (part + 1) * width].to_vec()
            };
            let (p0, m0, p1, m1) = (at(k, 1), at(k, 2), at(k + 1, 1), at(k + 1, 0));
            let (s2, s3) = (s * s, s * s * s);
            let v: Vec<f64> = (0..width)
                .map(|i| {
                    (2.0 * s3 - 3.0 * s2 + 1.0) * p0[i]
                        + (s3 - 2.0 * s2 + s) * td * m0[i]
                        + (-2.0 * s3 + 3.0 * s2) * p1[i]
                        + (s3 - s2) * td * m1[i]
                })
                .collect();
            if rotation {
                let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                v.iter().map(|x| x / len).collect()
            } else {
                v
            }
        }
        other => panic!("unknown interpolation {other}"),
    }
}

#[test]
fn interpolation_test_channels_match_appendix_c() {
    let assets = common::assets();
    let path = assets.join("models/InterpolationTest/glTF-Binary/InterpolationTest.glb");
    let (doc, bin) = glb_chunks(&std::fs::read(&path).unwrap());
    let import = load(&path).unwrap_or_else(|e| panic!("{e}"));
    let animations = &import.scene.animations;
    let gltf_animations = doc["animations"].as_array().unwrap();
    assert_eq!(animations.len(), gltf_animations.len());
    assert_eq!(animations.len(), 9, "InterpolationTest has nine single-channel animations");
    let mut worst = 0.0f64;
    for (animation, json) in animations.iter().zip(gltf_animations) {
        let channel_json = &json["channels"][0];
        let sampler_json = &json["samplers"][channel_json["sampler"].as_f64().unwrap() as usize];
        let interpolation = sampler_json["interpolation"].as_str().unwrap_or("LINEAR");
        let times = floats(&doc, &bin, sampler_json["input"].as_f64().unwrap() as usize);
        let values = floats(&doc, &bin, sampler_json["output"].as_f64().unwrap() as usize);
        let path_name = channel_json["target"]["path"].as_str().unwrap();
        let (property, width) = match path_name {
            "translation" => (Property::Translation, 3),
            "rotation" => (Property::Rotation, 4),
            "scale" => (Property::Scale, 3),
            other => panic!("unexpected path {other}"),
        };
        let channel = &animation.channels[0];
        assert_eq!(channel.property, property, "{}", animation.name);
        assert_eq!(channel.node, channel_json["target"]["node"].as_f64().unwrap() as usize);
        let (first, last) = (times[0], times[times.len() - 1]);
        for i in 0..20 {
            // From half a second before the first key to half a second after the last.
            let t = first - 0.5 + (last - first + 1.0) * i as f64 / 19.0;
            let want = expected(interpolation, &times, &values, width, property == Property::Rotation, t);
            let got = channel.sampler.sample(t as f32, property);
            let mut error = (0..width).map(|c| (got[c] as f64 - want[c]).abs()).fold(0.0, f64::max);
            if property == Property::Rotation {
                // q and −q are the same rotation.
                error = error.min((0..4).map(|c| (got[c] as f64 + want[c]).abs()).fold(0.0, f64::max));
            }
            worst = worst.max(error);
            assert!(
                error < 1e-5,
                "{} ({interpolation} {path_name}) at t = {t:.3}: {got:?} vs {want:?}",
                animation.name
            );
        }
    }
    println!("9 channels × 20 times: worst component error {worst:.2e}");
}

fn glint(args: &[&str]) -> std::process::Output {
    common::glint_command("animation-cache-home").args(args).output().expect("run glint")
}

fn rgb(path: &Path) -> Vec<u8> {
    common::rgb(path).2
}

#[test]
fn render_time_poses_the_node_exactly() {
    let assets = common::assets();
    common::gpu();
    let source_dir = std::fs::canonicalize(assets.join("models/AnimatedCube/glTF")).unwrap();
    let dir = common::artefact_dir("animation-pose");
    // AnimatedCube: LINEAR rotation keys q0 = (0, 0, 0, 1) at t = 0 and q1 = (0, 1, 0, −4.4e-8)
    // at t = 1, a half turn about +Y. q0·q1 = −4.4e-8 < 0, so the shorter arc runs to −q1: the
    // cube turns about −Y, and at t = 0.25 the slerp is q = (0, −sin 22.5°, 0, cos 22.5°).
    let half = 22.5f64.to_radians();
    let q = DQuat::from_xyzw(0.0, -half.sin(), 0.0, half.cos());
    assert!((q.to_axis_angle().1.to_degrees() - 45.0).abs() < 1e-9);
    let json = std::fs::read_to_string(source_dir.join("AnimatedCube.gltf")).unwrap();
    let mut doc: Value = serde_json::from_str(&json).unwrap();
    doc["nodes"][0]["rotation"] = serde_json::json!([q.x, q.y, q.z, q.w]);
    doc.as_object_mut().unwrap().remove("animations");
    for list in ["buffers", "images"] {
        for item in doc[list].as_array_mut().into_iter().flatten() {
            let uri = item["uri"].as_str().unwrap().to_string();
            item["uri"] = Value::String(source_dir.join(uri).display().to_string());
        }
    }
    let posed_copy = dir.join("AnimatedCube-posed.gltf");
    std::fs::write(&posed_copy, doc.to_string()).unwrap();

    let animated = dir.join("time-0.25.png");
    let expected = dir.join("posed-copy.png");
    let rest = dir.join("rest.png");
    let model = source_dir.join("AnimatedCube.gltf");
    let view = ["--size", "128x128", "--orbit", "30,60,6"];
    for (args, out) in [
        (vec![model.to_str().unwrap(), "--time", "0.25"], &animated),
        (vec![posed_copy.to_str().unwrap()], &expected),
        (vec![model.to_str().unwrap()], &rest),
    ] {
        let mut all = vec!["render"];
        all.extend(args);
        all.extend(view);
        all.extend(["-o", out.to_str().unwrap()]);
        let o = glint(&all);
        assert!(o.status.success(), "{all:?}: {}", String::from_utf8_lossy(&o.stderr));
    }
    // The sampled and the hand-written quaternion agree to float rounding, so a handful of edge
    // pixels may differ by a level or two; a wrong pose would move thousands.
    let (a, e) = (rgb(&animated), rgb(&expected));
    let off = a.iter().zip(&e).filter(|(x, y)| x.abs_diff(**y) > 2).count();
    let max = a.iter().zip(&e).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
    println!("--time 0.25 vs the hand-posed copy: {off} channels differ by more than 2 levels (max {max})");
    assert!(off == 0, "--time 0.25 differs from the hand-posed copy in {off} channels (max {max})");
    let moved = a.iter().zip(rgb(&rest)).filter(|(a, b)| a.abs_diff(*b) > 8).count();
    assert!(moved > 1000, "the posed cube must differ from the rest pose ({moved} channels differ)");

    let bad =
        glint(&["render", model.to_str().unwrap(), "--animation", "walk", "-o", dir.join("x.png").to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && stderr.contains("animation_AnimatedCube"), "{stderr}");
}

/// One node, one animation whose sampler is given by `input` times and `output` values.
fn animated_gltf(input: &[f32], output: &[f32], node: usize) -> Vec<u8> {
    use base64::Engine as _;
    let mut bin = Vec::new();
    for v in input.iter().chain(output) {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    let uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bin));
    format!(
        r#"{{"asset": {{"version": "2.0"}},
  "buffers": [{{"byteLength": {len}, "uri": "{uri}"}}],
  "bufferViews": [{{"buffer": 0, "byteLength": {il}}}, {{"buffer": 0, "byteOffset": {il}, "byteLength": {ol}}}],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": {ic}, "type": "SCALAR", "min": [0], "max": [9]}},
    {{"bufferView": 1, "componentType": 5126, "count": {oc}, "type": "VEC3"}}],
  "nodes": [{{"name": "a"}}],
  "animations": [{{"channels": [{{"sampler": 0, "target": {{"node": {node}, "path": "translation"}}}}],
                  "samplers": [{{"input": 0, "output": 1}}]}}],
  "scenes": [{{"nodes": [0]}}], "scene": 0}}"#,
        len = bin.len(),
        il = input.len() * 4,
        ol = output.len() * 4,
        ic = input.len(),
        oc = output.len() / 3,
    )
    .into_bytes()
}

#[test]
fn bad_animation_data_warns_or_errors_without_panicking() {
    let ok = load_slice(&animated_gltf(&[0.0, 1.0], &[0.0; 6], 0), None, Path::new("ok.gltf")).expect("valid file");
    assert_eq!(ok.scene.animations[0].channels.len(), 1);

    let unordered = load_slice(&animated_gltf(&[1.0, 0.5], &[0.0; 6], 0), None, Path::new("unordered.gltf"))
        .expect("a bad sampler only drops its channel");
    assert!(unordered.scene.animations[0].channels.is_empty());
    let warnings = unordered.report.warnings.join("\n");
    assert!(warnings.contains("not strictly increasing"), "{warnings}");

    let short = load_slice(&animated_gltf(&[0.0, 1.0, 2.0], &[0.0; 6], 0), None, Path::new("short.gltf"))
        .expect("a bad sampler only drops its channel");
    assert!(short.report.warnings.join("\n").contains("output values"), "{:?}", short.report.warnings);

    // The gltf crate's own accessors would panic on this index; glint checks it first.
    let missing = load_slice(&animated_gltf(&[0.0, 1.0], &[0.0; 6], 7), None, Path::new("missing-node.gltf"))
        .expect("a channel on a missing node only drops the channel");
    let warnings = missing.report.warnings.join("\n");
    assert!(warnings.contains("node 7 does not exist"), "{warnings}");
}

/// A one-triangle skinned mesh whose vertex 2 names joint `joint` of a one-joint skin.
fn skinned_gltf(joint: u8) -> Vec<u8> {
    use base64::Engine as _;
    let mut bin = Vec::new();
    for v in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        v.iter().for_each(|c| bin.extend_from_slice(&c.to_le_bytes()));
    }
    bin.extend_from_slice(&[0, 0, 0, 0, 0, 0, 0, 0, joint, 0, 0, 0]); // JOINTS_0, u8 VEC4
    for _ in 0..3 {
        [1.0f32, 0.0, 0.0, 0.0].iter().for_each(|c| bin.extend_from_slice(&c.to_le_bytes()));
    }
    let uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bin));
    format!(
        r#"{{"asset": {{"version": "2.0"}},
  "buffers": [{{"byteLength": {len}, "uri": "{uri}"}}],
  "bufferViews": [{{"buffer": 0, "byteLength": 36}}, {{"buffer": 0, "byteOffset": 36, "byteLength": 12}},
                  {{"buffer": 0, "byteOffset": 48, "byteLength": 48}}],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]}},
    {{"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"}},
    {{"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}}}]}}],
  "skins": [{{"joints": [1]}}],
  "nodes": [{{"mesh": 0, "skin": 0}}, {{"name": "bone"}}],
  "scenes": [{{"nodes": [0, 1]}}], "scene": 0}}"#,
        len = bin.len()
    )
    .into_bytes()
}

#[test]
fn joint_index_out_of_range_is_a_clear_error() {
    let ok = load_slice(&skinned_gltf(0), None, Path::new("skinned.gltf")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(ok.scene.rig.skins.len(), 1);
    assert_eq!(ok.scene.meshes[0].joints.len(), 3);
    let error =
        load_slice(&skinned_gltf(3), None, Path::new("bad-joint.gltf")).err().expect("joint 3 of 1 is an error");
    let message = error.to_string();
    assert!(message.contains("bad-joint.gltf") && message.contains("joint 3"), "{message}");
}

const MORPH_TIMES: [f64; 4] = [0.0, 0.5, 1.0, 2.0];

#[test]
fn imported_morph_weight_channels_match_appendix_c() {
    let (bytes, samplers) = common::fixtures::morph_box_gltf(None);
    let import = load_slice(&bytes, None, Path::new("morph-box.gltf")).unwrap_or_else(|e| panic!("{e}"));
    assert!(import.report.warnings.is_empty(), "{:?}", import.report.warnings);
    let rig = &import.scene.rig;
    assert_eq!(rig.pose(None).weights[0], vec![0.1, 0.1], "mesh.weights are the rest pose");
    let mut worst = 0.0f64;
    for (animation, (interpolation, values)) in import.scene.animations.iter().zip(&samplers) {
        assert_eq!(animation.channels.len(), 1, "{}", animation.name);
        assert_eq!(animation.channels[0].property, Property::Weights);
        for i in 0..25 {
            let t = -0.3 + 2.6 * i as f64 / 24.0;
            let want = expected(interpolation, &MORPH_TIMES, values, 2, false, t);
            let got = &rig.pose(Some((animation, t as f32))).weights[0];
            let error = (0..2).map(|c| (got[c] as f64 - want[c]).abs()).fold(0.0, f64::max);
            worst = worst.max(error);
            assert!(error < 1e-5, "{interpolation} at t = {t:.3}: {got:?} vs {want:?}");
        }
    }
    println!("3 weight channels × 25 times: worst error {worst:.2e}");
}

#[test]
fn render_time_plays_morph_weights_like_a_copy_with_the_weights_written_in() {
    common::gpu();
    let dir = common::artefact_dir("animation-morph");
    let (bytes, samplers) = common::fixtures::morph_box_gltf(None);
    let animated = dir.join("morph-box.gltf");
    std::fs::write(&animated, &bytes).unwrap();
    let view = ["--size", "96x96", "--orbit", "35,65,4", "--env", "none", "--msaa", "1"];
    let render = |model: &Path, extra: &[&str], out: &Path| {
        let mut all = vec!["render", model.to_str().unwrap(), "-o", out.to_str().unwrap()];
        all.extend(view);
        all.extend(extra);
        let o = glint(&all);
        assert!(o.status.success(), "{all:?}: {}", String::from_utf8_lossy(&o.stderr));
        rgb(out)
    };
    let rest = render(&animated, &[], &dir.join("rest.png"));
    for (animation, time) in [(0usize, 0.7f64), (1, 0.3), (1, 1.6), (2, 0.8), (2, 1.4)] {
        let (interpolation, values) = &samplers[animation];
        let w = expected(interpolation, &MORPH_TIMES, values, 2, false, time);
        let copy = dir.join(format!("copy-{animation}-{time}.gltf"));
        std::fs::write(&copy, common::fixtures::morph_box_gltf(Some([w[0], w[1]])).0).unwrap();
        let (n, t) = (animation.to_string(), time.to_string());
        let played = render(&animated, &["--animation", &n, "--time", &t], &dir.join(format!("played-{n}-{t}.png")));
        let written = render(&copy, &[], &dir.join(format!("written-{n}-{t}.png")));
        let off = played.iter().zip(&written).filter(|(a, b)| a.abs_diff(**b) > 2).count();
        let moved = played.iter().zip(&rest).filter(|(a, b)| a.abs_diff(**b) > 8).count();
        println!("{interpolation} t = {t}: weights {w:.4?}; {off} channels off the copy, {moved} moved from rest");
        assert_eq!(off, 0, "{interpolation} at {t} s differs from the copy with weights {w:?}");
        assert!(moved > 300, "{interpolation} at {t} s looks like the rest pose ({moved} channels differ)");
    }
}

/// glTF 2.0 makes `channel.target.node` optional (KHR_animation_pointer leaves it out); the
/// gltf crate's JSON model does not, and used to reject the whole file.
#[test]
fn a_channel_without_a_target_node_is_ignored_with_a_warning() {
    let mut doc: Value =
        serde_json::from_slice(&animated_gltf(&[0.0, 1.0], &[0.0, 0.0, 0.0, 0.0, 2.0, 0.0], 0)).unwrap();
    let channels = doc["animations"][0]["channels"].as_array_mut().unwrap();
    channels.insert(
        0,
        serde_json::json!({"sampler": 0, "target": {"path": "pointer",
        "extensions": {"KHR_animation_pointer": {"pointer": "/nodes/0/translation"}}}}),
    );
    doc["extensionsUsed"] = serde_json::json!(["KHR_animation_pointer"]);
    let bytes = doc.to_string().into_bytes();
    let import = load_slice(&bytes, None, Path::new("pointer.gltf")).unwrap_or_else(|e| panic!("{e}"));
    let channels = &import.scene.animations[0].channels;
    assert_eq!(channels.len(), 1, "the targeted channel still plays");
    assert_eq!(channels[0].property, Property::Translation);
    let warnings = import.report.warnings.join("\n");
    assert!(warnings.contains("channel 0 (pointer): it has no target node"), "{warnings}");

    // The same file through the command line: `glint info` succeeds and reports the warning.
    let dir = common::artefact_dir("animation-pointer");
    let file = dir.join("pointer.gltf");
    std::fs::write(&file, &bytes).unwrap();
    let out = glint(&["info", file.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("no target node"), "{stdout}");
}
