//! glTF files built in code for the tests.

use serde_json::Value;

/// A box with two morph targets (0: the top face rises by 0.5; 1: the ±X faces move out by
/// 0.5), mesh.weights = [0.1, 0.1], and three animations of its weights: STEP, LINEAR and
/// CUBICSPLINE, keys at 0, 0.5, 1 and 2 s. `weights`: Some(w) writes w into mesh.weights and
/// leaves the animations out (the hand-posed copy).
pub fn morph_box_gltf(weights: Option<[f64; 2]>) -> (Vec<u8>, Vec<(&'static str, Vec<f64>)>) {
    use base64::Engine as _;
    let times = [0.0f32, 0.5, 1.0, 2.0];
    let linear = [0.0f32, 0.0, 1.0, 0.2, 0.3, 1.0, 0.6, 0.5];
    // Per key: in-tangent (2), value (2), out-tangent (2).
    let cubic = [
        0.0f32, 0.0, 0.0, 0.0, 2.0, -1.0, //
        -1.0, 0.5, 1.0, 0.2, 0.5, 1.5, //
        0.0, 0.0, 0.3, 1.0, -0.5, -0.5, //
        1.0, 1.0, 0.6, 0.5, 0.0, 0.0,
    ];
    let samplers = vec![("STEP", linear.to_vec()), ("LINEAR", linear.to_vec()), ("CUBICSPLINE", cubic.to_vec())];

    // 24 vertices: 4 per face, flat normals.
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
    ];
    let (mut positions, mut normals, mut up, mut wide, mut indices) = (vec![], vec![], vec![], vec![], vec![]);
    for (f, (n, a, b)) in faces.iter().enumerate() {
        for (sa, sb) in [(-0.5f32, -0.5f32), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)] {
            let p: [f32; 3] = std::array::from_fn(|i| 0.5 * n[i] + sa * a[i] + sb * b[i]);
            up.push([0.0, if p[1] > 0.0 { 0.5 } else { 0.0 }, 0.0]);
            wide.push([0.5 * p[0].signum(), 0.0, 0.0]);
            positions.push(p);
            normals.push(*n);
        }
        let base = (f * 4) as u16;
        indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    let mut bin = Vec::new();
    let mut views = Vec::new();
    let mut push = |bytes: Vec<u8>| {
        views.push((bin.len(), bytes.len()));
        bin.extend(bytes);
        while bin.len() % 4 != 0 {
            bin.push(0);
        }
    };
    let f32s = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    push(f32s(positions.as_flattened()));
    push(f32s(normals.as_flattened()));
    push(f32s(up.as_flattened()));
    push(f32s(wide.as_flattened()));
    push(indices.iter().flat_map(|i| i.to_le_bytes()).collect());
    push(f32s(&times));
    push(f32s(&linear));
    push(f32s(&cubic));
    let uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bin));
    let views_json: Vec<Value> =
        views.iter().map(|&(o, l)| serde_json::json!({"buffer": 0, "byteOffset": o, "byteLength": l})).collect();
    let vec3 = |view: usize, min: [f32; 3], max: [f32; 3]| serde_json::json!({"bufferView": view, "componentType": 5126, "count": 24, "type": "VEC3", "min": min, "max": max});
    let mut doc = serde_json::json!({
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": bin.len(), "uri": uri}],
        "bufferViews": views_json,
        "accessors": [
            vec3(0, [-0.5; 3], [0.5; 3]),
            vec3(1, [-1.0; 3], [1.0; 3]),
            vec3(2, [0.0; 3], [0.0, 0.5, 0.0]),
            vec3(3, [-0.5, 0.0, 0.0], [0.5, 0.0, 0.0]),
            {"bufferView": 4, "componentType": 5123, "count": 36, "type": "SCALAR"},
            {"bufferView": 5, "componentType": 5126, "count": 4, "type": "SCALAR", "min": [0.0], "max": [2.0]},
            {"bufferView": 6, "componentType": 5126, "count": 8, "type": "SCALAR"},
            {"bufferView": 7, "componentType": 5126, "count": 24, "type": "SCALAR"}
        ],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 4, "material": 0,
                                    "targets": [{"POSITION": 2}, {"POSITION": 3}]}],
                    "weights": [0.1, 0.1]}],
        "nodes": [{"mesh": 0, "name": "box"}],
        "animations": [
            {"name": "step", "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
             "samplers": [{"input": 5, "output": 6, "interpolation": "STEP"}]},
            {"name": "linear", "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
             "samplers": [{"input": 5, "output": 6, "interpolation": "LINEAR"}]},
            {"name": "cubic", "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
             "samplers": [{"input": 5, "output": 7, "interpolation": "CUBICSPLINE"}]}
        ],
        "scenes": [{"nodes": [0]}], "scene": 0
    });
    if let Some(w) = weights {
        doc["meshes"][0]["weights"] = serde_json::json!(w);
        doc.as_object_mut().unwrap().remove("animations");
    }
    let keyed = samplers.into_iter().map(|(name, v)| (name, v.iter().map(|&x| x as f64).collect())).collect();
    (doc.to_string().into_bytes(), keyed)
}
