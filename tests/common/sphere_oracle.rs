//! The GPU's linear HDR image of one sphere against the analytic f64 ray caster's.

use glam::{DVec3, Vec3};
use glint::Light;

/// Image side the sphere tests render at.
pub const SIZE: u32 = 256;

/// Per-pixel relative errors of a GPU image against the oracle.
pub struct Errors {
    pub mean: f64,
    pub p99: f64,
    pub pixels: usize,
}

/// Relative error per pixel: Σ|gpu − ref| / max(Σ ref, 1 % of the image's brightest Σ ref),
/// over pixels the sphere covers in both images, excluding the 1-pixel silhouette rim.
pub fn compare(gpu: &[[f32; 4]], oracle: &glint::reference::raycast::RadianceImage) -> Errors {
    let brightest = oracle.pixels.iter().flatten().map(|r| r.element_sum()).fold(0.0, f64::max);
    let floor = 0.01 * brightest;
    let mut errors = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let g = gpu[(y * SIZE + x) as usize];
            if !oracle.is_interior(x, y) || g[3] < 1.0 {
                continue;
            }
            let r = oracle.get(x, y).expect("interior pixels hit the sphere");
            let g = DVec3::new(g[0] as f64, g[1] as f64, g[2] as f64);
            errors.push((g - r).abs().element_sum() / r.element_sum().max(floor));
        }
    }
    assert!(errors.len() > 20_000, "the sphere covers too few pixels: {}", errors.len());
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    errors.sort_by(f64::total_cmp);
    let p99 = errors[(errors.len() as f64 * 0.99) as usize];
    Errors { mean, p99, pixels: errors.len() }
}

/// One light of each type around the sphere (the spot aimed slightly off-centre so its cone's
/// soft edge crosses it).
pub fn lights() -> Vec<(&'static str, Light)> {
    vec![
        ("directional", Light::directional(Vec3::new(-0.4, -0.7, -0.6), Vec3::new(1.0, 0.95, 0.9), 3.0)),
        ("point", Light::point(Vec3::new(1.5, 2.0, 2.5), Vec3::new(0.9, 0.95, 1.0), 20.0, Some(12.0))),
        (
            "spot",
            Light::spot(
                Vec3::new(0.3, 3.0, 1.5),
                Vec3::new(-0.1, -3.0, -1.2),
                Vec3::ONE,
                40.0,
                Some(20.0),
                8f32.to_radians(),
                16f32.to_radians(),
            ),
        ),
    ]
}

/// Every material under every light on the unit sphere, GPU against the oracle (mean ≤ 0.5 %,
/// p99 ≤ 3 % over covered pixels), with a negative control per case: the oracle of
/// `control(material)` (the material without the feature under test) must not pass. Panics
/// with the failing cases; `what` names the feature in the control's message.
pub fn assert_spheres_match_the_oracle(
    materials: &[(&str, glint::Material)],
    lights: &[(&str, Light)],
    control: impl Fn(&glint::Material) -> glint::Material,
    what: &str,
) {
    use glint::reference::raycast::{render_sphere, Sphere};
    use glint::{BrdfVariant, Camera, FrameSettings, OffscreenTarget, Renderer, Tonemap};
    let device = super::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let camera = Camera::look_at(Vec3::new(0.8, 1.1, 3.0), Vec3::ZERO, 45f32.to_radians());
    let sphere = Sphere { center: DVec3::ZERO, radius: 1.0 };
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
    let oracle = |m: &glint::Material, light: Light| {
        render_sphere(&sphere, m, &[light], &camera, SIZE, SIZE, BrdfVariant::Khronos, 1.0)
    };
    let mut failures = Vec::new();
    for (name, material) in materials {
        for &(light_name, light) in lights {
            let scene = renderer
                .upload(&glint::scene::demo::single_sphere(material.clone(), vec![light], 512))
                .expect("upload");
            renderer.render(&scene, &camera, &[light], &settings, &target.target()).expect("render");
            let gpu = renderer.read_back_hdr().expect("read back");
            let e = compare(&gpu, &oracle(material, light));
            let c = compare(&gpu, &oracle(&control(material), light));
            println!(
                "{name} / {light_name}: mean {:.3} %, p99 {:.3} % over {} px (without {what}: mean {:.2} %, p99 {:.2} %)",
                e.mean * 100.0,
                e.p99 * 100.0,
                e.pixels,
                c.mean * 100.0,
                c.p99 * 100.0
            );
            if e.mean > 0.005 || e.p99 > 0.03 {
                failures.push(format!("{name} / {light_name}"));
            }
            assert!(c.mean > 0.005 || c.p99 > 0.03, "{name} / {light_name}: {what} does not show");
        }
    }
    assert!(failures.is_empty(), "over the 0.5 % mean / 3 % p99 limits: {failures:?}");
    super::assert_validation_clean(&device);
}
