//! The file's meshes: each primitive a `Mesh`, with tangents generated where a material it may
//! be drawn with reads a normal map or an anisotropy direction. Built from the document alone
//! (no decoded image), so that the import can build them while its images decode.

use super::super::variants::MeshVariants;
use super::super::{Material, Mesh};
use super::{materials, mesh, variant_mappings};

/// What `import` built.
pub(super) struct Meshes {
    pub meshes: Vec<Mesh>,
    /// Per mesh: its material and its KHR_materials_variants mappings.
    pub variants: Vec<MeshVariants>,
    /// Per glTF mesh: (mesh index, material index) of each primitive kept.
    pub by_gltf_mesh: Vec<Vec<(usize, usize)>>,
    /// Per mesh: its (glTF mesh, primitive) indices and the UV set its tangents follow.
    pub sources: Vec<(usize, usize, Option<u32>)>,
    /// Primitives in the file, kept or not.
    pub primitives: usize,
    pub warnings: Vec<String>,
}

/// The UV set a primitive's tangents follow, if it needs them: tangents are generated for any
/// normal map (the coat's included) of any material the primitive may be drawn with (`material`
/// and its variants' `mappings`), and for anisotropy, whose direction lives in the tangent
/// frame (through the normal map's UV set, else its own).
pub(super) fn tangent_uv_set(materials: &[Material], material: usize, mappings: &[(usize, usize)]) -> Option<u32> {
    std::iter::once(material).chain(mappings.iter().map(|&(_, m)| m)).find_map(|m| {
        let used = materials.get(m)?;
        let anisotropy = used.anisotropy.map(|a| a.texture.map_or(0, |t| t.tex_coord));
        used.normal_texture.or(used.clearcoat.and_then(|c| c.normal_texture)).map(|t| t.tex_coord).or(anisotropy)
    })
}

/// Builds again, with the tangents `materials` ask for, the meshes built for others (where a
/// normal map's image failed to decode, its material reads no normal map after all).
pub(super) fn follow_materials(
    built: &mut Meshes,
    document: &gltf::Document,
    buffers: &[Vec<u8>],
    materials: &[Material],
    warnings: &mut Vec<String>,
) -> Result<(), String> {
    for (k, &(mesh_index, p, built_for)) in built.sources.iter().enumerate() {
        let wanted = tangent_uv_set(materials, built.variants[k].default, &built.variants[k].mappings);
        if wanted == built_for {
            continue;
        }
        let primitive = document.meshes().nth(mesh_index).and_then(|m| m.primitives().nth(p));
        let context = |e: String| format!("mesh {mesh_index} primitive {p}: {e}");
        if let Some(mesh) = primitive
            .map(|primitive| mesh::primitive(&primitive, buffers, wanted, warnings))
            .transpose()
            .map_err(context)?
            .flatten()
        {
            built.meshes[k] = mesh;
        }
    }
    Ok(())
}

/// Builds every primitive; an error names the mesh and primitive that stopped the import.
pub(super) fn import(
    document: &gltf::Document,
    buffers: &[Vec<u8>],
    variant_names: &[String],
) -> Result<Meshes, String> {
    // The materials as the import reads them with every image decoded: only their texture
    // references' UV sets are used here (a texture whose image then fails to decode only
    // costs its primitives tangents they do not use). Their warnings are the import's to give.
    let all_decoded = vec![true; document.images().count()];
    let (mut textures, mut ignored) = (Vec::new(), Vec::new());
    let texture_map = materials::textures(document, &all_decoded, &mut textures, &mut ignored);
    let mut materials: Vec<Material> =
        document.materials().map(|m| materials::material(&m, &texture_map, &mut ignored).0).collect();
    let default_material = materials.len();
    materials.push(Material::default());

    let mut built = Meshes {
        meshes: Vec::new(),
        variants: Vec::new(),
        by_gltf_mesh: Vec::new(),
        sources: Vec::new(),
        primitives: 0,
        warnings: Vec::new(),
    };
    for gltf_mesh in document.meshes() {
        let mut primitives = Vec::new();
        for (p, primitive) in gltf_mesh.primitives().enumerate() {
            built.primitives += 1;
            let material = primitive.material().index().unwrap_or(default_material);
            let mappings =
                variant_mappings(&primitive, variant_names, document.materials().count(), &mut built.warnings);
            let normal_uv = tangent_uv_set(&materials, material, &mappings);
            let context = |e: String| format!("mesh {} primitive {p}: {e}", gltf_mesh.index());
            if let Some(mesh) = mesh::primitive(&primitive, buffers, normal_uv, &mut built.warnings).map_err(context)? {
                built.meshes.push(mesh);
                primitives.push((built.meshes.len() - 1, material));
                built.variants.push(MeshVariants { default: material, mappings });
                built.sources.push((gltf_mesh.index(), p, normal_uv));
            }
        }
        built.by_gltf_mesh.push(primitives);
    }
    Ok(built)
}
