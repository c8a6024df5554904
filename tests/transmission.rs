//! KHR_materials_transmission, _volume and _diffuse_transmission on the GPU against
//! independent figures: the thin slab's punctual response against the f64 oracle
//! (`glint::reference::transmission`, from the extensions' texts) on an analytic sphere lit
//! from in front and from behind; a white furnace in which clear glass must vanish (through the
//! environment fallback and through the opaque pass's colour); Beer–Lambert attenuation along
//! the thickness, scaled with the instance; and what lies behind seen through the glass with
//! the weight 1 − E of the split-sum DFG computed in f64.

mod common;

use std::sync::Arc;

use common::sphere_oracle::{assert_spheres_match_the_oracle, lights};
use glam::{Mat4, Vec3, Vec4};
use glint::reference::dfg::dfg;
use glint::scene::demo::single_sphere;
use glint::scene::environment::EnvironmentImage;
use glint::scene::{DiffuseTransmission, Instance, Mesh, Transmission, Volume};
use glint::{BrdfVariant, Camera, FrameSettings, Light, Material, OffscreenTarget, Renderer, Tonemap};

fn glass(roughness: f32) -> Material {
    Material {
        transmission: Some(Transmission { factor: 1.0, texture: None }),
        ..Material::new("glass", Vec3::ONE, 0.0, roughness)
    }
}

/// The oracle's lights, and two behind the sphere as the camera sees it.
fn front_and_back_lights() -> Vec<(&'static str, Light)> {
    let mut all = lights();
    all.push((
        "directional from behind",
        Light::directional(Vec3::new(0.15, -0.25, 1.0), Vec3::new(1.0, 0.9, 0.8), 3.0),
    ));
    all.push(("point behind", Light::point(Vec3::new(-0.6, 0.4, -2.6), Vec3::ONE, 25.0, None)));
    all
}

#[test]
fn thin_transmissive_spheres_match_the_oracle() {
    let materials = [
        ("clear glass, roughness 0.3", Material { base_color: Vec4::new(0.9, 0.95, 1.0, 1.0), ..glass(0.3) }),
        (
            "half transmission, IOR 1.3, roughness 0.5",
            Material {
                transmission: Some(Transmission { factor: 0.5, texture: None }),
                ior: 1.3,
                ..Material::new("half", Vec3::new(0.8, 0.3, 0.2), 0.0, 0.5)
            },
        ),
        (
            "diffuse transmission, orange",
            Material {
                diffuse_transmission: Some(DiffuseTransmission {
                    factor: 0.7,
                    color: Vec3::new(1.0, 0.5, 0.2),
                    ..Default::default()
                }),
                ..Material::new("leaf", Vec3::new(0.3, 0.6, 0.2), 0.0, 0.6)
            },
        ),
    ];
    let opaque = |m: &Material| Material { transmission: None, diffuse_transmission: None, ..m.clone() };
    assert_spheres_match_the_oracle(&materials, &front_and_back_lights(), opaque, "transmission");
}

/// Mean over covered pixels, and the mean of the 4×4 centre, of a 128² render.
fn furnace_render(
    renderer: &mut Renderer,
    material: Material,
    transform: Mat4,
    (skybox, msaa): (bool, u32),
) -> (f64, [f64; 3]) {
    let device = renderer.device().clone();
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 45f32.to_radians());
    let mut scene = single_sphere(material, vec![], 256);
    scene.instances[0].transform = transform;
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let settings = FrameSettings {
        tonemap: Tonemap::Linear,
        msaa,
        background: None,
        skybox: skybox.then_some(0.0),
        ..Default::default()
    };
    renderer.render(&gpu_scene, &camera, &[], &settings, &target.target()).expect("render");
    let hdr = renderer.read_back_hdr().expect("read back");
    // Covered by the sphere: inside its projected disc (the skybox covers the rest too).
    let radius_px = 64.0 * transform.x_axis.length() / (5.0 * (22.5f32).to_radians().tan());
    let mut sum = 0.0;
    let mut count = 0;
    let mut centre = [0.0; 3];
    for y in 0..128u32 {
        for x in 0..128u32 {
            let (dx, dy) = (x as f32 + 0.5 - 64.0, y as f32 + 0.5 - 64.0);
            let p = hdr[(y * 128 + x) as usize];
            if (dx * dx + dy * dy).sqrt() < radius_px - 2.0 {
                sum += (p[0] + p[1] + p[2]) as f64 / 3.0;
                count += 1;
            }
            if dx.abs() < 2.0 && dy.abs() < 2.0 {
                for c in 0..3 {
                    centre[c] += p[c] as f64 / 16.0;
                }
            }
        }
    }
    assert!(count > 1000, "sphere too small: {count} px");
    (sum / count as f64, centre)
}

