//! The ground contact shadow (dark exactly under the objects, transparent elsewhere, following
//! the pose) and the shadow maps' caching (rendered again only when what they show changes).

mod common;

use common::shadow_scene::*;
use glam::{DVec3, Mat4, Vec3};
use glint::reference::shadows::{Object, Shape};
use glint::{Camera, FrameSettings, Light, Material, OffscreenTarget, Renderer};

#[test]
fn the_ground_contact_shadow_lies_straight_under_the_objects_and_is_transparent_elsewhere() {
    // A sphere floating over the floor level a cube stands on: the ground (at the bounds'
    // bottom, y = 0) must be dark (alpha = strength) where a vertical ray up meets an object,
    // clear (alpha ≈ 0) elsewhere, and the background fully transparent.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let objects = vec![
        Object {
            shape: Shape::Sphere { center: DVec3::new(0.0, 1.2, 0.0), radius: 0.5 },
            material: Material::new("ball", Vec3::splat(0.8), 0.0, 0.5),
        },
        Object {
            shape: Shape::Cuboid { min: DVec3::new(1.5, 0.0, -0.5), max: DVec3::new(2.5, 1.0, 0.5) },
            material: Material::new("cube", Vec3::splat(0.8), 0.0, 0.5),
        },
    ];
    let camera = Camera::look_at(Vec3::new(0.6, 2.4, 4.5), Vec3::new(0.6, 0.2, 0.0), 45f32.to_radians());
    let strength = 0.9;
    let settings = FrameSettings { ground: Some(strength), background: None, shadows: false, ..settings() };
    let sun = Light::directional(Vec3::new(-0.3, -1.0, -0.4), Vec3::ONE, 1.0);
    let gpu = render_gpu(&mut renderer, &gpu_scene(&objects), &camera, Light { intensity: 0.0, ..sun }, &settings);
    let straight_down = Light::directional(Vec3::NEG_Y, Vec3::ONE, 1.0);
    let eye = camera.eye.as_dvec3();
    let (mut compared, mut agree, mut dark, mut background) = (0, 0, 0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let d = glint::reference::raycast::pixel_ray(&camera, SIZE, SIZE, x, y);
            let alpha = gpu[(y * SIZE + x) as usize][3] as f64;
            let t = -eye.y / d.y;
            let object = glint::reference::shadows::intersect(&objects, eye, d);
            if object.is_some_and(|(_, s, _)| t <= 0.0 || s < t) {
                continue; // an object in front
            }
            let p = eye + d * t;
            // Past the ground's square (1.5 × the scene's larger half-size about its centre).
            if t <= 0.0 || (p.x - 1.0).abs() > 2.3 || p.z.abs() > 2.3 {
                background += 1;
                assert_eq!(alpha, 0.0, "the background at ({x}, {y}) is not transparent");
                continue;
            }
            if (p.x - 1.0).abs() > 1.4 || p.z.abs() > 1.4 {
                continue; // where the ground fades out
            }
            let lit = glint::reference::shadows::visible(&objects, &straight_down, p, DVec3::Y);
            let near_edge = (0..12).any(|k| {
                let a = k as f64 * std::f64::consts::TAU / 12.0;
                let q = p + DVec3::new(a.cos(), 0.0, a.sin()) * BAND;
                glint::reference::shadows::visible(&objects, &straight_down, q, DVec3::Y) != lit
            });
            if near_edge {
                continue;
            }
            compared += 1;
            let gpu_dark = alpha > 0.5 * strength as f64;
            if gpu_dark != lit {
                agree += 1;
            }
            if !lit {
                dark += 1;
                assert!((alpha - strength as f64).abs() < 0.05, "({x}, {y}): shadowed ground alpha {alpha}");
            } else {
                assert!(alpha < 0.02, "({x}, {y}): unshadowed ground alpha {alpha}");
            }
        }
    }
    println!("ground: {agree} of {compared} px agree ({dark} in the contact shadow), {background} background px");
    assert!(dark > 500 && compared > 5 * dark && background > 1000, "the scene is not in view");
    assert_eq!(agree, compared);
    common::assert_validation_clean(&device);
}

