//! Shadow rays in f64: an analytic ray caster for spheres, boxes and square tiles (optionally
//! with a checker of holes, for alpha-masked casters) under punctual lights, where each light's
//! contribution at a surface point counts only if the segment towards the light meets no
//! object. Each pixel also says whether its point lies in a penumbra band: whether the
//! visibility changes within `band` of the point (on the surface), the width a shadow-map
//! filter blurs an edge over.

use glam::DVec3;

use super::brdf::{brdf, clamp_roughness, Surface};
use super::lights::incident;
use super::raycast::pixel_ray;
use crate::scene::{Camera, Light, LightKind, Material};
use crate::settings::BrdfVariant;

/// An object's shape.
#[derive(Clone, Copy, Debug)]
pub enum Shape {
    Sphere {
        center: DVec3,
        radius: f64,
    },
    /// Axis-aligned box.
    Cuboid {
        min: DVec3,
        max: DVec3,
    },
    /// A square of half-size `half` at height `y` facing +Y; with `checker` cells of that
    /// size alternate solid and empty (the solid ones where ⌊x/c⌋ + ⌊z/c⌋ is even).
    Tile {
        center: DVec3,
        half: f64,
        checker: Option<f64>,
    },
}

#[derive(Clone, Debug)]
pub struct Object {
    pub shape: Shape,
    pub material: Material,
}

/// One pixel: the radiance with and without shadows, and per light whether the point is lit
/// and whether it lies in a penumbra band.
#[derive(Clone, Debug)]
pub struct ShadedPixel {
    pub object: usize,
    pub position: DVec3,
    pub unshadowed: DVec3,
    pub shadowed: DVec3,
    pub lit: Vec<bool>,
    pub penumbra: Vec<bool>,
}

fn hit_shape(shape: &Shape, origin: DVec3, d: DVec3) -> Option<(f64, DVec3)> {
    match *shape {
        Shape::Sphere { center, radius } => {
            let oc = origin - center;
            let b = oc.dot(d);
            let c = oc.length_squared() - radius * radius;
            let disc = b * b - c;
            if disc < 0.0 {
                return None;
            }
            let s = disc.sqrt();
            let t = if -b - s > 1e-9 { -b - s } else { -b + s };
            (t > 1e-9).then(|| (t, (origin + d * t - center).normalize()))
        }
        Shape::Cuboid { min, max } => {
            let inv = DVec3::ONE / d;
            let (t0, t1) = ((min - origin) * inv, (max - origin) * inv);
            let (near, far) = (t0.min(t1), t0.max(t1));
            let (t_enter, t_exit) = (near.max_element(), far.min_element());
            if t_exit < t_enter.max(1e-9) {
                return None;
            }
            let t = if t_enter > 1e-9 { t_enter } else { t_exit };
            let p = origin + d * t;
            let c = (min + max) * 0.5;
            let h = (max - min) * 0.5;
            let q = (p - c) / h;
            let a = q.abs();
            let n = if a.x >= a.y && a.x >= a.z {
                DVec3::X * q.x.signum()
            } else if a.y >= a.z {
                DVec3::Y * q.y.signum()
            } else {
                DVec3::Z * q.z.signum()
            };
            Some((t, n))
        }
        Shape::Tile { center, half, checker } => {
            if d.y.abs() < 1e-12 {
                return None;
            }
            let t = (center.y - origin.y) / d.y;
            if t <= 1e-9 {
                return None;
            }
            let p = origin + d * t;
            let (x, z) = (p.x - center.x, p.z - center.z);
            if x.abs() > half || z.abs() > half {
                return None;
            }
            if let Some(c) = checker {
                let (i, j) = ((p.x / c).floor() as i64, (p.z / c).floor() as i64);
                if (i + j).rem_euclid(2) != 0 {
                    return None;
                }
            }
            Some((t, if d.y < 0.0 { DVec3::Y } else { DVec3::NEG_Y }))
        }
    }
}

