//! glTF 2.0 import into a `scene::Scene` (no GPU involved): `.gltf`, `.glb`, `data:` URIs,
//! the core specification and the KHR extensions listed in `SUPPORTED_EXTENSIONS`.
//! Problems that stop the import are one-sentence `ImportError`s naming the file; problems a
//! render can survive (a broken texture, a skipped primitive) are warnings in the report.

mod accessor;
mod animations;
mod container;
pub mod guard;
mod images;
mod material_extensions;
mod materials;
mod mesh;
mod meshes;
mod nodes;
pub mod spec_gloss;
mod untargeted_channels;

use std::path::{Path, PathBuf};

pub use container::SUPPORTED_EXTENSIONS;

use super::image_cache::ImageCache;
use super::texture::ImageData;
use super::{Material, Scene};

/// Why an import stopped; displays as `'file': message`.
#[derive(Debug, thiserror::Error)]
#[error("'{}': {message}", path.display())]
pub struct ImportError {
    /// The file being imported (for `load_slice`, the `name` it was given).
    pub path: PathBuf,
    /// What went wrong, one sentence.
    pub message: String,
}

/// What `glint info` prints: counts, textures, extensions and every warning.
#[derive(Clone, Debug, Default)]
pub struct ImportReport {
    /// Scenes in the document (only the default scene, else the first, is imported).
    pub scenes: usize,
    /// Nodes in the document, inside the imported scene or not.
    pub nodes: usize,
    /// glTF meshes in the document.
    pub meshes: usize,
    /// Primitives over all glTF meshes, counting any skipped with a warning.
    pub primitives: usize,
    /// Triangles drawn: each instance's mesh counted once per instance (`Scene::triangle_count`).
    pub triangles: usize,
    /// glTF materials in the document, not counting the default material the import adds.
    pub materials: usize,
    /// (name, width, height, format) of each decoded image.
    pub images: Vec<(String, u32, u32, &'static str)>,
    /// Cameras in the document, whether a node of the imported scene places them or not.
    pub cameras: usize,
    /// KHR_lights_punctual lights defined in the document.
    pub lights: usize,
    /// Animations in the document.
    pub animations: usize,
    /// The file's `extensionsUsed`, supported or not.
    pub extensions_used: Vec<String>,
    /// The file's `extensionsRequired`.
    pub extensions_required: Vec<String>,
    /// Problems the import survived, one sentence each.
    pub warnings: Vec<String>,
}

/// A successful import: the scene and what `glint info` reports about it.
pub struct Import {
    /// The imported scene, ready to render.
    pub scene: Scene,
    /// Counts, extensions and warnings.
    pub report: ImportReport,
}

/// How an import gets the document's images (`load_with`); the default decodes every image at
/// the caller's priority.
#[derive(Clone, Copy, Debug, Default)]
pub struct ImageOptions<'a> {
    /// Where decoded images are read from, and stored when decoded (`None`: always decode).
    pub cache: Option<&'a ImageCache>,
    /// Decode on threads at the lowest CPU priority (nice 19 on Linux), yielding to other work
    /// the caller runs meanwhile, such as an IBL bake.
    pub low_priority: bool,
}

/// Imports a `.gltf` or `.glb` file; external files resolve relative to it.
pub fn load(path: &Path) -> Result<Import, ImportError> {
    load_with(path, ImageOptions::default())
}

/// `load`, its images gotten as `images` says.
pub fn load_with(path: &Path, images: ImageOptions<'_>) -> Result<Import, ImportError> {
    let error = |message: String| ImportError { path: path.to_path_buf(), message };
    let bytes = std::fs::read(path).map_err(|e| error(format!("cannot read it: {e}")))?;
    import(&bytes, path.parent(), path, images)
}

/// Imports from memory; `base_dir` resolves external URIs, `name` is used in errors.
pub fn load_slice(bytes: &[u8], base_dir: Option<&Path>, name: &Path) -> Result<Import, ImportError> {
    import(bytes, base_dir, name, ImageOptions::default())
}

