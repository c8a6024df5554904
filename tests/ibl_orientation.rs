//! Environment orientation: a mirror sphere in OpenEXR's orientation-labelled panorama
//! (`environments/OrientationLatLong/OrientationLatLong.exr`) reflects each direction from where
//! DESIGN.md's convention puts it: u = 0.5 + atan2(d.z, d.x) / 2π, v = 0.5 + asin(d.y) / π,
//! v = 1 on the top row. The expected picture is traced on the CPU from that formula (written out
//! here, independent of `glint::scene::environment`) and must match the GPU's far better than the
//! same trace under any other orientation — OpenEXR's own convention (a quarter turn away),
//! the other quarter turns, a mirrored longitude or a flipped latitude.

mod common;

use glam::{DVec3, Vec3};
use glint::reference::raycast::pixel_ray;
use glint::scene::demo::single_sphere;
use glint::scene::environment::EnvironmentImage;
use glint::{Camera, FrameSettings, Material, OffscreenTarget, Renderer, Tonemap};
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

const SIZE: u32 = 192;

/// An orientation hypothesis: direction → (u, v), v = 1 on the top row.
type Convention = fn(DVec3) -> (f64, f64);

fn design(d: DVec3) -> (f64, f64) {
    (0.5 + d.z.atan2(d.x) / TAU, 0.5 + d.y.asin() / PI)
}

fn conventions() -> Vec<(&'static str, Convention)> {
    vec![
        ("DESIGN.md", design),
        ("OpenEXR's own (u − 1/4)", |d| (design(d).0 - 0.25, design(d).1)),
        ("u + 1/4", |d| (design(d).0 + 0.25, design(d).1)),
        ("u + 1/2", |d| (design(d).0 + 0.5, design(d).1)),
        ("mirrored longitude", |d| (1.0 - design(d).0, design(d).1)),
        ("flipped latitude", |d| (design(d).0, 1.0 - design(d).1)),
    ]
}

/// Bilinear luminance-free RGB lookup at (u, v): longitude wraps, latitude clamps.
fn lookup(env: &EnvironmentImage, (u, v): (f64, f64)) -> DVec3 {
    let x = u * env.width as f64 - 0.5;
    let y = (1.0 - v) * env.height as f64 - 0.5;
    let (x0, y0) = (x.floor(), y.floor());
    let at = |i: f64, j: f64| {
        let column = (i as i64).rem_euclid(env.width as i64) as u32;
        let row = (j as i64).clamp(0, env.height as i64 - 1) as u32;
        let p = env.pixels[(row * env.width + column) as usize];
        DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64)
    };
    let top = at(x0, y0).lerp(at(x0 + 1.0, y0), x - x0);
    let bottom = at(x0, y0 + 1.0).lerp(at(x0 + 1.0, y0 + 1.0), x - x0);
    top.lerp(bottom, y - y0)
}

struct Score {
    name: &'static str,
    correlation: f64,
    /// Pixels whose traced reflection is dark (< 0.15), and the fraction of them dark on the GPU.
    dark: usize,
    dark_hits: f64,
    scale: f64,
}

fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(a, b)| (a - ma) * (b - mb)).sum();
    let va: f64 = a.iter().map(|a| (a - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|b| (b - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

fn luminance(c: DVec3) -> f64 {
    c.dot(DVec3::new(0.2126, 0.7152, 0.0722))
}

/// Reflected direction per pixel of a unit sphere at the origin, for pixels well inside the
/// silhouette (N·V ≥ 0.4, where a mirror's reflection changes slowly enough to compare).
fn reflections(camera: &Camera) -> Vec<Option<DVec3>> {
    let eye = camera.eye.as_dvec3();
    (0..SIZE * SIZE)
        .map(|i| {
            let ray = pixel_ray(camera, SIZE, SIZE, i % SIZE, i / SIZE);
            let b = eye.dot(ray);
            let disc = b * b - (eye.length_squared() - 1.0);
            (disc > 0.0).then(|| {
                let n = (eye + ray * (-b - disc.sqrt())).normalize();
                (n.dot(-ray) >= 0.4).then(|| ray - 2.0 * ray.dot(n) * n)
            })?
        })
        .collect()
}

#[test]
fn mirror_sphere_reflects_the_labelled_map_where_design_md_puts_it() {
    let device = common::gpu();
    let assets = common::assets();
    let path = assets.join("environments/OrientationLatLong/OrientationLatLong.exr");
    let env = EnvironmentImage::load(&path).expect("the orientation map loads");
    let mut renderer = Renderer::new(&device).expect("renderer");
    renderer.set_environment(Some(Arc::new(renderer.bake_environment(&env).expect("bake"))));
    let mirror = Material::new("mirror", Vec3::ONE, 1.0, 0.0);
    let scene = renderer.upload(&single_sphere(mirror, vec![], 512)).expect("upload");
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };

    // Two views: from +Z (the centre reflects +Z, which DESIGN.md maps to u = 3/4) and from +X
    // slightly above (the centre reflects +X, u = 1/2, and the upper half shows the sky pole).
    for (view, eye) in [("from +Z", Vec3::new(0.0, 0.4, 4.0)), ("from +X", Vec3::new(4.0, 1.2, 0.3))] {
        let camera = Camera::look_at(eye, Vec3::ZERO, 40f32.to_radians());
        renderer.render(&scene, &camera, &[], &settings, &target.target()).expect("render");
        let gpu = renderer.read_back_hdr().expect("read back");
        let gpu: Vec<f64> = gpu.iter().map(|p| luminance(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64))).collect();
        let rays = reflections(&camera);
        let pixels: Vec<usize> = (0..rays.len()).filter(|&i| rays[i].is_some()).collect();
        assert!(pixels.len() > 8_000, "{view}: the sphere covers {} comparable pixels", pixels.len());

        // Each hypothesis is scored two ways. (1) The Pearson correlation of its traced picture
        // with the GPU's: the map is mostly white, so what must line up is the structure (text,
        // grid, polar caps), not the mean. The map repeats its text every quarter turn, so wrong
        // quarter turns still correlate partly; (2) decides: the pixels whose traced reflection
        // lands in a dark axis label or polar cap must be dark on the GPU, and only the right
        // convention puts the labels there.
        let g: Vec<f64> = pixels.iter().map(|&i| gpu[i]).collect();
        let mut scores = Vec::new();
        for (name, convention) in conventions() {
            let expected: Vec<f64> =
                pixels.iter().map(|&i| luminance(lookup(&env, convention(rays[i].unwrap())))).collect();
            // Best-fit scale: the split-sum albedo of a white mirror is ≈ 1, not exactly.
            let scale =
                g.iter().zip(&expected).map(|(g, e)| g * e).sum::<f64>() / expected.iter().map(|e| e * e).sum::<f64>();
            let dark: Vec<f64> = g.iter().zip(&expected).filter(|(_, e)| **e < 0.15).map(|(g, _)| *g).collect();
            let dark_hits = dark.iter().filter(|g| **g < 0.5 * scale).count() as f64 / dark.len().max(1) as f64;
            scores.push(Score { name, correlation: pearson(&g, &expected), dark: dark.len(), dark_hits, scale });
        }
        for s in &scores {
            println!(
                "{view}: {:<26} correlation {:.3}, dark directions dark on the GPU {:>5.1} % of {}, scale {:.3}",
                s.name,
                s.correlation,
                100.0 * s.dark_hits,
                s.dark,
                s.scale
            );
        }
        let design = &scores[0];
        assert!(design.dark > 50, "{view}: too few label pixels to judge ({})", design.dark);
        assert!(design.correlation > 0.9, "{view}: the DESIGN.md trace correlates by only {:.3}", design.correlation);
        assert!(
            design.dark_hits > 0.9,
            "{view}: only {:.1} % of DESIGN.md's dark pixels are dark",
            100.0 * design.dark_hits
        );
        for other in &scores[1..] {
            assert!(
                other.correlation < design.correlation - 0.25 && other.dark_hits < 0.75,
                "{view}: '{}' matches nearly as well as DESIGN.md",
                other.name
            );
        }
        let png = common::artefact_dir("ibl_orientation")
            .join(format!("mirror-sphere-{}.png", view.replace(' ', "-").replace('+', "p")));
        let max = gpu.iter().cloned().fold(0.0, f64::max).max(1e-6);
        image::GrayImage::from_fn(SIZE, SIZE, |x, y| {
            image::Luma([((gpu[(y * SIZE + x) as usize] / max).powf(1.0 / 2.2) * 255.0) as u8])
        })
        .save(png)
        .expect("write the artefact");
    }
    common::assert_validation_clean(&device);
}
