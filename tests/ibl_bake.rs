//! GPU IBL bakes against CPU references: the environment cube (every texel of level 0 vs a
//! bilinear lookup of the panorama in the same direction; every further level vs the 2×2
//! average of the level above).

#![allow(clippy::needless_range_loop)] // texel loops index several arrays in step

mod common;

use glam::Vec3;
use glint::gpu::upload::read_back_subresource;
use glint::gpu::Access;
use glint::render::ibl::cubemap::bake_environment_cube;
use glint::scene::environment::EnvironmentImage;

/// Direction through texel (x, y) of `face` — Vulkan's cube face table, written out again here.
fn direction(face: u32, x: u32, y: u32, size: u32) -> Vec3 {
    let s = (x as f32 + 0.5) / size as f32 * 2.0 - 1.0;
    let t = (y as f32 + 0.5) / size as f32 * 2.0 - 1.0;
    match face {
        0 => Vec3::new(1.0, -t, -s),
        1 => Vec3::new(-1.0, -t, s),
        2 => Vec3::new(s, 1.0, t),
        3 => Vec3::new(s, -1.0, -t),
        4 => Vec3::new(s, -t, 1.0),
        _ => Vec3::new(-s, -t, -1.0),
    }
    .normalize()
}

fn texels(bytes: &[u8]) -> Vec<[f32; 3]> {
    bytes
        .chunks_exact(8)
        .map(|t| std::array::from_fn(|c| half::f16::from_le_bytes([t[2 * c], t[2 * c + 1]]).to_f32()))
        .collect()
}

#[test]
fn environment_cube_matches_the_panorama() {
    let device = common::gpu();
    let env = EnvironmentImage::studio(512);
    let size = 64;
    let cube = bake_environment_cube(&device, &env, size, Access::FRAGMENT_SAMPLED).expect("bake");
    assert_eq!(cube.desc.mip_levels, 7);
    let (mut worst, mut sum, mut count) = (0.0f32, 0.0f64, 0usize);
    let mut levels: Vec<Vec<Vec<[f32; 3]>>> = Vec::new();
    for level in 0..cube.desc.mip_levels {
        let faces: Vec<Vec<[f32; 3]>> = (0..6)
            .map(|face| texels(&read_back_subresource(&device, &cube, face, level, Access::FRAGMENT_SAMPLED).unwrap()))
            .collect();
        levels.push(faces);
    }
    for face in 0..6u32 {
        for y in 0..size {
            for x in 0..size {
                let gpu = levels[0][face as usize][(y * size + x) as usize];
                let cpu = env.sample(direction(face, x, y, size));
                for c in 0..3 {
                    let e = (gpu[c] - cpu[c]).abs() / cpu[c].max(0.05);
                    worst = worst.max(e);
                    sum += e as f64;
                    count += 1;
                }
            }
        }
    }
    let mean = sum / count as f64;
    println!("level 0 vs bilinear panorama lookup: mean relative error {mean:.2e}, max {worst:.2e}");
    // The max is bounded by the sampler's sub-texel weight precision (lavapipe: 8 bits, so up
    // to 1/256 of the jump across a soft-box edge), not by f16 storage (~5e-4).
    assert!(mean < 1e-3, "mean {mean}");
    assert!(worst < 2e-2, "max {worst}");
    // Each texel of level l is the solid-angle-weighted mean of its four children in level
    // l − 1 (weights dω ∝ (1 + s² + t²)^−3/2 at the child's face coordinates; within f16
    // rounding of the parent values).
    let mut worst_mip: f32 = 0.0;
    for level in 1..levels.len() {
        let edge = size >> level;
        for face in 0..6 {
            for y in 0..edge {
                for x in 0..edge {
                    let child =
                        |dx: u32, dy: u32| levels[level - 1][face][((2 * y + dy) * 2 * edge + 2 * x + dx) as usize];
                    let weight = |dx: u32, dy: u32| {
                        let st = |i: u32| (i as f32 + 0.5) / (2 * edge) as f32 * 2.0 - 1.0;
                        (1.0 + st(2 * x + dx).powi(2) + st(2 * y + dy).powi(2)).powf(-1.5)
                    };
                    let parent = levels[level][face][(y * edge + x) as usize];
                    let children = [(0, 0), (1, 0), (0, 1), (1, 1)];
                    let total: f32 = children.iter().map(|&(dx, dy)| weight(dx, dy)).sum();
                    for c in 0..3 {
                        let mean =
                            children.iter().map(|&(dx, dy)| weight(dx, dy) * child(dx, dy)[c]).sum::<f32>() / total;
                        worst_mip = worst_mip.max((parent[c] - mean).abs() / mean.max(0.05));
                    }
                }
            }
        }
    }
    println!("mip levels vs solid-angle-weighted 2x2 means: max relative error {worst_mip:.2e}");
    assert!(worst_mip < 2e-3, "{worst_mip}");
    common::assert_validation_clean(&device);
}

