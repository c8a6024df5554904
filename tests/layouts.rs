//! Rust mirrors of shader structs (`render::gpu_types`) against the member offsets glslang
//! wrote into the compiled SPIR-V, so a layout drift between the languages fails here.

use std::collections::HashMap;
use std::mem::offset_of;

use glint::render::gpu_types::{FrameUniforms, GpuLight, GpuMaterial};
use glint::render::shaders;

const OP_NAME: u32 = 5;
const OP_MEMBER_NAME: u32 = 6;
const OP_MEMBER_DECORATE: u32 = 72;
const DECORATION_OFFSET: u32 = 35;

fn literal_string(words: &[u32]) -> String {
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).take_while(|&b| b != 0).collect();
    String::from_utf8(bytes).expect("SPIR-V strings are UTF-8")
}

/// struct name → member name → byte offset, for every struct in the module.
fn struct_offsets(spirv: &[u8]) -> HashMap<String, HashMap<String, u32>> {
    let words: Vec<u32> = spirv.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    assert_eq!(words[0], 0x0723_0203, "SPIR-V magic number");
    let mut names = HashMap::new();
    let mut member_names = HashMap::new();
    let mut offsets = HashMap::new();
    let mut i = 5;
    while i < words.len() {
        let (count, op) = ((words[i] >> 16) as usize, words[i] & 0xffff);
        let operands = &words[i + 1..i + count];
        match op {
            OP_NAME => {
                names.insert(operands[0], literal_string(&operands[1..]));
            }
            OP_MEMBER_NAME => {
                member_names.insert((operands[0], operands[1]), literal_string(&operands[2..]));
            }
            OP_MEMBER_DECORATE if operands[2] == DECORATION_OFFSET => {
                offsets.insert((operands[0], operands[1]), operands[3]);
            }
            _ => {}
        }
        i += count;
    }
    let mut result: HashMap<String, HashMap<String, u32>> = HashMap::new();
    for ((id, member), offset) in offsets {
        let (Some(name), Some(member_name)) = (names.get(&id), member_names.get(&(id, member))) else {
            continue;
        };
        result.entry(name.clone()).or_default().insert(member_name.clone(), offset);
    }
    result
}

fn all_structs() -> HashMap<String, HashMap<String, u32>> {
    let mut all = HashMap::new();
    for shader in shaders::ALL {
        for (name, members) in struct_offsets(shader.spirv) {
            if let Some(previous) = all.get(&name) {
                assert_eq!(previous, &members, "{name} has different layouts in different shaders");
            }
            all.insert(name, members);
        }
    }
    all
}

#[track_caller]
fn check(structs: &HashMap<String, HashMap<String, u32>>, name: &str, rust: &[(&str, usize)]) {
    let members = structs.get(name).unwrap_or_else(|| panic!("no struct {name} in the SPIR-V (names stripped?)"));
    assert_eq!(members.len(), rust.len(), "{name}: shader members {members:?}");
    for &(member, offset) in rust {
        assert_eq!(members.get(member).copied(), Some(offset as u32), "{name}.{member}");
    }
}

#[test]
fn rust_mirrors_match_spirv_offsets() {
    let structs = all_structs();
    check(
        &structs,
        "FrameUniforms",
        &[
            ("view_proj", offset_of!(FrameUniforms, view_proj)),
            ("camera_position", offset_of!(FrameUniforms, camera_position)),
            ("light_count", offset_of!(FrameUniforms, light_count)),
            ("exposure", offset_of!(FrameUniforms, exposure)),
            ("environment_intensity", offset_of!(FrameUniforms, environment_intensity)),
            ("ibl_flags", offset_of!(FrameUniforms, ibl_flags)),
            ("inverse_view_proj", offset_of!(FrameUniforms, inverse_view_proj)),
            ("environment_rotation", offset_of!(FrameUniforms, environment_rotation)),
            ("debug_view", offset_of!(FrameUniforms, debug_view)),
            ("cascade_count", offset_of!(FrameUniforms, cascade_count)),
            ("cascade_blend", offset_of!(FrameUniforms, cascade_blend)),
            ("_pad0", offset_of!(FrameUniforms, _pad0)),
            ("camera_forward", offset_of!(FrameUniforms, camera_forward)),
            ("cascade_splits", offset_of!(FrameUniforms, cascade_splits)),
            ("ground_plane", offset_of!(FrameUniforms, ground_plane)),
            ("ground_layer", offset_of!(FrameUniforms, ground_layer)),
            ("ground_strength", offset_of!(FrameUniforms, ground_strength)),
            ("first_point_light", offset_of!(FrameUniforms, first_point_light)),
            ("first_spot_light", offset_of!(FrameUniforms, first_spot_light)),
        ],
    );
    check(
        &structs,
        "GpuLight",
        &[
            ("position", offset_of!(GpuLight, position)),
            ("range", offset_of!(GpuLight, range)),
            ("direction", offset_of!(GpuLight, direction)),
            ("kind", offset_of!(GpuLight, kind)),
            ("color", offset_of!(GpuLight, color)),
            ("intensity", offset_of!(GpuLight, intensity)),
            ("spot_scale", offset_of!(GpuLight, spot_scale)),
            ("spot_offset", offset_of!(GpuLight, spot_offset)),
            ("shadow", offset_of!(GpuLight, shadow)),
            ("_pad0", offset_of!(GpuLight, _pad0)),
        ],
    );
    check(
        &structs,
        "GpuMaterial",
        &[
            ("base_color", offset_of!(GpuMaterial, base_color)),
            ("emissive", offset_of!(GpuMaterial, emissive)),
            ("metallic", offset_of!(GpuMaterial, metallic)),
            ("roughness", offset_of!(GpuMaterial, roughness)),
            ("normal_scale", offset_of!(GpuMaterial, normal_scale)),
            ("occlusion_strength", offset_of!(GpuMaterial, occlusion_strength)),
            ("alpha_cutoff", offset_of!(GpuMaterial, alpha_cutoff)),
            ("flags", offset_of!(GpuMaterial, flags)),
            ("dielectric_f0", offset_of!(GpuMaterial, dielectric_f0)),
            ("_pad0", offset_of!(GpuMaterial, _pad0)),
            ("_pad1", offset_of!(GpuMaterial, _pad1)),
            ("tex_coords", offset_of!(GpuMaterial, tex_coords)),
            ("clearcoat", offset_of!(GpuMaterial, clearcoat)),
            ("specular", offset_of!(GpuMaterial, specular)),
            ("sheen", offset_of!(GpuMaterial, sheen)),
            ("iridescence", offset_of!(GpuMaterial, iridescence)),
            ("anisotropy", offset_of!(GpuMaterial, anisotropy)),
            ("transmission", offset_of!(GpuMaterial, transmission)),
            ("attenuation", offset_of!(GpuMaterial, attenuation)),
            ("diffuse_transmission", offset_of!(GpuMaterial, diffuse_transmission)),
            ("uv_transforms", offset_of!(GpuMaterial, uv_transforms)),
            ("_pad2", offset_of!(GpuMaterial, _pad2)),
        ],
    );
}
