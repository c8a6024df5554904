//! Where each light's shadow maps look: the light-space projection of every shadow-map layer.
//! Directional lights get cascades over the camera's view distance, split by the practical
//! scheme (Zhang et al. 2006, "Parallel-Split Shadow Maps": λ-blend of the logarithmic and
//! uniform splits), each fitted with the bounding sphere of its frustum slice and snapped to whole
//! texels in a light space that only rotates with the light, so the shadow stands still while the
//! camera moves (Valient 2008, "Stable Rendering of Cascaded Shadow Maps"). Spot lights get one
//! perspective map over the cone; point lights six 90° faces (+X, −X, +Y, −Y, +Z, −Z), chosen in
//! the shader by the major axis of the light-to-point vector. Conventional depth: 0 at the near
//! plane, 1 at the far plane; the maps are rendered without a viewport flip, so NDC (x, y) maps
//! to texture (u, v) = (x, y)·½ + ½ both when written and when read.

use glam::{Mat4, Vec3, Vec4};

use crate::scene::bounds::Aabb;
use crate::scene::camera::look_at_rh;
use crate::scene::{Camera, Light, LightKind};

/// World → view looking along `direction` from `eye` (right-handed, −Z forward).
fn look_to(eye: Vec3, direction: Vec3, up: Vec3) -> Mat4 {
    look_at_rh(eye, eye + direction, up)
}

/// Orthographic projection of the view-space box x ∈ [l, r], y ∈ [b, t], −z ∈ [n, f] onto
/// x, y ∈ [−1, 1] and depth [0, 1] (0 at n), as Vulkan clips.
fn orthographic(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    Mat4::from_cols(
        Vec4::new(2.0 / (r - l), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 / (t - b), 0.0, 0.0),
        Vec4::new(0.0, 0.0, -1.0 / (f - n), 0.0),
        Vec4::new(-(r + l) / (r - l), -(t + b) / (t - b), -n / (f - n), 1.0),
    )
}

/// Perspective projection (vertical field of view `fov`, square) with depth 0 at `n` and 1 at `f`.
fn perspective_square(fov: f32, n: f32, f: f32) -> Mat4 {
    let g = 1.0 / (fov * 0.5).tan();
    Mat4::from_cols(
        Vec4::new(g, 0.0, 0.0, 0.0),
        Vec4::new(0.0, g, 0.0, 0.0),
        Vec4::new(0.0, 0.0, f / (n - f), -1.0),
        Vec4::new(0.0, 0.0, n * f / (n - f), 0.0),
    )
}

/// Cascades of a directional light.
pub const CASCADES: usize = 4;
/// λ of the practical split: 0 uniform, 1 logarithmic.
pub const SPLIT_LAMBDA: f32 = 0.6;

/// One shadow-map layer: its world → clip matrix and the world size of one of its texels (per
/// unit of distance from the light for perspective layers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowView {
    pub view_proj: Mat4,
    pub texel: f32,
    pub perspective: bool,
}

/// The camera-space far ends of `count` cascades over [near, far].
pub fn practical_splits(near: f32, far: f32, count: usize, lambda: f32) -> Vec<f32> {
    (1..=count)
        .map(|i| {
            let t = i as f32 / count as f32;
            let log = near * (far / near).powf(t);
            let uniform = near + (far - near) * t;
            lambda * log + (1.0 - lambda) * uniform
        })
        .collect()
}

fn corners(bounds: &Aabb) -> [Vec3; 8] {
    let (a, b) = (bounds.min, bounds.max);
    [
        Vec3::new(a.x, a.y, a.z),
        Vec3::new(b.x, a.y, a.z),
        Vec3::new(a.x, b.y, a.z),
        Vec3::new(b.x, b.y, a.z),
        Vec3::new(a.x, a.y, b.z),
        Vec3::new(b.x, a.y, b.z),
        Vec3::new(a.x, b.y, b.z),
        Vec3::new(b.x, b.y, b.z),
    ]
}

/// A rotation from world space into a frame whose −Z is `direction` (no translation).
fn light_rotation(direction: Vec3) -> Mat4 {
    let up = if direction.y.abs() > 0.99 { Vec3::X } else { Vec3::Y };
    look_to(Vec3::ZERO, direction, up)
}

