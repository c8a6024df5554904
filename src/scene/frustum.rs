//! The view frustum as six planes, for culling draws on the CPU before any command is
//! recorded (a culled object costs no GPU work at all).

use glam::{Mat4, Vec3, Vec4};

use super::Aabb;

/// Planes whose positive side is inside, extracted from a view-projection matrix (Gribb &
/// Hartmann 2001, "Fast Extraction of Viewing Frustum Planes from the World-View-Projection
/// Matrix"), for Vulkan clip space with Glint's reverse-Z depth: −w ≤ x, y ≤ w and 0 ≤ z ≤ w.
/// With an infinite far plane the z ≥ 0 plane is (0, 0, 0, near) and never rejects anything.
#[derive(Clone, Copy, Debug)]
pub struct Frustum {
    planes: [Vec4; 6],
}

impl Frustum {
    /// The frustum of a world-to-clip view-projection matrix (Vulkan, reverse-Z); planes are left unnormalised.
    pub fn from_view_proj(m: Mat4) -> Self {
        let (r0, r1, r2, r3) = (m.row(0), m.row(1), m.row(2), m.row(3));
        Self { planes: [r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 - r2, r2] }
    }

    /// Whether any part of `aabb` may be inside: false only when the box lies entirely on the
    /// outer side of one plane (conservative near the frustum's edges and corners).
    pub fn intersects(&self, aabb: &Aabb) -> bool {
        if aabb.is_empty() {
            return false;
        }
        self.planes.iter().all(|plane| {
            let normal = plane.truncate();
            // The box corner farthest along the plane's normal.
            let corner = Vec3::select(normal.cmpge(Vec3::ZERO), aabb.max, aabb.min);
            normal.dot(corner) + plane.w >= 0.0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Camera;

    fn unit_box_at(center: Vec3) -> Aabb {
        Aabb { min: center - Vec3::splat(0.5), max: center + Vec3::splat(0.5) }
    }

    /// At the origin looking down −Z with a 60° vertical field of view, 16:9.
    fn frustum(far: Option<f32>) -> Frustum {
        let camera = Camera {
            eye: Vec3::ZERO,
            target: Vec3::NEG_Z,
            up: Vec3::Y,
            fov_y: 60f32.to_radians(),
            near: 0.1,
            far,
            orthographic: None,
        };
        Frustum::from_view_proj(camera.projection(16.0 / 9.0) * camera.view())
    }

    #[test]
    fn keeps_what_is_in_view_and_rejects_what_is_not() {
        let f = frustum(None);
        assert!(f.intersects(&unit_box_at(Vec3::new(0.0, 0.0, -5.0))), "straight ahead");
        assert!(f.intersects(&unit_box_at(Vec3::new(0.0, 0.0, -1e6))), "far away (no far plane)");
        assert!(!f.intersects(&unit_box_at(Vec3::new(0.0, 0.0, 5.0))), "behind");
        // tan 30° · 5 = 2.89 m half-height at 5 m: 4 m up is out, 3.1 m up (box reaching down
        // to 2.6 m) is partly in.
        assert!(!f.intersects(&unit_box_at(Vec3::new(0.0, 4.0, -5.0))), "above");
        assert!(f.intersects(&unit_box_at(Vec3::new(0.0, 3.1, -5.0))), "straddling the top edge");
        // Half-width 2.89 · 16/9 = 5.13 m at 5 m (5.64 m at the box's far face, 5.5 m).
        assert!(!f.intersects(&unit_box_at(Vec3::new(-6.5, 0.0, -5.0))), "left");
        assert!(f.intersects(&unit_box_at(Vec3::new(5.4, 0.0, -5.0))), "straddling the right edge");
        assert!(!f.intersects(&unit_box_at(Vec3::new(0.0, 0.0, 0.5))), "behind the near plane");
        assert!(!f.intersects(&Aabb::EMPTY), "empty bounds");
    }

    #[test]
    fn a_finite_far_plane_rejects_beyond_it() {
        let f = frustum(Some(100.0));
        assert!(f.intersects(&unit_box_at(Vec3::new(0.0, 0.0, -99.0))));
        assert!(!f.intersects(&unit_box_at(Vec3::new(0.0, 0.0, -102.0))));
    }
}