#[test]
fn irradiance_of_a_bright_upper_hemisphere_is_analytic() {
    // L = 1 above the horizon, 0 below: E(n)/π = (1 + n_y)/2 for a unit normal — 1 facing up,
    // 0 facing down, 0.5 at the horizon (the cosine lobe is cut in half).
    let device = common::gpu();
    use glint::render::ibl::irradiance::bake_irradiance;
    let env = EnvironmentImage::from_fn(512, 256, |d| if d.y > 0.0 { Vec3::ONE } else { Vec3::ZERO });
    let cube = bake_environment_cube(&device, &env, 128, Access::COMPUTE_SAMPLED).expect("cube");
    let irradiance = bake_irradiance(&device, &cube, Access::FRAGMENT_SAMPLED).expect("irradiance");
    let size = irradiance.extent().width;
    let faces: Vec<Vec<[f32; 3]>> = (0..6)
        .map(|f| texels(&read_back_subresource(&device, &irradiance, f, 0, Access::FRAGMENT_SAMPLED).unwrap()))
        .collect();
    // Texel-centre values at the six axes (face centres) and across every texel.
    let centre = |face: usize| faces[face][((size / 2) * size + size / 2) as usize][1];
    let d_centre = |face: u32| direction(face, size / 2, size / 2, size);
    println!(
        "+Y {:.4} (exact {:.4}), −Y {:.4}, +X {:.4} (exact {:.4}), +Z {:.4}",
        centre(2),
        (1.0 + d_centre(2).y) / 2.0,
        centre(3),
        centre(0),
        (1.0 + d_centre(0).y) / 2.0,
        centre(4)
    );
    let mut worst: f32 = 0.0;
    for face in 0..6u32 {
        for y in 0..size {
            for x in 0..size {
                let n = direction(face, x, y, size);
                let exact = (1.0 + n.y) / 2.0;
                let gpu = faces[face as usize][(y * size + x) as usize][1];
                worst = worst.max((gpu - exact).abs());
            }
        }
    }
    println!("max |irradiance − (1 + n_y)/2| over every texel: {worst:.4}");
    assert!((centre(2) - (1.0 + d_centre(2).y) / 2.0).abs() <= 0.01, "up");
    assert!(centre(3) <= 0.01, "down");
    assert!((centre(0) - (1.0 + d_centre(0).y) / 2.0).abs() <= 0.01, "horizon");
    assert!(worst <= 0.02, "{worst}");
    common::assert_validation_clean(&device);
}