/// The camera's view distance the cascades cover: to the farthest point of the scene's bounds
/// in front of the camera (at least twice the near plane).
pub fn shadow_distance(camera: &Camera, scene: &Aabb) -> f32 {
    let forward = (camera.target - camera.eye).normalize_or(Vec3::NEG_Z);
    let farthest = corners(scene).iter().map(|c| (*c - camera.eye).dot(forward)).fold(0.0f32, f32::max);
    let far = camera.far.map_or(farthest, |f| farthest.min(f));
    far.max(camera.near * 2.0)
}

/// The cascades of a directional light travelling along `direction`: their views and the
/// camera-space far end of each.
pub fn directional_cascades(
    direction: Vec3,
    camera: &Camera,
    aspect: f32,
    scene: &Aabb,
    size: u32,
) -> (Vec<ShadowView>, Vec<f32>) {
    let near = camera.near;
    let far = shadow_distance(camera, scene);
    let splits = practical_splits(near, far, CASCADES, SPLIT_LAMBDA);
    let forward = (camera.target - camera.eye).normalize_or(Vec3::NEG_Z);
    let rotation = light_rotation(direction.normalize_or(Vec3::NEG_Y));
    let scene_ls: Vec<Vec3> = corners(scene).iter().map(|c| rotation.transform_point3(*c)).collect();
    // The whole scene in depth, so that casters outside the slice still cast into it.
    let z_near = scene_ls.iter().map(|p| -p.z).fold(f32::INFINITY, f32::min);
    let z_far = scene_ls.iter().map(|p| -p.z).fold(f32::NEG_INFINITY, f32::max);
    let margin = (z_far - z_near).max(1e-3) * 0.01;
    let mut views = Vec::with_capacity(CASCADES);
    let mut start = near;
    for &end in &splits {
        // Bounding sphere of the slice [start, end]: centre on the view axis where the near and
        // far corners are equidistant, c = (n + f)/2 · (1 + k²), k the corners' lateral slope.
        let k2 = match camera.orthographic {
            Some(mag) => 0.0 + (mag.length() / end.max(1e-6)).powi(2),
            None => {
                let t = (camera.fov_y * 0.5).tan();
                t * t * (1.0 + aspect * aspect)
            }
        };
        let c = ((start + end) * 0.5 * (1.0 + k2)).min(end);
        let radius = ((end - c).powi(2) + end * end * k2).sqrt();
        // Quantised upwards so that small changes of the view distance leave it alone.
        let step = 2f32.powf(radius.log2().floor()) / 16.0;
        let radius = (radius / step).ceil() * step;
        let center_ls = rotation.transform_point3(camera.eye + forward * c);
        let texel = 2.0 * radius / size as f32;
        let snapped = Vec3::new((center_ls.x / texel).floor() * texel, (center_ls.y / texel).floor() * texel, 0.0);
        let projection = orthographic(
            snapped.x - radius,
            snapped.x + radius,
            snapped.y - radius,
            snapped.y + radius,
            z_near - margin,
            z_far + margin,
        );
        views.push(ShadowView { view_proj: projection * rotation, texel, perspective: false });
        start = end;
    }
    (views, splits)
}

/// Near and far distances from `position` covering the scene (or the light's range).
fn depth_range(position: Vec3, range: Option<f32>, scene: &Aabb) -> (f32, f32) {
    let farthest = corners(scene).iter().map(|c| c.distance(position)).fold(0.0f32, f32::max);
    let far = range.map_or(farthest, |r| r.min(farthest)).max(1e-2) * 1.01;
    let nearest = (position.clamp(scene.min, scene.max) - position).length();
    let near = (nearest * 0.9).clamp(far * 1e-4, far * 0.5).max(1e-4);
    (near, far)
}

fn perspective(eye: Vec3, direction: Vec3, fov: f32, (near, far): (f32, f32), size: u32) -> ShadowView {
    let up = if direction.y.abs() > 0.99 { Vec3::X } else { Vec3::Y };
    let view = look_to(eye, direction, up);
    let projection = perspective_square(fov, near, far);
    ShadowView { view_proj: projection * view, texel: 2.0 * (fov * 0.5).tan() / size as f32, perspective: true }
}

