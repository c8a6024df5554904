//! White furnace: in a uniform environment of radiance 1 a white sphere must reflect 1 —
//! nothing created, almost nothing lost — for dielectrics and metals at every roughness, with
//! multiple-scattering compensation on (Fdez-Agüera 2019). Without it the loss is reported.

mod common;

use std::sync::Arc;

use glam::{Vec3, Vec4};
use glint::scene::demo::single_sphere;
use glint::scene::environment::EnvironmentImage;
use glint::{Camera, FrameSettings, Material, OffscreenTarget, Renderer, Tonemap};

const SIZE: u32 = 128;

#[test]
fn white_furnace() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let environment = renderer.bake_environment(&EnvironmentImage::uniform(256, 128, Vec3::ONE)).expect("bake");
    renderer.set_environment(Some(Arc::new(environment)));
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 3.5), Vec3::ZERO, 45f32.to_radians());
    let mut failures = Vec::new();
    for metallic in [0.0, 1.0] {
        for roughness in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let mut row = Vec::new();
            for multiscatter in [true, false] {
                let mut material = Material::new("white", Vec3::ONE, metallic, roughness);
                material.base_color = Vec4::ONE;
                let scene = single_sphere(material, vec![], 256);
                let gpu_scene = renderer.upload(&scene).expect("upload");
                let settings = FrameSettings {
                    tonemap: Tonemap::Linear,
                    msaa: 1,
                    multiscatter,
                    background: None,
                    ..Default::default()
                };
                renderer.render(&gpu_scene, &camera, &[], &settings, &target.target()).expect("render");
                let hdr = renderer.read_back_hdr().expect("read back");
                // Mean over fully covered pixels (the silhouette excluded), all channels.
                let covered: Vec<f32> = hdr.iter().filter(|p| p[3] >= 1.0).flat_map(|p| [p[0], p[1], p[2]]).collect();
                assert!(covered.len() > 3 * 3000, "sphere too small");
                let mean = covered.iter().map(|&c| c as f64).sum::<f64>() / covered.len() as f64;
                row.push(mean);
                if multiscatter && !(0.98..=1.005).contains(&mean) {
                    failures.push(format!("metallic {metallic} roughness {roughness}: {mean:.4}"));
                }
            }
            println!(
                "metallic {metallic} roughness {roughness:.2}: multi-scatter on {:.4}, off {:.4} (loss {:.2} %)",
                row[0],
                row[1],
                (1.0 - row[1]) * 100.0
            );
        }
    }
    // The Lambert term alone (irradiance × diffuse colour) of a white dielectric: exactly the
    // environment's radiance when the irradiance map holds E/π.
    for roughness in [0.0, 0.5, 1.0] {
        let scene = single_sphere(Material::new("white", Vec3::ONE, 0.0, roughness), vec![], 256);
        let gpu_scene = renderer.upload(&scene).expect("upload");
        let settings = FrameSettings {
            tonemap: Tonemap::Linear,
            msaa: 1,
            debug_view: glint::DebugView::Diffuse,
            ..Default::default()
        };
        renderer.render(&gpu_scene, &camera, &[], &settings, &target.target()).expect("render");
        let hdr = renderer.read_back_hdr().expect("read back");
        let covered: Vec<f32> = hdr.iter().filter(|p| p[3] >= 1.0).flat_map(|p| [p[0], p[1], p[2]]).collect();
        let mean = covered.iter().map(|&c| c as f64).sum::<f64>() / covered.len() as f64;
        println!("diffuse term alone, roughness {roughness}: {mean:.4}");
        if (mean - 1.0).abs() > 0.005 {
            failures.push(format!("diffuse term at roughness {roughness}: {mean:.4}"));
        }
    }
    assert!(failures.is_empty(), "furnace failures: {failures:?}");
    common::assert_validation_clean(&device);
}

#[test]
fn skybox_shows_the_environment_where_design_md_puts_it() {
    // An environment coloured by direction: red towards +X, blue towards +Z, green up, grey
    // elsewhere. Looking along an axis, the skybox's centre pixel must show that axis's colour;
    // --env-rotation 90 (+Z towards +X) must bring the blue +Z side to +X.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let env = EnvironmentImage::from_fn(256, 128, |d| {
        if d.x > 0.8 {
            Vec3::new(1.0, 0.0, 0.0)
        } else if d.z > 0.8 {
            Vec3::new(0.0, 0.0, 1.0)
        } else if d.y > 0.8 {
            Vec3::new(0.0, 1.0, 0.0)
        } else {
            Vec3::splat(0.2)
        }
    });
    renderer.set_environment(Some(Arc::new(renderer.bake_environment(&env).expect("bake"))));
    let empty = renderer.upload(&glint::Scene::default()).expect("upload");
    let target = OffscreenTarget::new(&device, 33, 33).expect("target");
    let mut centre = |look: Vec3, rotation: f32| -> [f32; 3] {
        let camera =
            Camera { up: if look.y.abs() > 0.9 { Vec3::Z } else { Vec3::Y }, ..Camera::look_at(Vec3::ZERO, look, 0.3) };
        let settings = FrameSettings {
            tonemap: Tonemap::Linear,
            msaa: 1,
            skybox: Some(0.0),
            environment_rotation_deg: rotation,
            ..Default::default()
        };
        renderer.render(&empty, &camera, &[], &settings, &target.target()).expect("render");
        let p = renderer.read_back_hdr().expect("read back")[16 * 33 + 16];
        [p[0], p[1], p[2]]
    };
    let (x, z, y) = (centre(Vec3::X, 0.0), centre(Vec3::Z, 0.0), centre(Vec3::Y, 0.0));
    println!("+X {x:?}, +Z {z:?}, +Y {y:?}");
    assert!(x[0] > 0.9 && x[2] < 0.1, "+X shows red");
    assert!(z[2] > 0.9 && z[0] < 0.1, "+Z shows blue");
    assert!(y[1] > 0.9, "+Y shows green");
    let rotated = centre(Vec3::X, 90.0);
    println!("+X with --env-rotation 90: {rotated:?}");
    assert!(rotated[2] > 0.9 && rotated[0] < 0.1, "rotation 90° brings +Z to +X");
    common::assert_validation_clean(&device);
}