#[test]
fn prefiltered_cube_preserves_a_uniform_environment_and_mirrors_at_roughness_zero() {
    let device = common::gpu();
    use glint::render::ibl::prefilter::bake_prefiltered;
    // Uniform radiance 0.75: every roughness level must return it (weights normalise).
    let uniform = EnvironmentImage::uniform(256, 128, Vec3::splat(0.75));
    let cube = bake_environment_cube(&device, &uniform, 128, Access::COMPUTE_SAMPLED).expect("cube");
    let prefiltered = bake_prefiltered(&device, &cube, Access::FRAGMENT_SAMPLED).expect("prefilter");
    let mut worst: f32 = 0.0;
    for level in 0..prefiltered.desc.mip_levels {
        for face in 0..6 {
            let t =
                texels(&read_back_subresource(&device, &prefiltered, face, level, Access::FRAGMENT_SAMPLED).unwrap());
            worst = t.iter().flatten().fold(worst, |w, &c| w.max((c - 0.75).abs()));
        }
    }
    println!("uniform environment: max |prefiltered − 0.75| over all levels {worst:.2e}");
    assert!(worst < 2e-3, "{worst}");
    // Roughness 0 is the environment itself: compare level 0 (256²) with the studio cube's
    // level of the same resolution.
    let studio = EnvironmentImage::studio(1024);
    let cube = bake_environment_cube(&device, &studio, 512, Access::COMPUTE_SAMPLED).expect("cube");
    let prefiltered = bake_prefiltered(&device, &cube, Access::FRAGMENT_SAMPLED).expect("prefilter");
    let mut sum = 0.0f64;
    let mut count = 0usize;
    for face in 0..6 {
        let mirror = texels(&read_back_subresource(&device, &prefiltered, face, 0, Access::FRAGMENT_SAMPLED).unwrap());
        let env = texels(&read_back_subresource(&device, &cube, face, 1, Access::COMPUTE_SAMPLED).unwrap());
        for (m, e) in mirror.iter().zip(&env) {
            for c in 0..3 {
                sum += ((m[c] - e[c]).abs() / e[c].max(0.05)) as f64;
                count += 1;
            }
        }
    }
    let mean = sum / count as f64;
    println!("roughness-0 level vs the environment at 256²: mean relative difference {mean:.2e}");
    assert!(mean < 2e-2, "{mean}");
    common::assert_validation_clean(&device);
}

/// Which face and texel of a size² cube direction `d` falls in (Vulkan's major-axis rule).
fn cube_texel(d: Vec3, size: u32) -> (u32, u32, u32) {
    let a = d.abs();
    let (face, sc, tc, ma) = if a.x >= a.y && a.x >= a.z {
        if d.x > 0.0 {
            (0, -d.z, -d.y, a.x)
        } else {
            (1, d.z, -d.y, a.x)
        }
    } else if a.y >= a.z {
        if d.y > 0.0 {
            (2, d.x, d.z, a.y)
        } else {
            (3, d.x, -d.z, a.y)
        }
    } else if d.z > 0.0 {
        (4, d.x, -d.y, a.z)
    } else {
        (5, -d.x, -d.y, a.z)
    };
    let to_texel = |c: f32| (((c / ma + 1.0) / 2.0 * size as f32) as u32).min(size - 1);
    (face, to_texel(sc), to_texel(tc))
}

