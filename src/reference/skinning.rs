//! Vertex deformation in f64 (glTF 2.0 §3.7.2.2 morph targets, then §3.7.3 skinning), the
//! oracle for `shaders/deform.comp`.

use glam::{DMat4, DVec3};

use crate::scene::Mesh;

/// Posed positions: p + Σ_t w_t Δp_t, then Σ_k weight_k · `joint[joint_k]` applied to it.
pub fn deform_positions(mesh: &Mesh, joints: Option<&[DMat4]>, weights: &[f64]) -> Vec<DVec3> {
    (0..mesh.positions.len())
        .map(|v| {
            let mut p = mesh.positions[v].as_dvec3();
            for (target, w) in mesh.targets.iter().zip(weights) {
                if let Some(d) = target.positions.get(v) {
                    p += *w * d.as_dvec3();
                }
            }
            match (joints, mesh.joints.get(v), mesh.weights.get(v)) {
                (Some(matrices), Some(j), Some(w)) => {
                    let mut m = DMat4::ZERO;
                    for k in 0..8 {
                        if w[k] != 0.0 {
                            m += matrices[j[k] as usize] * w[k] as f64;
                        }
                    }
                    m.transform_point3(p)
                }
                _ => p,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::mesh::MorphTarget;
    use glam::Vec3;

    #[test]
    fn half_weighted_target_and_two_joints() {
        let mesh = Mesh {
            positions: vec![Vec3::new(1.0, 0.0, 0.0)],
            targets: vec![MorphTarget { positions: vec![Vec3::new(0.0, 2.0, 0.0)], ..Default::default() }],
            joints: vec![[0, 1, 0, 0, 0, 0, 0, 0]],
            weights: vec![[0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]],
            ..Default::default()
        };
        let joints = [DMat4::IDENTITY, DMat4::from_translation(DVec3::new(0.0, 0.0, 4.0))];
        // Morph: (1, 1, 0); skin: half identity, half +4 z → (1, 1, 2).
        let p = deform_positions(&mesh, Some(&joints), &[0.5])[0];
        assert!((p - DVec3::new(1.0, 1.0, 2.0)).length() < 1e-12, "{p}");
    }
}
