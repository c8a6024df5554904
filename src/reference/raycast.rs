//! Analytic ray caster for "one sphere + punctual lights + camera": the exact radiance each
//! pixel centre sees, in f64, with the renderer's camera conventions (DESIGN.md).

use glam::DVec3;

use super::brdf::{clamp_roughness, Surface};
use super::layers::{Coat, IridescenceLayer, Layers, SheenLayer, SpecularLayer};
use super::lights::shade_layered;
use crate::scene::{Camera, Light, Material};
use crate::settings::BrdfVariant;

pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

/// Radiance × exposure per pixel; `None` where the ray misses the sphere.
pub struct RadianceImage {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Option<DVec3>>,
}

impl RadianceImage {
    pub fn get(&self, x: u32, y: u32) -> Option<DVec3> {
        self.pixels[(y * self.width + x) as usize]
    }

    /// True if the pixel and its 8 neighbours all hit the sphere (i.e. not on the silhouette).
    pub fn is_interior(&self, x: u32, y: u32) -> bool {
        (-1i64..=1).all(|dy| {
            (-1i64..=1).all(|dx| {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                nx >= 0
                    && ny >= 0
                    && nx < self.width as i64
                    && ny < self.height as i64
                    && self.get(nx as u32, ny as u32).is_some()
            })
        })
    }
}

/// Primary ray direction through the centre of pixel (x, y), row 0 at the top.
pub fn pixel_ray(camera: &Camera, width: u32, height: u32, x: u32, y: u32) -> DVec3 {
    let eye = camera.eye.as_dvec3();
    let forward = (camera.target.as_dvec3() - eye).normalize();
    assert!(forward.dot(DVec3::Y).abs() < 0.9999, "the oracle supports non-vertical views only");
    let right = forward.cross(DVec3::Y).normalize();
    let up = right.cross(forward);
    let tan_half = (camera.fov_y as f64 * 0.5).tan();
    let aspect = width as f64 / height as f64;
    let ndc_x = 2.0 * (x as f64 + 0.5) / width as f64 - 1.0;
    let ndc_y = 1.0 - 2.0 * (y as f64 + 0.5) / height as f64;
    (forward + right * (ndc_x * tan_half * aspect) + up * (ndc_y * tan_half)).normalize()
}

/// Nearest positive intersection distance of a ray with the sphere.
fn intersect(origin: DVec3, direction: DVec3, sphere: &Sphere) -> Option<f64> {
    let oc = origin - sphere.center;
    let b = oc.dot(direction);
    let c = oc.length_squared() - sphere.radius * sphere.radius;
    let discriminant = b * b - c;
    if discriminant < 0.0 {
        return None;
    }
    let t = -b - discriminant.sqrt();
    (t > 0.0).then_some(t)
}

#[allow(clippy::too_many_arguments)]
pub fn render_sphere(
    sphere: &Sphere,
    material: &Material,
    lights: &[Light],
    camera: &Camera,
    width: u32,
    height: u32,
    variant: BrdfVariant,
    exposure: f64,
) -> RadianceImage {
    render_sphere_framed(sphere, material, lights, camera, (width, height), variant, exposure, 1.0)
}

/// `render_sphere` for a mesh whose tangents run along the parallels with bitangent sign
/// `bitangent_sign` (glTF TANGENT.w: B = w·(N × T)); `render_sphere` is sign +1, the frame the
/// shader builds for a mesh without tangents.
#[allow(clippy::too_many_arguments)]
pub fn render_sphere_framed(
    sphere: &Sphere,
    material: &Material,
    lights: &[Light],
    camera: &Camera,
    (width, height): (u32, u32),
    variant: BrdfVariant,
    exposure: f64,
    bitangent_sign: f64,
) -> RadianceImage {
    let eye = camera.eye.as_dvec3();
    let surface = |normal| Surface {
        normal,
        base_color: material.base_color.truncate().as_dvec3(),
        metallic: (material.metallic as f64).clamp(0.0, 1.0),
        roughness: clamp_roughness(material.roughness as f64),
        f0: material.dielectric_f0() as f64,
    };
    let mut pixels = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        for x in 0..width {
            let direction = pixel_ray(camera, width, height, x, y);
            pixels.push(intersect(eye, direction, sphere).map(|t| {
                let position = eye + direction * t;
                let normal = (position - sphere.center).normalize();
                // Untextured layers; the coat's normal is the sphere's (no coat normal map).
                let layers = Layers {
                    coat: material.clearcoat.map(|c| Coat {
                        factor: (c.factor as f64).clamp(0.0, 1.0),
                        roughness: clamp_roughness(c.roughness as f64),
                        normal,
                    }),
                    specular: material
                        .specular
                        .map(|s| SpecularLayer { weight: s.factor as f64, color: s.color.as_dvec3() }),
                    sheen: material.sheen.map(|s| SheenLayer {
                        color: s.color.as_dvec3(),
                        roughness: (s.roughness as f64).clamp(crate::shader_interface::MIN_SHEEN_ROUGHNESS as f64, 1.0),
                    }),
                    // No thickness texture: it reads 1, the range's maximum.
                    iridescence: material.iridescence.map(|i| IridescenceLayer {
                        factor: (i.factor as f64).clamp(0.0, 1.0),
                        ior: i.ior as f64,
                        thickness: i.thickness_range[1] as f64,
                    }),
                    anisotropy: material
                        .anisotropy
                        .map(|a| sphere_anisotropy(normal, a.strength as f64, a.rotation as f64, bitangent_sign)),
                    transmission: (material.transmission.is_some() || material.diffuse_transmission.is_some()).then(
                        || super::transmission::TransmissionLayer {
                            factor: material.transmission.map_or(0.0, |t| (t.factor as f64).clamp(0.0, 1.0)),
                            ior: material.ior as f64,
                            diffuse: material.diffuse_transmission.map_or(0.0, |d| (d.factor as f64).clamp(0.0, 1.0)),
                            diffuse_color: material.diffuse_transmission.map_or(DVec3::ONE, |d| d.color.as_dvec3()),
                        },
                    ),
                };
                let v = -direction;
                let base = shade_layered(variant, &surface(normal), &layers, position, v, lights);
                // The coat lies over the emission too.
                let emitted = material.emissive.as_dvec3()
                    * (1.0 - layers.coat.map_or(0.0, |c| super::layers::coat_blend(&c, v)));
                (base + emitted) * exposure
            }));
        }
    }
    RadianceImage { width, height, pixels }
}

/// KHR_materials_anisotropy on the untextured sphere: its tangent runs along the parallels,
/// t = normalize((n.z, 0, −n.x)) (the direction of increasing azimuth, as `Mesh::uv_sphere`
/// winds it and as the shader's frame without mesh tangents builds it), b = n × t; the direction
/// (1, 0) turned by `rotation` counter-clockwise, from the tangent towards the bitangent
/// B = w·(n × t) (glTF 2.0 §3.7.2.1).
fn sphere_anisotropy(normal: DVec3, strength: f64, rotation: f64, w: f64) -> super::anisotropy::AnisotropyLayer {
    let tangent = DVec3::new(normal.z, 0.0, -normal.x).normalize_or(DVec3::X);
    let bitangent = normal.cross(tangent) * w;
    let t = (tangent * rotation.cos() + bitangent * rotation.sin()).normalize();
    super::anisotropy::AnisotropyLayer { strength: strength.clamp(0.0, 1.0), t, b: normal.cross(t).normalize() }
}
