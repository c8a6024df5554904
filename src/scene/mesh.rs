//! Triangle geometry on the CPU, and the procedural UV sphere.

use glam::{Vec2, Vec3, Vec4};

use super::bounds::Aabb;

/// One indexed triangle list (counter-clockwise front faces). Every attribute vector is either
/// empty (absent) or as long as `positions`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions in the mesh's own space (POSITION).
    pub positions: Vec<Vec3>,
    /// Unit vertex normals (NORMAL).
    pub normals: Vec<Vec3>,
    /// xyz tangent, w = bitangent sign (glTF TANGENT).
    pub tangents: Vec<Vec4>,
    /// First texture coordinate set (TEXCOORD_0).
    pub uv0: Vec<Vec2>,
    /// Second texture coordinate set (TEXCOORD_1).
    pub uv1: Vec<Vec2>,
    /// Linear RGBA vertex colour (COLOR_0).
    pub colors: Vec<Vec4>,
    /// Skinning: joint indices into the instance's skin and their weights, JOINTS_0/WEIGHTS_0
    /// then JOINTS_1/WEIGHTS_1 (eight influences; unused ones have weight 0).
    pub joints: Vec<[u32; 8]>,
    /// Skinning weights for the influences in `joints`, slot for slot.
    pub weights: Vec<[f32; 8]>,
    /// Morph targets (glTF 2.0 §3.7.2.2): per-vertex deltas, each list empty or full length.
    pub targets: Vec<MorphTarget>,
    /// Triangle list: three indices into the vertex attributes per triangle.
    pub indices: Vec<u32>,
}

/// A morph target: per-vertex displacements, added scaled by the target's weight (glTF 2.0 §3.7.2.2).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MorphTarget {
    /// Position displacements.
    pub positions: Vec<Vec3>,
    /// Normal displacements.
    pub normals: Vec<Vec3>,
    /// Tangent displacements (xyz only; the handedness sign is not morphed).
    pub tangents: Vec<Vec3>,
}

impl Mesh {
    /// Whether drawing it needs the deformation pre-pass (skin or morph targets).
    pub fn is_deformable(&self) -> bool {
        !self.joints.is_empty() || !self.targets.is_empty()
    }
}

impl Mesh {
    /// A UV sphere centred at the origin. `segments` around the equator, `rings` from pole to
    /// pole; normals are the exact sphere normals at the vertices.
    ///
    /// Tessellation: a chord of angle 2π/segments on a sphere of projected radius r pixels
    /// deviates from the silhouette by r(1 − cos(π/segments)); 128 segments keep that under
    /// 0.1 px for spheres up to 300 px in radius, so faceting is invisible at 1280×720.
    pub fn uv_sphere(radius: f32, segments: u32, rings: u32) -> Self {
        assert!(segments >= 3 && rings >= 2, "a sphere needs at least 3 segments and 2 rings");
        let mut mesh = Mesh::default();
        for ring in 0..=rings {
            let v = ring as f32 / rings as f32;
            let phi = v * std::f32::consts::PI; // polar angle from +Y
            for segment in 0..=segments {
                let u = segment as f32 / segments as f32;
                let theta = u * std::f32::consts::TAU; // azimuth from +Z towards +X
                let normal = Vec3::new(phi.sin() * theta.sin(), phi.cos(), phi.sin() * theta.cos());
                mesh.positions.push(normal * radius);
                mesh.normals.push(normal);
                mesh.uv0.push(Vec2::new(u, v));
            }
        }
        let row = segments + 1;
        for ring in 0..rings {
            for segment in 0..segments {
                let a = ring * row + segment; // upper left
                let b = a + row; // lower left
                                 // Counter-clockwise seen from outside: upper-left, lower-left, lower-right, …
                if ring != 0 {
                    mesh.indices.extend_from_slice(&[a, b, a + 1]);
                }
                if ring != rings - 1 {
                    mesh.indices.extend_from_slice(&[a + 1, b, b + 1]);
                }
            }
        }
        mesh
    }

    /// The same triangles with three private vertices each (indices 0, 1, 2, …), so that
    /// per-face attributes (flat normals, split tangents) can be assigned.
    pub fn unindexed(&self) -> Self {
        fn expand<T: Copy>(v: &[T], indices: &[u32]) -> Vec<T> {
            if v.is_empty() {
                Vec::new()
            } else {
                indices.iter().map(|&i| v[i as usize]).collect()
            }
        }
        Self {
            positions: expand(&self.positions, &self.indices),
            normals: expand(&self.normals, &self.indices),
            tangents: expand(&self.tangents, &self.indices),
            uv0: expand(&self.uv0, &self.indices),
            uv1: expand(&self.uv1, &self.indices),
            colors: expand(&self.colors, &self.indices),
            joints: expand(&self.joints, &self.indices),
            weights: expand(&self.weights, &self.indices),
            targets: self
                .targets
                .iter()
                .map(|t| MorphTarget {
                    positions: expand(&t.positions, &self.indices),
                    normals: expand(&t.normals, &self.indices),
                    tangents: expand(&t.tangents, &self.indices),
                })
                .collect(),
            indices: (0..self.indices.len() as u32).collect(),
        }
    }

    /// Per-vertex face normals of an unindexed mesh (counter-clockwise winding).
    pub fn face_normals(&self) -> Vec<Vec3> {
        self.indices
            .chunks_exact(3)
            .flat_map(|t| {
                let [a, b, c] = [0, 1, 2].map(|i| self.positions[t[i] as usize]);
                let n = (b - a).cross(c - a).normalize_or(Vec3::Z);
                [n, n, n]
            })
            .collect()
    }

    /// Bounds of the rest-pose positions in the mesh's own space (before skinning or morphing).
    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(self.positions.iter().copied())
    }

    /// Number of triangles: a third of the index count.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_faces_point_outwards() {
        let mesh = Mesh::uv_sphere(2.0, 16, 8);
        for tri in mesh.indices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|i| mesh.positions[tri[i] as usize]);
            let face_normal = (b - a).cross(c - a);
            assert!(face_normal.length() > 0.0, "no degenerate triangles");
            assert!(face_normal.dot(a + b + c) > 0.0, "triangle {tri:?} faces inwards");
        }
        assert!(mesh.positions.iter().all(|p| (p.length() - 2.0).abs() < 1e-5));
        assert_eq!(mesh.triangle_count(), 16 * (8 - 1) * 2);
    }
}
