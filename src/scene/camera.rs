//! Cameras and DESIGN.md's orbit convention.

use glam::{Mat4, Vec3, Vec4};

use super::bounds::Aabb;

/// A perspective camera looking from `eye` at `target`, +Y up, vertical field of view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Camera position, world space.
    pub eye: Vec3,
    /// The world-space point the camera looks at.
    pub target: Vec3,
    /// World-space up hint (+Y for orbit cameras; a glTF camera's own +Y).
    pub up: Vec3,
    /// Vertical field of view in radians (perspective).
    pub fov_y: f32,
    /// Near plane distance.
    pub near: f32,
    /// Far plane distance; `None` is an infinite (reverse-Z) perspective.
    pub far: Option<f32>,
    /// Orthographic half-extents (glTF xmag, ymag) instead of a perspective projection.
    pub orthographic: Option<glam::Vec2>,
}

/// Orbit angles in DESIGN.md's convention: θ = azimuth about +Y measured from +Z towards +X,
/// φ = polar angle from +Y, both in degrees.
pub fn orbit_direction(theta_deg: f32, phi_deg: f32) -> Vec3 {
    let (theta, phi) = (theta_deg.to_radians(), phi_deg.to_radians());
    Vec3::new(phi.sin() * theta.sin(), phi.cos(), phi.sin() * theta.cos())
}

impl Camera {
    /// eye = target + radius·(sin φ sin θ, cos φ, sin φ cos θ).
    pub fn orbit(target: Vec3, theta_deg: f32, phi_deg: f32, radius: f32, fov_y: f32) -> Self {
        let eye = target + radius * orbit_direction(theta_deg, phi_deg);
        Self { eye, target, up: Vec3::Y, fov_y, near: (radius * 1e-3).max(1e-4), far: None, orthographic: None }
    }

    /// A perspective camera at `eye` looking at `target`, +Y up, near plane at 1/1000 of their distance.
    pub fn look_at(eye: Vec3, target: Vec3, fov_y: f32) -> Self {
        let distance = eye.distance(target);
        Self { eye, target, up: Vec3::Y, fov_y, near: (distance * 1e-3).max(1e-4), far: None, orthographic: None }
    }

    /// The camera on the orbit ray (θ, φ) around the box centre at the smallest distance at which
    /// the whole box is inside the view frustum, plus a 5 % margin on each side.
    pub fn framing(bounds: &Aabb, theta_deg: f32, phi_deg: f32, fov_y: f32, aspect: f32) -> Self {
        let center = bounds.center();
        let direction = orbit_direction(theta_deg, phi_deg);
        let tan_y = (fov_y * 0.5).tan() / 1.05;
        let tan_x = tan_y * aspect;
        // Express the corners in the camera basis; each corner constrains the distance d along
        // `direction` so that |x| ≤ (d − z)·tan_x and |y| ≤ (d − z)·tan_y.
        let view = look_at_rh(center + direction, center, up_for(direction));
        let mut distance: f32 = 0.0;
        for i in 0..8 {
            let corner = Vec3::new(
                if i & 1 == 0 { bounds.min.x } else { bounds.max.x },
                if i & 2 == 0 { bounds.min.y } else { bounds.max.y },
                if i & 4 == 0 { bounds.min.z } else { bounds.max.z },
            );
            // In view space the camera sits at +1 along its own z; shift so the centre is at 0.
            let p = view.transform_point3(corner) + Vec3::Z;
            distance = distance.max(p.z + p.x.abs() / tan_x).max(p.z + p.y.abs() / tan_y);
        }
        let radius = if distance > 0.0 { distance } else { 1.0 };
        Self::orbit(center, theta_deg, phi_deg, radius, fov_y)
    }

    /// World-to-view matrix (right-handed, looking down −Z); picks another up vector when `up` is parallel to the view.
    pub fn view(&self) -> Mat4 {
        let forward = (self.target - self.eye).normalize_or(Vec3::NEG_Z);
        let up = if forward.cross(self.up).length_squared() > 1e-8 { self.up } else { up_for(-forward) };
        look_at_rh(self.eye, self.target, up)
    }

