//! glTF primitives → `scene::Mesh`: attributes, topology, generated normals and tangents.

use glam::{Vec2, Vec3, Vec4};

use super::accessor::{read_f32, read_indices};
use crate::scene::mesh::Mesh;
use crate::scene::tangents::generate_tangents;

fn attribute<const N: usize>(
    primitive: &gltf::Primitive<'_>,
    semantic: gltf::Semantic,
    buffers: &[Vec<u8>],
    vertex_count: usize,
) -> Result<Option<Vec<[f32; N]>>, String> {
    let Some(accessor) = primitive.get(&semantic) else {
        return Ok(None);
    };
    let (values, n) = read_f32(&accessor, buffers)?;
    if accessor.count() != vertex_count {
        return Err(format!(
            "attribute {semantic:?} has {} elements but POSITION has {vertex_count}",
            accessor.count()
        ));
    }
    if n < N.min(3) || n > 4 {
        return Err(format!("attribute {semantic:?} has {n} components"));
    }
    Ok(Some(
        values
            .chunks_exact(n)
            .map(|c| {
                std::array::from_fn(|i| {
                    if i < n {
                        c[i]
                    } else if i == 3 {
                        1.0
                    } else {
                        0.0
                    }
                })
            })
            .collect(),
    ))
}

/// Triangle-list indices for any triangle topology; `None` for points and lines.
fn triangle_list(mode: gltf::mesh::Mode, indices: Vec<u32>) -> Option<Vec<u32>> {
    use gltf::mesh::Mode;
    match mode {
        Mode::Triangles => Some(indices[..indices.len() / 3 * 3].to_vec()),
        Mode::TriangleStrip => Some(
            (2..indices.len())
                .flat_map(|i| {
                    // Every other triangle of a strip is reversed to keep the winding.
                    if i % 2 == 0 {
                        [indices[i - 2], indices[i - 1], indices[i]]
                    } else {
                        [indices[i - 1], indices[i - 2], indices[i]]
                    }
                })
                .collect(),
        ),
        Mode::TriangleFan => Some((2..indices.len()).flat_map(|i| [indices[0], indices[i - 1], indices[i]]).collect()),
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => None,
    }
}

/// Reads one primitive. `needs_tangents`: the material has a normal texture, read through UV set
/// `normal_uv`.
pub fn primitive(
    primitive: &gltf::Primitive<'_>,
    buffers: &[Vec<u8>],
    needs_tangents: Option<u32>,
    warnings: &mut Vec<String>,
) -> Result<Option<Mesh>, String> {
    let Some(position_accessor) = primitive.get(&gltf::Semantic::Positions) else {
        warnings.push("a primitive without POSITION was skipped".into());
        return Ok(None);
    };
    let vertex_count = position_accessor.count();
    let positions: Vec<[f32; 3]> =
        attribute(primitive, gltf::Semantic::Positions, buffers, vertex_count)?.expect("POSITION was found above");
    if let Some(bad) = positions.iter().position(|p| p.iter().any(|c| !c.is_finite())) {
        return Err(format!("POSITION {bad} is not finite (NaN or infinity)"));
    }
    let indices = match primitive.indices() {
        Some(accessor) => read_indices(&accessor, buffers)?,
        None => (0..vertex_count as u32).collect(),
    };
    if let Some(bad) = indices.iter().find(|&&i| i as usize >= vertex_count) {
        return Err(format!("index {bad} is out of range for {vertex_count} vertices"));
    }
    let Some(indices) = triangle_list(primitive.mode(), indices) else {
        warnings.push(format!("a {:?} primitive was skipped (only triangles are drawn)", primitive.mode()));
        return Ok(None);
    };

    let mut mesh = Mesh { positions: positions.into_iter().map(Vec3::from).collect(), indices, ..Default::default() };
    let finite = |v: &[f32]| v.iter().all(|c| c.is_finite());
    if let Some(n) = attribute::<3>(primitive, gltf::Semantic::Normals, buffers, vertex_count)? {
        mesh.normals =
            n.iter().map(|c| if finite(c) { Vec3::from(*c).normalize_or(Vec3::Z) } else { Vec3::Z }).collect();
    }
    if let Some(t) = attribute::<4>(primitive, gltf::Semantic::Tangents, buffers, vertex_count)? {
        mesh.tangents = t.into_iter().map(Vec4::from).collect();
    }
    if let Some(uv) = attribute::<2>(primitive, gltf::Semantic::TexCoords(0), buffers, vertex_count)? {
        mesh.uv0 = uv.into_iter().map(Vec2::from).collect();
    }
    if let Some(uv) = attribute::<2>(primitive, gltf::Semantic::TexCoords(1), buffers, vertex_count)? {
        mesh.uv1 = uv.into_iter().map(Vec2::from).collect();
    }
    if let Some(c) = attribute::<4>(primitive, gltf::Semantic::Colors(0), buffers, vertex_count)? {
        mesh.colors = c.into_iter().map(Vec4::from).collect();
    }
    read_skin_attributes(primitive, buffers, vertex_count, &mut mesh)?;
    read_morph_targets(primitive, buffers, vertex_count, &mut mesh)?;
    if mesh.normals.is_empty() {
        // glTF 2.0 §3.7.2.1: without normals, flat normals are used.
        mesh = mesh.unindexed();
        mesh.normals = mesh.face_normals();
    }
    if let Some(uv_set) = needs_tangents {
        if mesh.tangents.is_empty() {
            let has_uv = if uv_set == 0 { !mesh.uv0.is_empty() } else { !mesh.uv1.is_empty() };
            if has_uv {
                mesh = generate_tangents(mesh.unindexed(), uv_set);
            } else {
                warnings.push(
                    "a primitive whose normal map or anisotropy needs tangents has no texture coordinates; \
                     it is shaded with the interpolated normal and an arbitrary tangent"
                        .into(),
                );
            }
        }
    }
    Ok(Some(mesh))
}