#[test]
fn clear_glass_vanishes_in_a_white_furnace_and_its_volume_attenuates_by_beer_lambert() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let environment = renderer.bake_environment(&EnvironmentImage::uniform(256, 128, Vec3::ONE)).expect("bake");
    renderer.set_environment(Some(Arc::new(environment)));
    let mut failures = Vec::new();
    for roughness in [0.0, 0.5, 1.0] {
        // Through the environment fallback (transparent background) and through the opaque
        // pass's colour (the skybox behind).
        // With 4× MSAA the split pass stores, resolves and reloads its multisampled targets.
        for (skybox, msaa) in [(false, 1), (true, 1), (true, 4)] {
            let (mean, _) = furnace_render(&mut renderer, glass(roughness), Mat4::IDENTITY, (skybox, msaa));
            println!("thin glass, roughness {roughness}, skybox {skybox}, {msaa}× MSAA: {mean:.4}");
            if !(0.98..=1.005).contains(&mean) {
                failures.push(format!("roughness {roughness} skybox {skybox} msaa {msaa}: {mean:.4}"));
            }
        }
        // Diffuse transmission: the far side's irradiance (1) replaces the near side's.
        let leaf = Material {
            diffuse_transmission: Some(DiffuseTransmission { factor: 0.6, ..Default::default() }),
            ..Material::new("white leaf", Vec3::ONE, 0.0, roughness)
        };
        let (mean, _) = furnace_render(&mut renderer, leaf, Mat4::IDENTITY, (false, 1));
        println!("diffuse transmission 0.6, roughness {roughness}: {mean:.4}");
        if !(0.98..=1.005).contains(&mean) {
            failures.push(format!("diffuse transmission, roughness {roughness}: {mean:.4}"));
        }
    }
    // Beer–Lambert: through the centre the path is the thickness (× the instance's scale);
    // the blue channel is unattenuated, so 1 − R_c = (1 − E)(1 − c^(path/d)) per channel and
    // (1 − R_r) / (1 − R_g) = (1 − 0.5^p) / (1 − 0.8^p) whatever E is.
    let volume = Volume {
        thickness: 1.0,
        attenuation_distance: 1.0,
        attenuation_color: Vec3::new(0.5, 0.8, 1.0),
        ..Default::default()
    };
    for scale in [1.0f32, 1.5] {
        let material = Material { volume: Some(volume), ..glass(0.0) };
        let (_, c) = furnace_render(&mut renderer, material, Mat4::from_scale(Vec3::splat(scale)), (false, 1));
        let p = scale as f64;
        let expected = (1.0 - 0.5f64.powf(p)) / (1.0 - 0.8f64.powf(p));
        let ratio = (1.0 - c[0]) / (1.0 - c[1]);
        println!("volume at scale {scale}: centre {c:.4?}, (1 − R)/(1 − G) {ratio:.4} (Beer–Lambert {expected:.4})");
        if (ratio / expected - 1.0).abs() > 0.02 || (c[2] - 1.0).abs() > 0.01 {
            failures.push(format!("volume at scale {scale}: ratio {ratio:.4} vs {expected:.4}, blue {:.4}", c[2]));
        }
    }
    assert!(failures.is_empty(), "furnace failures: {failures:?}");
    common::assert_validation_clean(&device);
}

/// A square of half-size `h` in the z = 0 plane facing +Z.
fn wall_quad(h: f32) -> Mesh {
    Mesh {
        positions: vec![Vec3::new(-h, -h, 0.0), Vec3::new(h, -h, 0.0), Vec3::new(h, h, 0.0), Vec3::new(-h, h, 0.0)],
        normals: vec![Vec3::Z; 4],
        uv0: vec![glam::Vec2::ZERO; 4],
        indices: vec![0, 1, 2, 0, 2, 3],
        ..Default::default()
    }
}

#[test]
fn glass_shows_what_is_behind_it_weighted_by_one_minus_the_split_sum_albedo() {
    // An emissive wall of radiance (2, 0.5, 0) behind a smooth thin glass sphere, no lights:
    // the sphere's centre shows the wall × (1 − E). In a black environment E = F0·A + B of the
    // f64 DFG at N·V = 1; with no environment at all (no split-sum LUT) E is Schlick's F0. As
    // opaque white the same pixel is black.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let black = renderer.bake_environment(&EnvironmentImage::uniform(64, 32, Vec3::ZERO)).expect("bake");
    let black = Arc::new(black);
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 40f32.to_radians());
    let wall_radiance = Vec3::new(2.0, 0.5, 0.0);
    for environment in [None, Some(black)] {
        let lut = environment.is_some();
        renderer.set_environment(environment);
        for roughness in [0.05f32, 0.4] {
            for transmissive in [true, false] {
                let sphere =
                    if transmissive { glass(roughness) } else { Material::new("white", Vec3::ONE, 0.0, roughness) };
                let mut scene = single_sphere(sphere, vec![], 256);
                scene
                    .materials
                    .push(Material { emissive: wall_radiance, ..Material::new("wall", Vec3::ZERO, 0.0, 1.0) });
                scene.meshes.push(wall_quad(4.0));
                let behind = Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0));
                scene.instances.push(Instance { mesh: 1, material: 1, transform: behind });
                let gpu_scene = renderer.upload(&scene).expect("upload");
                let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
                renderer.render(&gpu_scene, &camera, &[], &settings, &target.target()).expect("render");
                let hdr = renderer.read_back_hdr().expect("read back");
                let mut centre = [0.0f64; 3];
                for y in 62..66u32 {
                    for x in 62..66u32 {
                        for c in 0..3 {
                            centre[c] += hdr[(y * 128 + x) as usize][c] as f64 / 16.0;
                        }
                    }
                }
                if !transmissive {
                    assert!(centre.iter().all(|&c| c < 1e-3), "opaque white shows light: {centre:?}");
                    continue;
                }
                let e = if lut {
                    let (a, b) = dfg(BrdfVariant::Khronos, 1.0, roughness as f64);
                    0.04 * a + b
                } else {
                    0.04
                };
                let expected = wall_radiance.as_dvec3() * (1.0 - e);
                println!("LUT {lut}, roughness {roughness}: centre {centre:.4?}, expected {expected:.4} (E {e:.4})");
                for c in 0..2 {
                    assert!(
                        (centre[c] / expected[c] - 1.0).abs() < 0.005,
                        "LUT {lut}, roughness {roughness}, channel {c}: {:.4} vs {:.4}",
                        centre[c],
                        expected[c]
                    );
                }
            }
        }
    }
    common::assert_validation_clean(&device);
}

