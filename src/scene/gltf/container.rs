//! The glTF containers: `.gltf` + external files, `.glb`, base64 `data:` URIs. Parses and
//! validates the JSON, resolves buffers, and finds each image's encoded bytes.

use std::path::{Path, PathBuf};

use base64::Engine as _;

/// Extensions Glint implements (and accepts in `extensionsRequired`).
pub const SUPPORTED_EXTENSIONS: &[&str] = &[
    "KHR_lights_punctual",
    "KHR_materials_anisotropy",
    "KHR_materials_clearcoat",
    "KHR_materials_diffuse_transmission",
    "KHR_materials_dispersion",
    "KHR_materials_emissive_strength",
    "KHR_materials_ior",
    "KHR_materials_iridescence",
    "KHR_materials_pbrSpecularGlossiness",
    "KHR_materials_sheen",
    "KHR_materials_specular",
    "KHR_materials_transmission",
    "KHR_materials_unlit",
    "KHR_materials_variants",
    "KHR_materials_volume",
    "KHR_mesh_quantization",
    "KHR_texture_transform",
];

pub struct Container {
    pub document: gltf::Document,
    /// `extensionsRequired` as written in the file (validation sees a filtered copy).
    pub extensions_required: Vec<String>,
    pub buffers: Vec<Vec<u8>>,
    pub base_dir: Option<PathBuf>,
    /// What parsing had to leave out (animation channels without a target node).
    pub warnings: Vec<String>,
}

/// Checks the GLB header and chunk table before the `gltf` crate sees them (it computes
/// `length − 12` unchecked, which panics on short headers: SETUP.md).
fn check_glb(bytes: &[u8]) -> Result<(), String> {
    if bytes.len() < 20 {
        return Err(format!(
            "the GLB file is truncated ({} bytes; a header and JSON chunk need at least 20)",
            bytes.len()
        ));
    }
    let word = |at: usize| u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]) as usize;
    if word(4) != 2 {
        return Err(format!("GLB version {} is not supported (only glTF 2.0)", word(4)));
    }
    let length = word(8);
    if length > bytes.len() {
        return Err(format!(
            "the GLB header declares {length} bytes but the file has {}: it is truncated",
            bytes.len()
        ));
    }
    if length < 20 {
        return Err(format!("the GLB header declares an impossible length of {length} bytes"));
    }
    let mut at = 12;
    let mut first = true;
    while at + 8 <= length {
        let chunk_length = word(at);
        let chunk_type = word(at + 4);
        let end = at.checked_add(8).and_then(|s| s.checked_add(chunk_length));
        if end.is_none_or(|end| end > length) {
            return Err(format!("a GLB chunk at byte {at} runs past the end of the file"));
        }
        if first && chunk_type != 0x4E4F_534A {
            return Err("the first GLB chunk is not JSON".into());
        }
        first = false;
        at = end.expect("checked above");
        at = at.div_ceil(4) * 4;
    }
    Ok(())
}

/// Parses and validates a glTF document from memory. `base_dir` resolves relative URIs.
pub fn parse(bytes: &[u8], base_dir: Option<&Path>) -> Result<Container, String> {
    if bytes.starts_with(b"glTF") {
        check_glb(bytes)?;
    } else if bytes.len() >= 4 && !bytes.iter().take(64).any(|b| *b == b'{') {
        return Err("this is neither glTF JSON nor a GLB container".into());
    }
    let (bytes, warnings) = super::untargeted_channels::remove(bytes);
    let gltf = super::guard::catch(|| gltf::Gltf::from_slice_without_validation(&bytes))
        .map_err(|panic| format!("the glTF parser failed ({panic})"))?
        .map_err(describe_gltf_error)?;
    let blob = gltf.blob;
    let mut json = gltf.document.into_json();

    let extensions_required = json.extensions_required.clone();
    let unsupported: Vec<&String> =
        json.extensions_required.iter().filter(|e| !SUPPORTED_EXTENSIONS.contains(&e.as_str())).collect();
    if !unsupported.is_empty() {
        let names: Vec<&str> = unsupported.iter().map(|s| s.as_str()).collect();
        return Err(format!("it requires the unsupported extension(s) {}", names.join(", ")));
    }
    // The gltf crate's validator refuses required extensions it does not type itself
    // (KHR_mesh_quantization, the material extensions Glint reads from raw JSON); Glint has
    // checked them above, so the validator sees only the ones it knows.
    json.extensions_required.retain(|e| gltf::json::extensions::ENABLED_EXTENSIONS.contains(&e.as_str()));
    let document = super::guard::catch(|| gltf::Document::from_json(json))
        .map_err(|panic| format!("the glTF validator failed ({panic})"))?
        .map_err(describe_gltf_error)?;
    let buffers = load_buffers(&document, blob, base_dir)?;
    Ok(Container { document, extensions_required, buffers, base_dir: base_dir.map(Path::to_path_buf), warnings })
}