#[test]
fn prefiltered_levels_match_a_brute_force_ggx_convolution() {
    // CPU reference: for n = v = r, the prefilter is ∫ L(l)·D(h)·(n·l) dω / ∫ D(h)·(n·l) dω,
    // summed over every texel of the panorama with its solid angle (no sampling at all).
    let device = common::gpu();
    use glint::reference::brdf::D_GGX;
    use glint::render::ibl::prefilter::bake_prefiltered;
    let env = EnvironmentImage::studio(256);
    let cube = bake_environment_cube(&device, &env, 256, Access::COMPUTE_SAMPLED).expect("cube");
    let prefiltered = bake_prefiltered(&device, &cube, Access::FRAGMENT_SAMPLED).expect("prefilter");
    let levels = prefiltered.desc.mip_levels;
    let texel_directions = panorama_texels(&env);
    let mut rng = common::Rng::new(5);
    for level in [2u32, 4, 6] {
        let roughness = level as f64 / (levels - 1) as f64;
        let alpha = roughness * roughness;
        let edge = (256u32 >> level).max(1);
        let faces: Vec<Vec<[f32; 3]>> = (0..6)
            .map(|f| texels(&read_back_subresource(&device, &prefiltered, f, level, Access::FRAGMENT_SAMPLED).unwrap()))
            .collect();
        let mut squared = 0.0;
        for _ in 0..200 {
            let face = (rng.next_f64() * 6.0) as u32 % 6;
            let (x, y) = ((rng.next_f64() * edge as f64) as u32 % edge, (rng.next_f64() * edge as f64) as u32 % edge);
            let n = direction(face, x, y, edge).as_dvec3();
            assert_eq!(cube_texel(n.as_vec3(), edge), (face, x, y), "cube face table round trip");
            let (mut sum, mut weight) = (glam::DVec3::ZERO, 0.0);
            for (l, omega, radiance) in &texel_directions {
                let n_dot_l = n.dot(*l);
                if n_dot_l <= 0.0 {
                    continue;
                }
                let half = (n + *l).normalize();
                let wgt = D_GGX(n.dot(half), alpha) * n_dot_l * omega;
                sum += *radiance * wgt;
                weight += wgt;
            }
            let cpu = sum / weight;
            let gpu = Vec3::from(faces[face as usize][(y * edge + x) as usize]).as_dvec3();
            let relative = (gpu - cpu).length() / cpu.length().max(1e-3);
            squared += relative * relative;
        }
        let rms = (squared / 200.0).sqrt();
        println!("roughness {roughness:.2} (level {level}): RMS relative error {:.2} % over 200 texels", rms * 100.0);
        assert!(rms <= 0.02, "roughness {roughness}: RMS {rms}");
    }
    common::assert_validation_clean(&device);
}

/// Every texel of a panorama as (direction, solid angle, radiance), in f64.
fn panorama_texels(env: &EnvironmentImage) -> Vec<(glam::DVec3, f64, glam::DVec3)> {
    let (w, h) = (env.width as usize, env.height as usize);
    (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| {
            let uv = glam::Vec2::new((x as f32 + 0.5) / w as f32, 1.0 - (y as f32 + 0.5) / h as f32);
            let d = glint::scene::environment::uv_to_direction(uv).as_dvec3();
            let latitude = (uv.y as f64 - 0.5) * std::f64::consts::PI;
            let solid_angle = latitude.cos() * (std::f64::consts::TAU / w as f64) * (std::f64::consts::PI / h as f64);
            (d, solid_angle, Vec3::from(env.pixels[y * w + x]).as_dvec3())
        })
        .collect()
}

/// ∫ L(l)·k(n·l, n·h) dω / ∫ k dω over a panorama's texels (k = 0 below the horizon of n).
fn weighted_mean(
    texels: &[(glam::DVec3, f64, glam::DVec3)],
    n: glam::DVec3,
    k: impl Fn(f64, f64) -> f64,
) -> glam::DVec3 {
    let (mut sum, mut weight) = (glam::DVec3::ZERO, 0.0);
    for (l, omega, radiance) in texels {
        let n_dot_l = n.dot(*l);
        if n_dot_l > 0.0 {
            let w = k(n_dot_l, n.dot((n + *l).normalize())) * omega;
            sum += *radiance * w;
            weight += w;
        }
    }
    sum / weight
}

/// The fidelity set's indoor panorama (bright windows low on the horizon, 2048×1024) and the
/// built-in studio: the irradiance cube and the rough prefiltered levels against f64
/// quadratures of the panorama itself, on the production cube sizes. Mip-filtered sampling got
/// these 6–10 % wrong.
#[test]
fn irradiance_and_rough_prefilter_levels_match_f64_quadratures_of_the_panorama() {
    let device = common::gpu();
    let indoor = EnvironmentImage::load(&common::assets().join("environments/lightroom_14b.hdr")).expect("panorama");
    check_irradiance_and_rough_prefilter(&device, "lightroom_14b", &indoor);
    check_irradiance_and_rough_prefilter(&device, "studio", &EnvironmentImage::studio(1024));
    common::assert_validation_clean(&device);
}