fn import(bytes: &[u8], base_dir: Option<&Path>, name: &Path, images: ImageOptions<'_>) -> Result<Import, ImportError> {
    let error = |message: String| ImportError { path: name.to_path_buf(), message };
    let container = container::parse(bytes, base_dir).map_err(error)?;
    build(&container, images).map_err(error)
}

/// glTF skins: joint node indices and inverse bind matrices (identity when absent).
fn skins(document: &gltf::Document, buffers: &[Vec<u8>]) -> Result<Vec<crate::scene::animation::Skin>, String> {
    document
        .skins()
        .map(|skin| {
            let joints: Vec<usize> = skin.joints().map(|j| j.index()).collect();
            let inverse_bind = match skin.inverse_bind_matrices() {
                Some(accessor) => {
                    let (values, n) = accessor::read_f32(&accessor, buffers)?;
                    if n != 16 || values.len() / 16 < joints.len() {
                        return Err(format!(
                            "skin {}: {} inverse bind matrices for {} joints",
                            skin.index(),
                            values.len() / n.max(1),
                            joints.len()
                        ));
                    }
                    values.chunks_exact(16).map(|m| glam::Mat4::from_cols_slice(m)).collect()
                }
                None => vec![glam::Mat4::IDENTITY; joints.len()],
            };
            Ok(crate::scene::animation::Skin { joints, inverse_bind })
        })
        .collect()
}

/// Every joint index of a skinned instance's vertices names a joint of its skin.
fn check_skinned_instances(scene: &Scene) -> Result<(), String> {
    for (i, instance) in scene.instances.iter().enumerate() {
        let Some(skin) = scene.rig.instance_skins.get(i).copied().flatten() else { continue };
        let joints = scene.rig.skins.get(skin).map_or(0, |s| s.joints.len());
        let mesh = &scene.meshes[instance.mesh];
        for (v, (j, w)) in mesh.joints.iter().zip(&mesh.weights).enumerate() {
            if let Some(k) = (0..8).find(|&k| w[k] != 0.0 && j[k] as usize >= joints) {
                return Err(format!(
                    "vertex {v} of a mesh on node {} uses joint {} but skin {skin} has {joints} joints",
                    scene.rig.instance_nodes[i], j[k]
                ));
            }
        }
    }
    Ok(())
}