#[test]
fn dispersion_splits_the_colours_of_what_is_refracted() {
    // A volumetric glass sphere before a wall that is white left of x = 0 and black right of
    // it (emissive, so every channel is equal): without dispersion every pixel of the sphere
    // stays grey (R = B); with dispersion (1: Abbe number 20; 3: 6.7) red and blue refract
    // through different points and the edge's image fringes, the more the larger the spread.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 40f32.to_radians());
    let mut fringes = Vec::new();
    for dispersion in [0.0f32, 1.0, 3.0] {
        let sphere =
            Material { volume: Some(Volume { thickness: 1.5, ..Default::default() }), dispersion, ..glass(0.0) };
        let mut scene = single_sphere(sphere, vec![], 256);
        scene.materials.push(Material { emissive: Vec3::ONE, ..Material::new("white", Vec3::ZERO, 0.0, 1.0) });
        let mut half = wall_quad(2.0);
        for p in &mut half.positions {
            p.x = p.x.min(0.0);
        }
        scene.meshes.push(half);
        let behind = Mat4::from_translation(Vec3::new(0.0, 0.0, -2.0));
        scene.instances.push(Instance { mesh: 1, material: 1, transform: behind });
        let gpu_scene = renderer.upload(&scene).expect("upload");
        let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
        renderer.render(&gpu_scene, &camera, &[], &settings, &target.target()).expect("render");
        let hdr = renderer.read_back_hdr().expect("read back");
        let fringe = hdr.iter().map(|p| (p[0] - p[2]).abs()).fold(0.0f32, f32::max);
        println!("dispersion {dispersion}: largest |R − B| {fringe:.4}");
        fringes.push(fringe);
    }
    assert!(fringes[0] < 1e-4, "colour fringes without dispersion: {}", fringes[0]);
    assert!(fringes[1] > 0.01, "no colour fringes with dispersion 1: {}", fringes[1]);
    assert!(fringes[2] > 2.0 * fringes[1], "fringes do not grow with the spread: {fringes:?}");
    common::assert_validation_clean(&device);
}

#[test]
fn glass_keeps_what_is_behind_it_upright() {
    // Behind a thin glass sphere (no net refraction) a wall red above y = 0 and blue below: the
    // upper part of the sphere must show red and the lower part blue, in the image as behind.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 40f32.to_radians());
    let mut scene = single_sphere(glass(0.05), vec![], 256);
    for (i, (colour, y)) in
        [(Vec3::new(2.0, 0.0, 0.0), 2.0f32), (Vec3::new(0.0, 0.0, 2.0), -2.0)].into_iter().enumerate()
    {
        scene.materials.push(Material { emissive: colour, ..Material::new("wall", Vec3::ZERO, 0.0, 1.0) });
        scene.meshes.push(wall_quad(2.0));
        let place = Mat4::from_translation(Vec3::new(0.0, y, -3.0));
        scene.instances.push(Instance { mesh: 1 + i, material: 1 + i, transform: place });
    }
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
    renderer.render(&gpu_scene, &camera, &[], &settings, &target.target()).expect("render");
    let hdr = renderer.read_back_hdr().expect("read back");
    let at = |y: u32| hdr[(y * 128 + 64) as usize];
    let (upper, lower) = (at(44), at(84));
    println!("upper {upper:?}, lower {lower:?}");
    assert!(upper[0] > 1.5 && upper[2] < 0.05, "the sphere's upper part shows {upper:?}");
    assert!(lower[2] > 1.5 && lower[0] < 0.05, "the sphere's lower part shows {lower:?}");
    common::assert_validation_clean(&device);
}