fn describe_gltf_error(e: gltf::Error) -> String {
    match e {
        gltf::Error::Validation(errors) => {
            let first: Vec<String> = errors.iter().take(3).map(|(path, err)| format!("{} {err}", path)).collect();
            let more = if errors.len() > 3 { format!(" (and {} more)", errors.len() - 3) } else { String::new() };
            format!("the glTF is invalid: {}{more}", first.join("; "))
        }
        gltf::Error::Deserialize(e) => format!("its JSON is invalid: {e}"),
        other => format!("it is not valid glTF: {other}"),
    }
}

/// Decodes a `data:` URI's payload, or returns `None` if `uri` is not one.
fn data_uri(uri: &str) -> Option<Result<Vec<u8>, String>> {
    let rest = uri.strip_prefix("data:")?;
    let (header, payload) = match rest.split_once(',') {
        Some(parts) => parts,
        None => return Some(Err("a data: URI has no ',' separator".into())),
    };
    if !header.ends_with(";base64") {
        return Some(Err("only base64 data: URIs are supported".into()));
    }
    Some(
        base64::engine::general_purpose::STANDARD
            .decode(payload.trim())
            .map_err(|e| format!("a data: URI is not valid base64: {e}")),
    )
}

/// Reads an external (relative, percent-encoded) URI next to the glTF file.
pub fn read_uri(uri: &str, base_dir: Option<&Path>) -> Result<Vec<u8>, String> {
    if let Some(data) = data_uri(uri) {
        return data;
    }
    if uri.contains("://") {
        return Err(format!("'{uri}' is not a relative file path (no downloads)"));
    }
    let decoded = percent_encoding::percent_decode_str(uri).decode_utf8_lossy().into_owned();
    let path = match base_dir {
        Some(dir) => dir.join(&decoded),
        None => PathBuf::from(&decoded),
    };
    // Only regular files: a URI naming a device, FIFO or directory (`/dev/zero`, `/dev/stdin`)
    // would otherwise block or read without end.
    let metadata = std::fs::metadata(&path).map_err(|e| format!("cannot read '{}': {e}", path.display()))?;
    if !metadata.is_file() {
        return Err(format!("'{}' is not a regular file", path.display()));
    }
    std::fs::read(&path).map_err(|e| format!("cannot read '{}': {e}", path.display()))
}

fn load_buffers(
    document: &gltf::Document,
    blob: Option<Vec<u8>>,
    base_dir: Option<&Path>,
) -> Result<Vec<Vec<u8>>, String> {
    let mut blob = blob;
    let mut buffers = Vec::new();
    for buffer in document.buffers() {
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => blob
                .take()
                .ok_or_else(|| format!("buffer {} refers to the GLB binary chunk, which is missing", buffer.index()))?,
            gltf::buffer::Source::Uri(uri) => {
                read_uri(uri, base_dir).map_err(|e| format!("buffer {}: {e}", buffer.index()))?
            }
        };
        if data.len() < buffer.length() {
            return Err(format!(
                "buffer {} has {} bytes but declares byteLength {}",
                buffer.index(),
                data.len(),
                buffer.length()
            ));
        }
        buffers.push(data);
    }
    Ok(buffers)
}

/// The encoded bytes of an image (file, data: URI or buffer view).
pub fn image_bytes(image: &gltf::Image<'_>, container: &Container) -> Result<Vec<u8>, String> {
    match image.source() {
        gltf::image::Source::Uri { uri, .. } => read_uri(uri, container.base_dir.as_deref()),
        gltf::image::Source::View { view, .. } => {
            let buffer = container.buffers.get(view.buffer().index()).ok_or("its buffer is missing")?;
            let end = view.offset().checked_add(view.length()).ok_or("its buffer view overflows")?;
            buffer
                .get(view.offset()..end)
                .map(<[u8]>::to_vec)
                .ok_or_else(|| "its buffer view lies outside the buffer".into())
        }
    }
}