fn build(container: &container::Container, image_options: ImageOptions<'_>) -> Result<Import, String> {
    let document = &container.document;
    let mut warnings = container.warnings.clone();
    for used in document.extensions_used() {
        if !SUPPORTED_EXTENSIONS.contains(&used) {
            warnings.push(format!("extension {used} is not supported and is ignored"));
        }
    }

    // The meshes (tangents the longest part) are built while the images decode: all they need
    // of the materials is which UV set a normal map reads, known before its image is. The
    // decoders keep both cores busy only until the last images, and a core idles at the end.
    let variant_names = variant_names(document);
    let (decoded, image_warnings, built) = std::thread::scope(|scope| {
        let decoding = scope.spawn(|| {
            let mut image_warnings = Vec::new();
            let decoded = images::decode_all(container, image_options, &mut image_warnings);
            (decoded, image_warnings)
        });
        let built = meshes::import(document, &container.buffers, &variant_names);
        let (decoded, image_warnings) = decoding.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        (decoded, image_warnings, built)
    });
    warnings.extend(image_warnings);
    let image_ok: Vec<bool> = decoded.iter().map(Option::is_some).collect();
    let mut scene = Scene::default();
    let texture_map = materials::textures(document, &image_ok, &mut scene.textures, &mut warnings);
    let mut report = ImportReport::default();
    for image in decoded.into_iter() {
        let image = image.unwrap_or_else(|| super::texture::Image::solid("fallback", [255, 255, 255, 255]));
        let format = match image.data {
            ImageData::Rgba8(_) => "RGBA8",
            ImageData::Rgba16(_) => "RGBA16",
        };
        report.images.push((image.name.clone(), image.width, image.height, format));
        scene.images.push(image);
    }

    for gltf_material in document.materials() {
        let (mut material, spec_gloss) = materials::material(&gltf_material, &texture_map, &mut warnings);
        if let Some(sg) = spec_gloss {
            spec_gloss::apply(&mut material, &sg, &mut scene.textures, &mut scene.images, &mut warnings);
        }
        scene.materials.push(material);
    }
    scene.materials.push(Material::default());

    scene.variants.names = variant_names;
    let mut built = built?;
    warnings.append(&mut built.warnings);
    meshes::follow_materials(&mut built, document, &container.buffers, &scene.materials, &mut warnings)?;
    report.primitives = built.primitives;
    scene.meshes = built.meshes;
    scene.variants.by_mesh = built.variants;
    let mesh_primitives = built.by_gltf_mesh;

    let gltf_scene = document.default_scene().or_else(|| document.scenes().next());
    let mut cameras = Vec::new();
    if let Some(gltf_scene) = gltf_scene {
        let placed = nodes::place(&gltf_scene, &mesh_primitives, document.nodes().len())?;
        scene.instances = placed.instances;
        scene.rig = placed.rig;
        scene.rig.skins = skins(document, &container.buffers)?;
        check_skinned_instances(&scene)?;
        scene.animations = animations::import(document, &container.buffers, &scene.rig, &mut warnings);
        scene.lights = placed.lights;
        cameras = placed.cameras;
    } else {
        warnings.push("the file has no scene; nothing is drawn".into());
    }
    cameras.sort_by_key(|(index, _)| *index);
    scene.cameras = cameras.into_iter().map(|(_, c)| c).collect();

    report.scenes = document.scenes().count();
    report.nodes = document.nodes().count();
    report.meshes = document.meshes().count();
    report.triangles = scene.triangle_count();
    report.materials = document.materials().count();
    report.cameras = document.cameras().count();
    report.lights = document.lights().map_or(0, |l| l.count());
    report.animations = document.animations().count();
    report.extensions_used = document.extensions_used().map(str::to_string).collect();
    report.extensions_required = container.extensions_required.clone();
    report.warnings = warnings;
    Ok(Import { scene, report })
}

/// KHR_materials_variants' variant names (root `extensions.KHR_materials_variants.variants`).
fn variant_names(document: &gltf::Document) -> Vec<String> {
    let Some(variants) = document.extension_value("KHR_materials_variants").and_then(|v| v.get("variants")) else {
        return Vec::new();
    };
    let list = variants.as_array().map(Vec::as_slice).unwrap_or_default();
    list.iter()
        .enumerate()
        .map(|(i, v)| v.get("name").and_then(|n| n.as_str()).map_or_else(|| format!("variant {i}"), str::to_string))
        .collect()
}

/// A primitive's (variant, material) mappings; entries naming a missing variant or material
/// are dropped with a warning.
pub(super) fn variant_mappings(
    primitive: &gltf::Primitive<'_>,
    names: &[String],
    materials: usize,
    warnings: &mut Vec<String>,
) -> Vec<(usize, usize)> {
    let Some(mappings) = primitive.extension_value("KHR_materials_variants").and_then(|v| v.get("mappings")) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for mapping in mappings.as_array().map(Vec::as_slice).unwrap_or_default() {
        let material = mapping.get("material").and_then(|m| m.as_u64()).map(|m| m as usize);
        let variants = mapping.get("variants").and_then(|v| v.as_array()).map(Vec::as_slice).unwrap_or_default();
        for variant in variants.iter().map(|v| v.as_u64().map(|v| v as usize)) {
            match (variant, material) {
                (Some(v), Some(m)) if v < names.len() && m < materials => out.push((v, m)),
                _ => warnings.push(format!(
                    "KHR_materials_variants: a mapping names variant {variant:?} / material {material:?}, which do not exist; ignored"
                )),
            }
        }
    }
    out
}