fn check_irradiance_and_rough_prefilter(
    device: &std::sync::Arc<glint::gpu::Device>,
    label: &str,
    env: &EnvironmentImage,
) {
    use glint::reference::brdf::D_GGX;
    use glint::render::ibl::irradiance::bake_irradiance;
    use glint::render::ibl::prefilter::bake_prefiltered;
    use glint::shader_interface as si;
    let device = device.clone();
    let cube = bake_environment_cube(&device, env, si::ENVIRONMENT_CUBE_SIZE, Access::COMPUTE_SAMPLED).expect("cube");
    let irradiance = bake_irradiance(&device, &cube, Access::FRAGMENT_SAMPLED).expect("irradiance");
    let prefiltered = bake_prefiltered(&device, &cube, Access::FRAGMENT_SAMPLED).expect("prefilter");
    let panorama = panorama_texels(env);
    let mut rng = common::Rng::new(7);
    let read = |image: &glint::gpu::Image, level: u32| -> Vec<Vec<[f32; 3]>> {
        (0..6)
            .map(|f| texels(&read_back_subresource(&device, image, f, level, Access::FRAGMENT_SAMPLED).unwrap()))
            .collect()
    };
    // (rms, worst) limits: the quadrature-integrated images are exact up to texel size; the
    // importance-sampled smooth levels carry sampling error and, against the 2048×1024
    // panorama itself, the 512² cube's resampling of its sharp window edges.
    let mut check =
        |name: &str, faces: Vec<Vec<[f32; 3]>>, edge: u32, limits: (f64, f64), k: &dyn Fn(f64, f64) -> f64| {
            let (mut squared, mut worst, count) = (0.0f64, 0.0f64, 40);
            for i in 0..count {
                // The six face centres first, then random texels.
                let (face, x, y) = if i < 6 {
                    (i as u32, edge / 2, edge / 2)
                } else {
                    let mut r = |n: u32| (rng.next_f64() * n as f64) as u32 % n;
                    (r(6), r(edge), r(edge))
                };
                let n = direction(face, x, y, edge).as_dvec3();
                let cpu = weighted_mean(&panorama, n, k);
                let gpu = Vec3::from(faces[face as usize][(y * edge + x) as usize]).as_dvec3();
                let relative = (gpu - cpu).length() / cpu.length();
                squared += relative * relative;
                worst = worst.max(relative);
            }
            let rms = (squared / count as f64).sqrt();
            println!(
                "{label} {name}: RMS relative error {:.2} %, worst {:.2} % over {count} texels",
                rms * 100.0,
                worst * 100.0
            );
            assert!(rms <= limits.0 && worst <= limits.1, "{label} {name}: RMS {rms}, worst {worst}");
        };
    // E(n)/π is the cosine-weighted mean radiance.
    check("irradiance", read(&irradiance, 0), si::IRRADIANCE_SIZE, (0.01, 0.01), &|n_dot_l, _| n_dot_l);
    let levels = prefiltered.desc.mip_levels;
    for (level, limits) in [
        (1u32, (0.07, 0.25)),
        (2, (0.04, 0.15)),
        (3, (0.04, 0.15)),
        (4, (0.01, 0.01)),
        (6, (0.01, 0.01)),
        (8, (0.01, 0.01)),
    ] {
        let roughness = level as f64 / (levels - 1) as f64;
        let alpha = roughness * roughness;
        let edge = (si::PREFILTER_SIZE >> level).max(1);
        let name = format!("prefiltered roughness {roughness:.2}");
        check(&name, read(&prefiltered, level), edge, limits, &|n_dot_l, n_dot_h| D_GGX(n_dot_h, alpha) * n_dot_l);
    }
}
