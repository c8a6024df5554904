//! MikkTSpace tangents (the convention glTF normal maps are baked with, glTF 2.0 §3.7.2.1),
//! through the `mikktspace` crate.

use glam::{Vec2, Vec3, Vec4};

use super::mesh::Mesh;

struct Geometry<'a> {
    mesh: &'a Mesh,
    uvs: &'a [Vec2],
    tangents: Vec<Vec4>,
}

impl mikktspace::Geometry for Geometry<'_> {
    fn num_faces(&self) -> usize {
        self.mesh.indices.len() / 3
    }
    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }
    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.positions[self.mesh.indices[face * 3 + vert] as usize].to_array()
    }
    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.normals[self.mesh.indices[face * 3 + vert] as usize].to_array()
    }
    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        // MikkTSpace's bitangent follows increasing v, with v growing up the image (OpenGL
        // texture space); glTF's v grows down the image (§3.8.4.1) and its normal maps' green
        // points up it (§3.9.3). Flipping v hands MikkTSpace the orientation the maps were baked
        // in, so its sign comes out as glTF's (what Blender's glTF exporter does, too).
        let uv = self.uvs[self.mesh.indices[face * 3 + vert] as usize];
        [uv.x, 1.0 - uv.y]
    }
    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        let index = self.mesh.indices[face * 3 + vert] as usize;
        // glTF's bitangent is cross(normal, tangent.xyz) * w; MikkTSpace's sign uses the same
        // convention (for the flipped v of `tex_coord`).
        self.tangents[index] = Vec4::from(tangent);
    }
}

/// Fills `mesh.tangents` from UV set `uv_set`. The mesh should be unindexed so every face
/// corner can take its own tangent. Degenerate results fall back to an axis orthogonal to N.
pub fn generate_tangents(mut mesh: Mesh, uv_set: u32) -> Mesh {
    let uvs = if uv_set == 0 { mesh.uv0.clone() } else { mesh.uv1.clone() };
    let mut geometry =
        Geometry { mesh: &mesh, uvs: &uvs, tangents: vec![Vec4::new(1.0, 0.0, 0.0, 1.0); mesh.positions.len()] };
    let ok = mikktspace::generate_tangents(&mut geometry);
    let mut tangents = geometry.tangents;
    for (t, n) in tangents.iter_mut().zip(&mesh.normals) {
        let xyz = t.truncate();
        if !ok || !xyz.is_finite() || xyz.length_squared() < 1e-12 {
            let axis = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
            *t = n.cross(axis).normalize().extend(1.0);
        }
    }
    mesh.tangents = tangents;
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit quad in the XY plane facing +Z with the given corner UVs, tangents generated.
    fn quad_tangents(uvs: [Vec2; 4]) -> Vec<Vec4> {
        let mesh = Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            normals: vec![Vec3::Z; 4],
            uv0: uvs.to_vec(),
            indices: vec![0, 1, 2, 0, 2, 3],
            ..Default::default()
        }
        .unindexed();
        generate_tangents(mesh, 0).tangents
    }

    #[test]
    fn quad_in_xy_plane_gets_plus_x_tangent_and_green_up() {
        // u grows along +X and v along −Y (glTF UV origin top-left): tangent +X. A normal map's
        // green points up the image, towards decreasing v, i.e. +Y here, so the bitangent
        // cross(N, T)·w must be +Y and w = +1 for N = +Z (glTF 2.0 §3.9.3).
        let uvs = [Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 0.0)];
        for t in &quad_tangents(uvs) {
            assert!((t.truncate() - Vec3::X).length() < 1e-5, "{t:?}");
            assert_eq!(t.w, 1.0);
            let bitangent = Vec3::Z.cross(t.truncate()) * t.w;
            assert!((bitangent - Vec3::Y).length() < 1e-5, "{bitangent:?}");
        }
    }

    #[test]
    fn mirrored_u_flips_the_handedness() {
        // u grows along −X: tangent −X; green still points up the image (+Y), so w = −1.
        let uvs = [Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0), Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0)];
        for t in &quad_tangents(uvs) {
            assert!((t.truncate() + Vec3::X).length() < 1e-5, "{t:?}");
            assert_eq!(t.w, -1.0);
        }
    }
}
