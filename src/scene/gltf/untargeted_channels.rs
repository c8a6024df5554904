//! Animation channels without `target.node`. glTF 2.0 makes the property optional (§5.3,
//! `animation.channel.target`: "When undefined, the animated object MAY be defined by an
//! extension", e.g. KHR_animation_pointer), but the `gltf` crate's JSON model requires it and
//! rejects the whole file. Such channels are taken out of the JSON before the crate parses it,
//! each with a warning; the rest of the file loads unchanged.

use std::borrow::Cow;

use serde_json::Value;

const GLB_HEADER: usize = 12;
const CHUNK_HEADER: usize = 8;
const JSON_CHUNK: u32 = 0x4E4F_534A;

/// `bytes` (glTF JSON, or a GLB whose header and chunk table were already checked) with every
/// animation channel that has no `target.node` removed, and one warning per removed channel.
/// Returns the input unchanged (borrowed) when there is nothing to remove.
pub fn remove(bytes: &[u8]) -> (Cow<'_, [u8]>, Vec<String>) {
    let glb = bytes.starts_with(b"glTF");
    let json = if glb { glb_json(bytes) } else { Some(bytes) };
    // Cheap test first: files without animations are never parsed twice.
    let Some(json) = json.filter(|j| contains(j, b"\"channels\"")) else {
        return (Cow::Borrowed(bytes), Vec::new());
    };
    // Malformed JSON is left for the gltf crate to report.
    let Ok(mut root) = serde_json::from_slice::<Value>(json) else {
        return (Cow::Borrowed(bytes), Vec::new());
    };
    let warnings = remove_from(&mut root);
    if warnings.is_empty() {
        return (Cow::Borrowed(bytes), warnings);
    }
    let Ok(edited) = serde_json::to_vec(&root) else {
        return (Cow::Borrowed(bytes), Vec::new());
    };
    let out = if glb { replace_glb_json(bytes, json.len(), edited) } else { edited };
    (Cow::Owned(out), warnings)
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

fn remove_from(root: &mut Value) -> Vec<String> {
    let mut warnings = Vec::new();
    let Some(animations) = root.get_mut("animations").and_then(Value::as_array_mut) else {
        return warnings;
    };
    for (a, animation) in animations.iter_mut().enumerate() {
        let name =
            animation.get("name").and_then(Value::as_str).map_or_else(|| format!("animation {a}"), str::to_string);
        let Some(channels) = animation.get_mut("channels").and_then(Value::as_array_mut) else { continue };
        let mut index = 0;
        channels.retain(|channel| {
            let keep = channel.get("target").is_none_or(|target| target.get("node").is_some());
            if !keep {
                let path = channel.pointer("/target/path").and_then(Value::as_str).unwrap_or("?");
                warnings.push(format!(
                    "{name}, channel {index} ({path}): it has no target node (an extension such as \
                     KHR_animation_pointer would name its target); the channel is ignored"
                ));
            }
            index += 1;
            keep
        });
    }
    warnings
}

/// The JSON chunk of a GLB whose layout `container::check_glb` accepted.
fn glb_json(bytes: &[u8]) -> Option<&[u8]> {
    let length = u32::from_le_bytes(bytes.get(GLB_HEADER..GLB_HEADER + 4)?.try_into().ok()?) as usize;
    let kind = u32::from_le_bytes(bytes.get(GLB_HEADER + 4..GLB_HEADER + 8)?.try_into().ok()?);
    let start = GLB_HEADER + CHUNK_HEADER;
    (kind == JSON_CHUNK).then(|| bytes.get(start..start.checked_add(length)?)).flatten()
}

/// A GLB with its JSON chunk replaced by `json` (space-padded to 4 bytes, GLB §4.4.3.1) and
/// every later chunk copied as it was.
fn replace_glb_json(bytes: &[u8], old_json_len: usize, mut json: Vec<u8>) -> Vec<u8> {
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let rest_start = (GLB_HEADER + CHUNK_HEADER + old_json_len).div_ceil(4) * 4;
    let rest = bytes.get(rest_start..).unwrap_or_default();
    let total = GLB_HEADER + CHUNK_HEADER + json.len() + rest.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(&JSON_CHUNK.to_le_bytes());
    out.extend_from_slice(&json);
    out.extend_from_slice(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const JSON: &str = r#"{"asset":{"version":"2.0"},"animations":[{"name":"spin","channels":[
        {"sampler":0,"target":{"path":"pointer"}},
        {"sampler":0,"target":{"node":0,"path":"rotation"}}],"samplers":[]}]}"#;

    #[test]
    fn removes_only_the_untargeted_channel() {
        let (out, warnings) = remove(JSON.as_bytes());
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(warnings[0].contains("spin, channel 0 (pointer)"), "{}", warnings[0]);
        let root: Value = serde_json::from_slice(&out).unwrap();
        let channels = root.pointer("/animations/0/channels").unwrap().as_array().unwrap();
        assert_eq!(channels.len(), 1);
        assert_eq!(channels[0].pointer("/target/node"), Some(&Value::from(0)));
    }

    #[test]
    fn leaves_complete_files_alone() {
        let complete = r#"{"asset":{"version":"2.0"},"animations":[{"channels":[
            {"sampler":0,"target":{"node":0,"path":"scale"}}],"samplers":[]}]}"#;
        let (out, warnings) = remove(complete.as_bytes());
        assert!(matches!(out, Cow::Borrowed(_)) && warnings.is_empty());
    }

    #[test]
    fn rewrites_a_glb_and_keeps_its_binary_chunk() {
        let mut json = JSON.as_bytes().to_vec();
        while !json.len().is_multiple_of(4) {
            json.push(b' ');
        }
        let bin = [1u8, 2, 3, 4, 5, 6, 7, 8];
        let total = 12 + 8 + json.len() + 8 + bin.len();
        let mut glb = b"glTF".to_vec();
        glb.extend_from_slice(&2u32.to_le_bytes());
        glb.extend_from_slice(&(total as u32).to_le_bytes());
        glb.extend_from_slice(&(json.len() as u32).to_le_bytes());
        glb.extend_from_slice(&JSON_CHUNK.to_le_bytes());
        glb.extend_from_slice(&json);
        glb.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        glb.extend_from_slice(&0x004E_4942u32.to_le_bytes());
        glb.extend_from_slice(&bin);
        let (out, warnings) = remove(&glb);
        assert_eq!(warnings.len(), 1);
        let parsed = gltf::Glb::from_slice(&out).expect("a valid GLB");
        assert_eq!(parsed.header.length as usize, out.len());
        assert_eq!(parsed.bin.as_deref(), Some(&bin[..]));
        let root: Value = serde_json::from_slice(&parsed.json).unwrap();
        assert_eq!(root.pointer("/animations/0/channels").unwrap().as_array().unwrap().len(), 1);
    }
}