/// The nearest object a ray meets: (index, distance, outward normal facing the ray's origin side).
pub fn intersect(objects: &[Object], origin: DVec3, d: DVec3) -> Option<(usize, f64, DVec3)> {
    objects
        .iter()
        .enumerate()
        .filter_map(|(i, o)| hit_shape(&o.shape, origin, d).map(|(t, n)| (i, t, n)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// Each pixel centre's primary ray (row 0 at the top): `shade(object, position, normal, ray)`
/// of the nearest object it meets, the normal facing the camera; `None` for background.
pub fn trace_pixels<T>(
    objects: &[Object],
    camera: &Camera,
    (w, h): (u32, u32),
    mut shade: impl FnMut(usize, DVec3, DVec3, DVec3) -> T,
) -> Vec<Option<T>> {
    let eye = camera.eye.as_dvec3();
    let mut pixels = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let d = pixel_ray(camera, w, h, x, y);
            pixels.push(intersect(objects, eye, d).map(|(object, t, n)| {
                let normal = if n.dot(-d) < 0.0 { -n } else { n };
                shade(object, eye + d * t, normal, d)
            }));
        }
    }
    pixels
}

/// Whether `light` reaches `position` (nothing on the segment towards it).
pub fn visible(objects: &[Object], light: &Light, position: DVec3, normal: DVec3) -> bool {
    let origin = position + normal * 1e-7;
    let (_, l) = incident(light, position);
    let limit = match light.kind {
        LightKind::Directional => f64::INFINITY,
        _ => light.position.as_dvec3().distance(position),
    };
    intersect(objects, origin, l).is_none_or(|(_, t, _)| t >= limit)
}

fn surface(material: &Material, normal: DVec3) -> Surface {
    Surface {
        normal,
        base_color: material.base_color.truncate().as_dvec3(),
        metallic: (material.metallic as f64).clamp(0.0, 1.0),
        roughness: clamp_roughness(material.roughness as f64),
        f0: material.dielectric_f0() as f64,
    }
}

/// The scene seen through each pixel centre (`None`: background), lit by `lights` with the
/// core BRDF; `band` is the penumbra half-width on the surface.
pub fn render(
    objects: &[Object],
    lights: &[Light],
    camera: &Camera,
    size: (u32, u32),
    band: f64,
) -> Vec<Option<ShadedPixel>> {
    render_banded(objects, lights, camera, size, |_| band)
}

/// `render` with a penumbra half-width that depends on the point (e.g. on its distance, for
/// cascades whose texels grow with it).
pub fn render_banded(
    objects: &[Object],
    lights: &[Light],
    camera: &Camera,
    size: (u32, u32),
    band_at: impl Fn(DVec3) -> f64,
) -> Vec<Option<ShadedPixel>> {
    trace_pixels(objects, camera, size, |object, position, normal, d| {
        let s = surface(&objects[object].material, normal);
        let v = -d;
        // Tangent directions for the penumbra probe.
        let a = if normal.y.abs() < 0.9 { DVec3::Y } else { DVec3::X };
        let (t1, t2) = (normal.cross(a).normalize(), normal.cross(normal.cross(a)).normalize());
        let (mut unshadowed, mut shadowed) = (DVec3::ZERO, DVec3::ZERO);
        let (mut lit, mut penumbra) = (Vec::new(), Vec::new());
        for light in lights {
            let (e, l) = incident(light, position);
            let n_dot_l = normal.dot(l);
            let radiance = if n_dot_l > 0.0 { brdf(BrdfVariant::Khronos, &s, v, l) * e * n_dot_l } else { DVec3::ZERO };
            let here = visible(objects, light, position, normal);
            let band = band_at(position);
            let edge = (0..12).any(|k| {
                let angle = k as f64 * std::f64::consts::TAU / 12.0;
                let p = position + (t1 * angle.cos() + t2 * angle.sin()) * band;
                visible(objects, light, p, normal) != here
            });
            unshadowed += radiance;
            if here {
                shadowed += radiance;
            }
            lit.push(here);
            penumbra.push(edge);
        }
        ShadedPixel { object, position, unshadowed, shadowed, lit, penumbra }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn a_sphere_shadows_the_ground_under_it() {
        let ground = Object {
            shape: Shape::Tile { center: DVec3::ZERO, half: 5.0, checker: None },
            material: Material::new("ground", Vec3::splat(0.8), 0.0, 0.9),
        };
        let ball = Object {
            shape: Shape::Sphere { center: DVec3::new(0.0, 1.0, 0.0), radius: 0.5 },
            material: Material::new("ball", Vec3::ONE, 0.0, 0.5),
        };
        let objects = [ground, ball];
        let sun = Light::directional(Vec3::NEG_Y, Vec3::ONE, 3.0);
        assert!(!visible(&objects, &sun, DVec3::ZERO, DVec3::Y));
        assert!(visible(&objects, &sun, DVec3::new(0.6, 0.0, 0.0), DVec3::Y));
        let lamp = Light::point(Vec3::new(0.0, 3.0, 0.0), Vec3::ONE, 10.0, None);
        assert!(!visible(&objects, &lamp, DVec3::new(0.2, 0.0, 0.0), DVec3::Y));
        // A lamp under the ball lights the ground.
        let low = Light::point(Vec3::new(0.0, 0.3, 0.0), Vec3::ONE, 10.0, None);
        assert!(visible(&objects, &low, DVec3::new(0.2, 0.0, 0.0), DVec3::Y));
        // Checker holes let light through.
        let mask = Object {
            shape: Shape::Tile { center: DVec3::new(0.0, 1.0, 0.0), half: 1.0, checker: Some(0.25) },
            material: Material::default(),
        };
        let objects = [mask];
        assert!(!visible(&objects, &sun, DVec3::new(0.1, 0.0, 0.1), DVec3::Y));
        assert!(visible(&objects, &sun, DVec3::new(0.35, 0.0, 0.1), DVec3::Y));
    }
}
