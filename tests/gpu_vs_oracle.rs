//! The GPU forward pass against the analytic CPU ray caster (`glint::reference::raycast`):
//! one sphere, one light of each type, dielectric/metal × rough/smooth, both BRDF variants,
//! rendered at 256×256 with one sample per pixel into the linear HDR target (the EXR data).

mod common;

use common::sphere_oracle::compare;

use glam::{DVec3, Vec3};
use glint::reference::raycast::{render_sphere, Sphere};
use glint::scene::demo::single_sphere;
use glint::{BrdfVariant, Camera, FrameSettings, Light, Material, OffscreenTarget, Renderer, Tonemap};

use common::sphere_oracle::{lights, SIZE};

fn materials() -> Vec<(&'static str, Material)> {
    vec![
        ("rough dielectric", Material::new("rough dielectric", Vec3::new(0.8, 0.3, 0.2), 0.0, 0.8)),
        ("smooth dielectric", Material::new("smooth dielectric", Vec3::new(0.8, 0.3, 0.2), 0.0, 0.3)),
        ("rough metal", Material::new("rough metal", Vec3::new(1.0, 0.71, 0.29), 1.0, 0.8)),
        ("smooth metal", Material::new("smooth metal", Vec3::new(1.0, 0.71, 0.29), 1.0, 0.3)),
    ]
}

#[test]
fn forward_pass_matches_analytic_sphere() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let camera = Camera::look_at(Vec3::new(0.8, 1.1, 3.0), Vec3::ZERO, 45f32.to_radians());
    let sphere = Sphere { center: DVec3::ZERO, radius: 1.0 };
    let mut failures = Vec::new();
    let mut cases = 0;
    for variant in [BrdfVariant::Khronos, BrdfVariant::Seed] {
        for (material_name, material) in materials() {
            for (light_name, light) in lights() {
                let scene = single_sphere(material.clone(), vec![light], 512);
                let gpu_scene = renderer.upload(&scene).expect("upload");
                let settings = FrameSettings { brdf: variant, tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
                renderer.render(&gpu_scene, &camera, &[light], &settings, &target.target()).expect("render");
                let gpu = renderer.read_back_hdr().expect("read back");
                let oracle = render_sphere(&sphere, &material, &[light], &camera, SIZE, SIZE, variant, 1.0);
                let e = compare(&gpu, &oracle);
                println!(
                    "{variant:?} {material_name} / {light_name}: mean {:.3} %, p99 {:.3} % over {} px",
                    e.mean * 100.0,
                    e.p99 * 100.0,
                    e.pixels
                );
                if e.mean > 0.005 || e.p99 > 0.03 {
                    failures.push(format!("{variant:?} {material_name} / {light_name}"));
                }
                if variant == BrdfVariant::Khronos && material_name == "rough metal" && light_name == "directional" {
                    // Negative control: the metric must tell the two BRDFs apart.
                    let other =
                        render_sphere(&sphere, &material, &[light], &camera, SIZE, SIZE, BrdfVariant::Seed, 1.0);
                    let e = compare(&gpu, &other);
                    println!(
                        "  control, against the Seed oracle: mean {:.3} %, p99 {:.3} %",
                        e.mean * 100.0,
                        e.p99 * 100.0
                    );
                    assert!(e.mean > 0.005 || e.p99 > 0.03, "the comparison cannot distinguish the BRDF variants");
                }
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 24);
    assert!(failures.is_empty(), "over the 0.5 % mean / 3 % p99 limits: {failures:?}");
    common::assert_validation_clean(&device);
    drop((renderer, target));
    device.wait_for_all().expect("idle");
    assert_eq!(device.live_objects(), 0, "every GPU object is released once its owner is dropped");
}

#[test]
fn many_lights_match_the_oracle() {
    // 256 coloured point, spot and directional lights around the sphere, the kinds interleaved:
    // the light buffer (sorted by kind for the shader's loop per kind), the loops and the range
    // window at scale.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.5, 3.2), Vec3::ZERO, 45f32.to_radians());
    let mut rng = common::Rng::new(99);
    let mut next = || rng.next_f64() as f32;
    let lights: Vec<Light> = (0..256)
        .map(|i| {
            let dir = Vec3::new(next() - 0.5, next() - 0.2, next()).normalize();
            let position = dir * (1.5 + 2.0 * next());
            let color = Vec3::new(next(), next(), next());
            if i % 3 == 2 {
                Light::directional(-dir, color, 0.02)
            } else if i % 3 == 0 {
                Light::point(position, color, 0.3, Some(4.0))
            } else {
                let (inner, outer) = (15f32.to_radians(), 40f32.to_radians());
                Light::spot(position, -position, color, 0.6, None, inner, outer)
            }
        })
        .collect();
    let material = Material::new("grey dielectric", Vec3::splat(0.7), 0.0, 0.5);
    let scene = single_sphere(material.clone(), lights.clone(), 512);
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let settings = FrameSettings { tonemap: Tonemap::Linear, background: None, msaa: 1, ..Default::default() };
    renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()).expect("render");
    let gpu = renderer.read_back_hdr().expect("read back");
    let sphere = Sphere { center: DVec3::ZERO, radius: 1.0 };
    let oracle = render_sphere(&sphere, &material, &lights, &camera, SIZE, SIZE, BrdfVariant::Khronos, 1.0);
    let e = compare(&gpu, &oracle);
    println!("256 lights: mean {:.3} %, p99 {:.3} % over {} px", e.mean * 100.0, e.p99 * 100.0, e.pixels);
    assert!(e.mean <= 0.005 && e.p99 <= 0.03);
    common::assert_validation_clean(&device);
}