    /// Reverse-Z projection, depth 1 at the near plane: perspective with an infinite far plane
    /// (depth 0 at infinity) or a finite `far` (depth 0 there), or orthographic with `far`.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        // Right-handed view space (camera looks down −Z), Vulkan depth range [0, 1]: clip
        // z = near and w = −z_view, so depth = near / distance. Y stays up; the viewport flips it.
        if let Some(mag) = self.orthographic {
            // Reverse-Z orthographic: depth 1 at near, 0 at far.
            let far = self.far.unwrap_or(self.near + 1000.0);
            let depth_scale = 1.0 / (far - self.near);
            return Mat4::from_cols(
                Vec4::new(1.0 / mag.x, 0.0, 0.0, 0.0),
                Vec4::new(0.0, 1.0 / mag.y, 0.0, 0.0),
                Vec4::new(0.0, 0.0, depth_scale, 0.0),
                Vec4::new(0.0, 0.0, far * depth_scale, 1.0),
            );
        }
        let f = 1.0 / (self.fov_y * 0.5).tan();
        if let Some(far) = self.far {
            // Finite reverse-Z: depth = near·(far − d) / (d·(far − near)) for view distance d.
            let a = self.near / (far - self.near);
            return Mat4::from_cols(
                Vec4::new(f / aspect, 0.0, 0.0, 0.0),
                Vec4::new(0.0, f, 0.0, 0.0),
                Vec4::new(0.0, 0.0, a, -1.0),
                Vec4::new(0.0, 0.0, far * a, 0.0),
            );
        }
        Mat4::from_cols(
            Vec4::new(f / aspect, 0.0, 0.0, 0.0),
            Vec4::new(0.0, f, 0.0, 0.0),
            Vec4::new(0.0, 0.0, 0.0, -1.0),
            Vec4::new(0.0, 0.0, self.near, 0.0),
        )
    }
}

/// Right-handed world-to-view transform: the camera at `eye` looks down its −Z axis at
/// `target`, with +Y towards `up`.
pub fn look_at_rh(eye: Vec3, target: Vec3, up: Vec3) -> Mat4 {
    let f = (target - eye).normalize();
    let s = f.cross(up).normalize();
    let u = s.cross(f);
    Mat4::from_cols(
        Vec4::new(s.x, u.x, -f.x, 0.0),
        Vec4::new(s.y, u.y, -f.y, 0.0),
        Vec4::new(s.z, u.z, -f.z, 0.0),
        Vec4::new(-s.dot(eye), -u.dot(eye), f.dot(eye), 1.0),
    )
}

/// +Y, unless the view direction is (nearly) vertical, where +Y is degenerate and the camera
/// uses −Z (looking down) or +Z (looking up) as its up vector.
fn up_for(eye_direction: Vec3) -> Vec3 {
    if eye_direction.normalize().dot(Vec3::Y).abs() > 0.9999 {
        if eye_direction.y > 0.0 {
            Vec3::NEG_Z
        } else {
            Vec3::Z
        }
    } else {
        Vec3::Y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_follows_design_convention() {
        // θ = 90° (towards +X), φ = 90° (horizon): eye on +X.
        let cam = Camera::orbit(Vec3::ZERO, 90.0, 90.0, 2.0, 1.0);
        assert!((cam.eye - Vec3::new(2.0, 0.0, 0.0)).length() < 1e-5);
        // θ = 0: eye on +Z; φ = 0: straight above.
        assert!((orbit_direction(0.0, 90.0) - Vec3::Z).length() < 1e-6);
        assert!((orbit_direction(37.0, 0.0) - Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn framing_keeps_every_corner_on_screen() {
        let bounds = Aabb { min: Vec3::new(-3.0, -1.0, -0.5), max: Vec3::new(3.0, 2.0, 0.5) };
        for (theta, phi) in [(0.0, 90.0), (30.0, 60.0), (200.0, 120.0)] {
            let cam = Camera::framing(&bounds, theta, phi, 45f32.to_radians(), 16.0 / 9.0);
            let clip = cam.projection(16.0 / 9.0) * cam.view();
            let mut max_ndc: f32 = 0.0;
            for i in 0..8 {
                let c = Vec3::new(
                    if i & 1 == 0 { bounds.min.x } else { bounds.max.x },
                    if i & 2 == 0 { bounds.min.y } else { bounds.max.y },
                    if i & 4 == 0 { bounds.min.z } else { bounds.max.z },
                );
                let p = clip.project_point3(c);
                max_ndc = max_ndc.max(p.x.abs()).max(p.y.abs());
            }
            assert!(max_ndc <= 1.0 / 1.05 + 1e-4, "corner outside frame: {max_ndc}");
            assert!(max_ndc > 0.9 / 1.05, "framing too loose: {max_ndc}");
        }
    }
}
