//! Ambient occlusion in f64: the cosine-weighted visibility of the hemisphere about a surface
//! point within a radius, by stratified rays against the shadow ray caster's objects, and the
//! closed form of a point on a floor in front of a wall that checks it.
//!
//! Visibility V(p) = (1/π) ∫ (n·ω) · (1 − o(t(ω))) dω, where t(ω) is the distance to the first
//! object along ω and o the occlusion an object at that distance counts: 1 within
//! `fade_start · radius`, falling linearly to 0 at `radius` (as the GPU's fade), none beyond.

use glam::DVec3;

use super::shadows::{intersect, trace_pixels, Object};
use crate::scene::Camera;

/// How much an object met at distance `t` occludes.
fn occlusion_at(t: f64, radius: f64, fade_start: f64) -> f64 {
    if fade_start >= 1.0 {
        return if t < radius { 1.0 } else { 0.0 };
    }
    ((1.0 - t / radius) / (1.0 - fade_start)).clamp(0.0, 1.0)
}

/// V(p) by `strata`² cosine-distributed rays (Malley's method: uniform points on the unit disk,
/// stratified in r² and angle, lifted onto the hemisphere).
pub fn visibility(
    objects: &[Object],
    position: DVec3,
    normal: DVec3,
    radius: f64,
    fade_start: f64,
    strata: u32,
) -> f64 {
    let a = if normal.y.abs() < 0.9 { DVec3::Y } else { DVec3::X };
    let t1 = normal.cross(a).normalize();
    let t2 = normal.cross(t1);
    let origin = position + normal * 1e-9 * (1.0 + position.length());
    let mut open = 0.0;
    for i in 0..strata {
        for j in 0..strata {
            let r2 = (i as f64 + 0.5) / strata as f64;
            let phi = (j as f64 + 0.5) / strata as f64 * std::f64::consts::TAU;
            let r = r2.sqrt();
            let d = t1 * (r * phi.cos()) + t2 * (r * phi.sin()) + normal * (1.0 - r2).sqrt();
            let occluded = intersect(objects, origin, d).map_or(0.0, |(_, t, _)| occlusion_at(t, radius, fade_start));
            open += 1.0 - occluded;
        }
    }
    open / (strata * strata) as f64
}

/// The visibility of a point on an infinite floor at `distance` from an infinite wall standing
/// on it, within `radius` (hard cutoff): the wall hides the directions whose disk projection
/// reaches past distance/radius towards it, a circular segment of the unit disk.
pub fn floor_by_wall(distance: f64, radius: f64) -> f64 {
    let k = (distance / radius).clamp(0.0, 1.0);
    1.0 - (k.acos() - k * (1.0 - k * k).sqrt()) / std::f64::consts::PI
}

/// One pixel of `render`: which object it shows, where, and that point's visibility.
#[derive(Clone, Copy, Debug)]
pub struct OccludedPixel {
    pub object: usize,
    pub position: DVec3,
    pub visibility: f64,
}

/// The scene seen through each pixel centre (`None`: background) and the visibility of each
/// point seen.
pub fn render(
    objects: &[Object],
    camera: &Camera,
    size: (u32, u32),
    radius: f64,
    fade_start: f64,
    strata: u32,
) -> Vec<Option<OccludedPixel>> {
    trace_pixels(objects, camera, size, |object, position, normal, _| OccludedPixel {
        object,
        position,
        visibility: visibility(objects, position, normal, radius, fade_start, strata),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::shadows::Shape;
    use crate::scene::Material;
    use glam::Vec3;

    fn floor_and_wall() -> Vec<Object> {
        let material = Material::new("grey", Vec3::splat(0.5), 0.0, 0.5);
        vec![
            Object {
                shape: Shape::Tile { center: DVec3::ZERO, half: 50.0, checker: None },
                material: material.clone(),
            },
            Object {
                shape: Shape::Cuboid { min: DVec3::new(-50.0, 0.0, -51.0), max: DVec3::new(50.0, 50.0, -1.0) },
                material,
            },
        ]
    }

    #[test]
    fn the_ray_cast_floor_in_front_of_a_wall_matches_the_closed_form() {
        let objects = floor_and_wall();
        for distance in [0.01, 0.1, 0.25, 0.5, 0.75, 0.99, 1.5] {
            let p = DVec3::new(0.3, 0.0, -1.0 + distance);
            let cast = visibility(&objects, p, DVec3::Y, 1.0, 1.0, 400);
            let exact = floor_by_wall(distance, 1.0);
            assert!((cast - exact).abs() < 2e-3, "d = {distance}: ray cast {cast}, closed form {exact}");
        }
        // At the foot of the wall it hides half of the cosine-weighted hemisphere.
        assert!((floor_by_wall(0.0, 1.0) - 0.5).abs() < 1e-12);
        assert_eq!(floor_by_wall(1.0, 1.0), 1.0);
    }

    #[test]
    fn an_open_plane_is_fully_visible_and_the_fade_only_adds_visibility() {
        let objects = floor_and_wall();
        let open = DVec3::new(0.0, 0.0, 20.0);
        assert_eq!(visibility(&objects, open, DVec3::Y, 1.0, 0.8, 16), 1.0);
        let p = DVec3::new(0.0, 0.0, -0.7);
        let hard = visibility(&objects, p, DVec3::Y, 1.0, 1.0, 64);
        let faded = visibility(&objects, p, DVec3::Y, 1.0, 0.8, 64);
        assert!(faded > hard && faded < 1.0, "hard {hard}, faded {faded}");
    }
}