/// A spot light's map: the outer cone and two texels of filter margin.
pub fn spot_view(light: &Light, scene: &Aabb, size: u32) -> ShadowView {
    let outer = match light.kind {
        LightKind::Spot { outer_cone, .. } => outer_cone,
        _ => std::f32::consts::FRAC_PI_4,
    };
    let margin = 2.0 * (4.0 / size as f32).atan();
    let fov = (2.0 * outer + margin).clamp(0.01, 170f32.to_radians());
    perspective(light.position, light.direction, fov, depth_range(light.position, light.range, scene), size)
}

/// Directions and up vectors of a point light's faces, in layer order.
pub const POINT_FACES: [(Vec3, Vec3); 6] = [
    (Vec3::X, Vec3::NEG_Y),
    (Vec3::NEG_X, Vec3::NEG_Y),
    (Vec3::Y, Vec3::Z),
    (Vec3::NEG_Y, Vec3::NEG_Z),
    (Vec3::Z, Vec3::NEG_Y),
    (Vec3::NEG_Z, Vec3::NEG_Y),
];

/// A point light's six faces, each a little wider than 90° so that the filter's taps at a face's
/// edge stay inside it.
pub fn point_views(light: &Light, scene: &Aabb, size: u32) -> [ShadowView; 6] {
    let range = depth_range(light.position, light.range, scene);
    let fov = 2.0 * (1.0 + 4.0 / size as f32).atan();
    POINT_FACES.map(|(direction, up)| {
        let view = look_to(light.position, direction, up);
        let projection = perspective_square(fov, range.0, range.1);
        ShadowView { view_proj: projection * view, texel: 2.0 * (fov * 0.5).tan() / size as f32, perspective: true }
    })
}

/// The contact-shadow ground under the scene: its plane (height, centre x, z, half extent;
/// 1.5× the scene's larger horizontal half-size) and the orthographic map that looks straight
/// down over it.
pub fn ground_view(scene: &Aabb, map_size: u32) -> ([f32; 4], ShadowView) {
    let size = scene.size();
    let center = scene.center();
    let half = 0.75 * size.x.max(size.z).max(size.y * 0.5).max(1e-3);
    let height = scene.min.y;
    let rotation = light_rotation(Vec3::NEG_Y);
    let c = rotation.transform_point3(Vec3::new(center.x, height, center.z));
    let top = scene.max.y + size.y * 0.05 + 1e-3;
    // Looking down −Y from above the scene: view-space −z is the distance below `top`.
    let depth = |y: f32| top - y;
    let projection = orthographic(c.x - half, c.x + half, c.y - half, c.y + half, 0.0, depth(height) * 1.05 + 1e-3);
    let eye_shift = Mat4::from_translation(Vec3::new(0.0, 0.0, -top_in_light(&rotation, top)));
    let view_proj = projection * eye_shift * rotation;
    (
        [height, center.x, center.z, half],
        ShadowView { view_proj, texel: 2.0 * half / map_size as f32, perspective: false },
    )
}

/// The light-space z of the plane y = `top` (the rotation maps −Y to −Z).
fn top_in_light(rotation: &Mat4, top: f32) -> f32 {
    rotation.transform_point3(Vec3::new(0.0, top, 0.0)).z
}