/// JOINTS_n / WEIGHTS_n for n = 0, 1 (glTF 2.0 §3.7.3.3).
fn read_skin_attributes(
    primitive: &gltf::Primitive<'_>,
    buffers: &[Vec<u8>],
    vertex_count: usize,
    mesh: &mut Mesh,
) -> Result<(), String> {
    for set in 0..2u32 {
        let joints = attribute::<4>(primitive, gltf::Semantic::Joints(set), buffers, vertex_count)?;
        let weights = attribute::<4>(primitive, gltf::Semantic::Weights(set), buffers, vertex_count)?;
        let (Some(joints), Some(weights)) = (joints, weights) else { continue };
        if mesh.joints.is_empty() {
            mesh.joints = vec![[0; 8]; vertex_count];
            mesh.weights = vec![[0.0; 8]; vertex_count];
        }
        let base = 4 * set as usize;
        for (v, (j, w)) in joints.iter().zip(&weights).enumerate() {
            for c in 0..4 {
                if !(j[c] >= 0.0 && j[c] < 65536.0 && w[c].is_finite()) {
                    return Err(format!("JOINTS_{set}/WEIGHTS_{set} of vertex {v} are not valid"));
                }
                mesh.joints[v][base + c] = j[c] as u32;
                mesh.weights[v][base + c] = w[c];
            }
        }
    }
    Ok(())
}

/// Morph target deltas (POSITION, NORMAL, TANGENT; sparse accessors included).
fn read_morph_targets(
    primitive: &gltf::Primitive<'_>,
    buffers: &[Vec<u8>],
    vertex_count: usize,
    mesh: &mut Mesh,
) -> Result<(), String> {
    for (t, target) in primitive.morph_targets().enumerate() {
        let read = |accessor: Option<gltf::Accessor<'_>>| -> Result<Vec<Vec3>, String> {
            let Some(accessor) = accessor else { return Ok(Vec::new()) };
            let (values, n) = read_f32(&accessor, buffers)?;
            if accessor.count() != vertex_count || n != 3 {
                return Err(format!(
                    "morph target {t} has {} × {n} values for {vertex_count} vertices",
                    accessor.count()
                ));
            }
            if values.iter().any(|v| !v.is_finite()) {
                return Err(format!("morph target {t} has non-finite deltas"));
            }
            Ok(values.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect())
        };
        mesh.targets.push(crate::scene::mesh::MorphTarget {
            positions: read(target.positions())?,
            normals: read(target.normals())?,
            tangents: read(target.tangents())?,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use gltf::mesh::Mode;

    #[test]
    fn strips_and_fans_become_counter_clockwise_lists() {
        // Strip 0 1 2 3: triangles (0,1,2) and (2,1,3) — every second one reversed (glTF 2.0
        // §3.7.2.1 / the OpenGL strip rule) so all keep the first triangle's winding.
        assert_eq!(triangle_list(Mode::TriangleStrip, vec![0, 1, 2, 3]), Some(vec![0, 1, 2, 2, 1, 3]));
        // Fan 0 1 2 3: (0,1,2), (0,2,3).
        assert_eq!(triangle_list(Mode::TriangleFan, vec![0, 1, 2, 3]), Some(vec![0, 1, 2, 0, 2, 3]));
        // A trailing partial triangle of a list is dropped; points and lines are not drawn.
        assert_eq!(triangle_list(Mode::Triangles, vec![0, 1, 2, 3]), Some(vec![0, 1, 2]));
        assert_eq!(triangle_list(Mode::Lines, vec![0, 1]), None);
    }
}
