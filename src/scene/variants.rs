//! KHR_materials_variants: named alternatives for the materials of a file's primitives (the
//! colours of a shoe, the finishes of a chair), switched without reloading.

use super::Scene;

/// A file's material variants: their names, and per mesh (imported primitive) its material
/// for each variant that names one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MaterialVariants {
    /// Variant names, by index (`"variant N"` where the file gives none).
    pub names: Vec<String>,
    /// Per `Scene::meshes` index: the primitive's own material and its (variant, material)
    /// mappings. Empty for scenes without variants.
    pub by_mesh: Vec<MeshVariants>,
}

/// One primitive's materials under the variants.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshVariants {
    /// The material without a variant (the primitive's `material`).
    pub default: usize,
    /// (variant index, material index) for the variants that map this primitive.
    pub mappings: Vec<(usize, usize)>,
}

impl MaterialVariants {
    /// The variant called `wanted` or with that index.
    pub fn find(&self, wanted: &str) -> Option<usize> {
        match wanted.parse::<usize>() {
            Ok(i) => (i < self.names.len()).then_some(i),
            Err(_) => self.names.iter().position(|n| n == wanted),
        }
    }

    /// The material `mesh` is drawn with under `variant` (`None`: no variant, the default).
    pub fn material(&self, mesh: usize, variant: Option<usize>) -> Option<usize> {
        let entry = self.by_mesh.get(mesh)?;
        let mapped = variant.and_then(|v| entry.mappings.iter().find(|(mv, _)| *mv == v).map(|(_, m)| *m));
        Some(mapped.unwrap_or(entry.default))
    }
}

impl Scene {
    /// Draws every instance with its material under `variant` (`None`: the file's defaults).
    /// Primitives the variant does not map keep their default material.
    pub fn select_variant(&mut self, variant: Option<usize>) {
        for instance in &mut self.instances {
            if let Some(material) = self.variants.material(instance.mesh, variant) {
                instance.material = material;
            }
        }
    }
}