/// Where `point` lands in `view`: (u, v, depth) with u, v ∈ [0, 1] inside the map.
#[cfg(test)]
pub fn project(view: &ShadowView, point: Vec3) -> Vec3 {
    let clip = view.view_proj * Vec4::new(point.x, point.y, point.z, 1.0);
    let ndc = clip.truncate() / clip.w;
    Vec3::new(ndc.x * 0.5 + 0.5, ndc.y * 0.5 + 0.5, ndc.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> Aabb {
        Aabb { min: Vec3::new(-10.0, 0.0, -10.0), max: Vec3::new(10.0, 3.0, 10.0) }
    }

    #[test]
    fn splits_blend_logarithmic_and_uniform_and_end_at_far() {
        let s = practical_splits(0.1, 100.0, 4, 0.5);
        assert!((s[3] - 100.0).abs() < 1e-3);
        assert!(s.windows(2).all(|w| w[0] < w[1]), "{s:?}");
        let log = practical_splits(0.1, 100.0, 4, 1.0);
        assert!((log[1] - (0.1f32 * 1000f32.sqrt())).abs() < 1e-3, "{log:?}");
    }

    #[test]
    fn cascades_contain_their_slice_and_stay_on_the_texel_grid_as_the_camera_moves() {
        let camera = Camera::look_at(Vec3::new(0.0, 1.7, 8.0), Vec3::new(0.0, 1.0, 0.0), 50f32.to_radians());
        let light = Vec3::new(-0.3, -1.0, -0.4).normalize();
        let (views, splits) = directional_cascades(light, &camera, 16.0 / 9.0, &scene(), 1024);
        assert_eq!((views.len(), splits.len()), (CASCADES, CASCADES));
        // A point on the view axis in each slice projects inside its cascade.
        let forward = (camera.target - camera.eye).normalize();
        let mut start = camera.near;
        for (view, end) in views.iter().zip(&splits) {
            let p = project(view, camera.eye + forward * (start + end) * 0.5);
            assert!((0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y) && (0.0..=1.0).contains(&p.z), "{p}");
            start = *end;
        }
        // A sub-texel camera move shifts every cascade by whole texels (or not at all): a fixed
        // world point lands on the same texel fraction.
        let moved = Camera {
            eye: camera.eye + Vec3::new(0.003, 0.0, 0.002),
            target: camera.target + Vec3::new(0.003, 0.0, 0.002),
            ..camera
        };
        let (after, _) = directional_cascades(light, &moved, 16.0 / 9.0, &scene(), 1024);
        let point = Vec3::new(1.3, 0.2, -2.1);
        for (a, b) in views.iter().zip(&after) {
            let (pa, pb) = (project(a, point) * 1024.0, project(b, point) * 1024.0);
            let frac = |v: f32| v - v.floor();
            assert!((frac(pa.x) - frac(pb.x)).abs() < 1e-2 && (frac(pa.y) - frac(pb.y)).abs() < 1e-2, "{pa} {pb}");
            assert!((a.texel - b.texel).abs() < 1e-6, "the cascade's size changed");
        }
    }

    #[test]
    fn point_faces_cover_every_direction_and_spot_maps_cover_the_cone() {
        let light = Light::point(Vec3::new(0.0, 2.0, 0.0), Vec3::ONE, 10.0, None);
        let faces = point_views(&light, &scene(), 512);
        for d in [Vec3::X, Vec3::NEG_X, Vec3::Y, Vec3::NEG_Y, Vec3::Z, Vec3::NEG_Z, Vec3::new(0.5, -0.3, 0.8)] {
            let d = d.normalize();
            let axis = d.abs().max_element();
            let face = if d.x.abs() == axis {
                if d.x > 0.0 {
                    0
                } else {
                    1
                }
            } else if d.y.abs() == axis {
                if d.y > 0.0 {
                    2
                } else {
                    3
                }
            } else if d.z > 0.0 {
                4
            } else {
                5
            };
            let p = project(&faces[face], light.position + d * 3.0);
            assert!((0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y) && (0.0..=1.0).contains(&p.z), "{d}: {p}");
        }
        let spot = Light::spot(Vec3::new(0.0, 5.0, 0.0), Vec3::NEG_Y, Vec3::ONE, 10.0, None, 0.2, 0.4);
        let view = spot_view(&spot, &scene(), 512);
        let edge = Vec3::new(0.4f32.tan() * 4.0, 1.0, 0.0);
        let p = project(&view, edge);
        assert!((0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y), "{p}");
    }

    #[test]
    fn a_point_light_face_sees_the_caster_nearer_than_the_receiver() {
        let scene = Aabb { min: Vec3::new(-3.0, 0.0, -3.0), max: Vec3::new(3.0, 1.5, 3.0) };
        let light = Light::point(Vec3::new(-0.7, 2.4, 0.5), Vec3::ONE, 15.0, None);
        let faces = point_views(&light, &scene, 1024);
        let ground = Vec3::new(0.3, 0.0, -0.2);
        let d = ground - light.position;
        let toward_ball = light.position + d * 0.6;
        let (g, b) = (project(&faces[3], ground), project(&faces[3], toward_ball));
        assert!((0.0..=1.0).contains(&g.z) && (0.0..=1.0).contains(&b.z), "{g} {b}");
        assert!((g.truncate() - b.truncate()).length() < 1e-4, "one ray, one texel: {g} {b}");
        assert!(b.z < g.z, "the nearer point has the smaller depth: {g} {b}");
    }
}