#[test]
fn shadow_maps_render_again_only_when_what_they_show_changes() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 64, 64).expect("target");
    let mut scene = renderer.upload(&gpu_scene(&ground_and_ball())).expect("upload");
    let camera = Camera::look_at(Vec3::new(2.6, 3.2, 4.2), Vec3::new(0.0, 0.3, 0.0), 45f32.to_radians());
    let spot = Light::spot(Vec3::new(1.0, 3.2, 0.8), Vec3::new(-1.0, -3.2, -0.8), Vec3::ONE, 40.0, None, 0.35, 0.6);
    let sun = Light::directional(Vec3::new(-0.45, -1.0, -0.3), Vec3::ONE, 3.0);
    let s = settings();
    let rendered = |renderer: &mut Renderer, scene: &glint::GpuScene, camera: &Camera, lights: &[Light]| {
        renderer.render(scene, camera, lights, &s, &target.target()).expect("render");
        renderer.frame_stats().shadow_layers_rendered
    };
    assert_eq!(rendered(&mut renderer, &scene, &camera, &[spot]), 1, "the first frame renders the spot's map");
    assert_eq!(rendered(&mut renderer, &scene, &camera, &[spot]), 0, "an unchanged frame renders none");
    // A spot's map does not depend on the camera; a directional light's cascades do.
    let moved_camera = Camera { eye: camera.eye + Vec3::new(0.3, 0.0, 0.0), ..camera };
    assert_eq!(rendered(&mut renderer, &scene, &moved_camera, &[spot]), 0);
    assert_eq!(rendered(&mut renderer, &scene, &camera, &[sun]), 4, "four cascades");
    assert_eq!(rendered(&mut renderer, &scene, &camera, &[sun]), 0);
    assert_eq!(rendered(&mut renderer, &scene, &moved_camera, &[sun]), 4);
    // Moving a caster renders them again.
    let ball = scene.instance_handles()[1];
    assert!(scene.set_instance_transform(ball, Mat4::from_translation(Vec3::new(0.3, 1.0, 0.0))));
    assert_eq!(rendered(&mut renderer, &scene, &moved_camera, &[sun]), 4);
    assert_eq!(rendered(&mut renderer, &scene, &moved_camera, &[sun]), 0);
    common::assert_validation_clean(&device);
}

#[test]
fn the_ground_shadow_follows_the_pose() {
    // The Fox walking: its ground shadow after moving from one pose to another is the shadow a
    // fresh renderer draws for that pose directly, and differs from the first pose's.
    let device = common::gpu();
    let fox = glint::scene::gltf::load(&common::assets().join("models/Fox/glTF-Binary/Fox.glb")).expect("Fox").scene;
    let walk = fox.animations.iter().position(|a| a.name == "Walk").expect("a Walk clip");
    let camera = Camera::look_at(Vec3::new(60.0, 80.0, 220.0), Vec3::new(0.0, 30.0, 0.0), 40f32.to_radians());
    let settings = FrameSettings { ground: Some(1.0), background: None, ..settings() };
    let ground_alpha = |renderer: &mut Renderer, scene: &mut glint::GpuScene, time: f32| {
        scene.pose(Some((walk, time)));
        let target = OffscreenTarget::new(&device, 128, 128).expect("target");
        renderer.render(scene, &camera, &[], &settings, &target.target()).expect("render");
        renderer.read_back_hdr().expect("read back").iter().map(|p| p[3]).collect::<Vec<f32>>()
    };
    let mut renderer = Renderer::new(&device).expect("renderer");
    let mut scene = renderer.upload(&fox).expect("upload");
    let first = ground_alpha(&mut renderer, &mut scene, 0.0);
    let moved = ground_alpha(&mut renderer, &mut scene, 0.4);
    let mut fresh_renderer = Renderer::new(&device).expect("renderer");
    let mut fresh_scene = fresh_renderer.upload(&fox).expect("upload");
    let direct = ground_alpha(&mut fresh_renderer, &mut fresh_scene, 0.4);
    let changed = first.iter().zip(&moved).filter(|(a, b)| (*a - *b).abs() > 0.1).count();
    let stale = moved.iter().zip(&direct).filter(|(a, b)| (*a - *b).abs() > 1e-3).count();
    println!("the walk moves the ground shadow in {changed} px; {stale} px differ from a fresh render");
    assert!(changed > 20, "the ground shadow did not move with the pose");
    assert_eq!(stale, 0, "the ground shadow kept an old pose");
    common::assert_validation_clean(&device);
}
