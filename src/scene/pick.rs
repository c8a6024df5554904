//! Picking: the nearest scene surface along a ray (the viewer's double-click focus), by brute
//! force over world-space triangles — 50 k triangles take about a millisecond, well under a
//! frame, so no acceleration structure is kept.

use glam::Vec3;

use super::Scene;

/// The scene's triangles in world space.
#[derive(Clone, Debug, Default)]
pub struct Picker {
    triangles: Vec<[Vec3; 3]>,
}

impl Picker {
    /// Collects every instance's triangles in world space (rest pose: skinning and morphing are ignored).
    pub fn new(scene: &Scene) -> Self {
        let mut triangles = Vec::new();
        for instance in &scene.instances {
            let mesh = &scene.meshes[instance.mesh];
            let world: Vec<Vec3> = mesh.positions.iter().map(|p| instance.transform.transform_point3(*p)).collect();
            triangles.extend(mesh.indices.chunks_exact(3).map(|t| [0, 1, 2].map(|k| world[t[k] as usize])));
        }
        Self { triangles }
    }

    /// Distance along the unit `direction` to the nearest hit, either side facing.
    pub fn cast(&self, origin: Vec3, direction: Vec3) -> Option<f32> {
        self.triangles.iter().filter_map(|t| intersect(origin, direction, t)).min_by(f32::total_cmp)
    }
}

/// Möller–Trumbore ray/triangle intersection (JGT 1997).
fn intersect(origin: Vec3, direction: Vec3, [a, b, c]: &[Vec3; 3]) -> Option<f32> {
    let (e1, e2) = (*b - *a, *c - *a);
    let p = direction.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - *a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = direction.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0).then_some(t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::demo::single_sphere;
    use crate::Material;

    #[test]
    fn hits_the_unit_sphere_at_its_surface() {
        let picker = Picker::new(&single_sphere(Material::default(), vec![], 64));
        let t = picker.cast(Vec3::new(0.0, 0.0, 5.0), Vec3::NEG_Z).expect("hit");
        assert!((t - 4.0).abs() < 0.01, "{t}");
        assert!(picker.cast(Vec3::new(0.0, 2.0, 5.0), Vec3::NEG_Z).is_none(), "misses above the sphere");
    }
}
