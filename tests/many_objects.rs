//! Many objects: frustum culling leaves out what is outside the view, instancing draws runs of
//! one mesh and material with one call; neither changes a pixel (draw counts and byte-equal
//! images).

mod common;

use glam::{Mat4, Vec3};
use glint::scene::{Instance, Material};
use glint::{Camera, FrameSettings, Light, OffscreenTarget, Renderer};

#[test]
fn objects_outside_the_view_cost_no_draw_and_change_no_pixel() {
    let device = common::gpu();
    // 101 spheres of radius 0.4 one metre apart along X, and one behind the camera.
    let mut scene = glint::scene::demo::single_sphere(Material::default(), Vec::new(), 32);
    scene.instances = (-50..=50)
        .map(|x| Instance {
            mesh: 0,
            material: 0,
            transform: Mat4::from_scale_rotation_translation(
                Vec3::splat(0.4),
                glam::Quat::IDENTITY,
                Vec3::new(x as f32, 0.0, 0.0),
            ),
        })
        .collect();
    scene.instances.push(Instance {
        mesh: 0,
        material: 0,
        transform: Mat4::from_translation(Vec3::new(0.0, 0.0, 20.0)),
    });
    let total = scene.instances.len();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let target = OffscreenTarget::new(&device, 96, 96).expect("target");
    // At z = 10 with a 45° field of view the view spans ±4.1 m at z = 0: spheres −4…4 are in,
    // ±5 straddle the edge, the rest and the one behind the camera (z = 20) are out.
    let camera = Camera {
        eye: Vec3::new(0.0, 0.0, 10.0),
        target: Vec3::ZERO,
        ..Camera::framing(&scene.bounds(), 0.0, 90.0, 45f32.to_radians(), 1.0)
    };
    let lights = [Light::directional(Vec3::new(-0.3, -0.5, -1.0), Vec3::ONE, 3.0)];
    let mut render = |frustum_culling: bool| {
        let settings = FrameSettings { msaa: 1, frustum_culling, ..Default::default() };
        renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()).expect("render");
        (renderer.frame_stats(), target.read_back(&device).expect("read back"))
    };
    let (culled_stats, culled_image) = render(true);
    let (all_stats, all_image) = render(false);
    println!(
        "{total} objects: {} drawn, {} culled (without culling: {} drawn)",
        culled_stats.objects, culled_stats.culled, all_stats.objects
    );
    assert_eq!(all_stats.objects, total);
    assert_eq!(all_stats.culled, 0);
    assert_eq!(culled_stats.objects, 9, "spheres −4…4 are in view");
    assert_eq!(culled_stats.objects + culled_stats.culled, total);
    assert!(culled_image == all_image, "culling changed the image");
    let lit = culled_image.chunks_exact(4).filter(|p| p[3] == 255).count();
    assert!(lit > 300, "the visible spheres cover only {lit} pixels");
    common::assert_validation_clean(&device);
}

#[test]
fn a_thousand_objects_drawn_instanced_equal_a_thousand_draws() {
    let device = common::gpu();
    // A 10 × 10 × 10 block of low-poly spheres: one mesh, two materials in runs of 50 (so 20
    // runs), a mirrored (negative-scale) row that must break runs, and a light.
    let mut scene = glint::scene::demo::single_sphere(Material::default(), Vec::new(), 8);
    scene.materials.push(Material { base_color: glam::Vec4::new(0.8, 0.1, 0.1, 1.0), ..Default::default() });
    scene.instances = (0..1000)
        .map(|i| {
            let (x, y, z) = ((i % 10) as f32, ((i / 10) % 10) as f32, (i / 100) as f32);
            let scale = if y == 9.0 { Vec3::new(-0.35, 0.35, 0.35) } else { Vec3::splat(0.35) };
            let transform = Mat4::from_scale_rotation_translation(
                scale,
                glam::Quat::from_rotation_y(0.3 * x),
                Vec3::new(x - 4.5, y - 4.5, z - 4.5),
            );
            Instance { mesh: 0, material: (i / 50) % 2, transform }
        })
        .collect();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let gpu_scene = renderer.upload(&scene).expect("upload");
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::framing(&scene.bounds(), 30.0, 60.0, 45f32.to_radians(), 1.0);
    let lights = [Light::directional(Vec3::new(-0.3, -0.5, -1.0), Vec3::ONE, 3.0)];
    let mut render = |instancing: bool| {
        let settings = FrameSettings { msaa: 1, instancing, ..Default::default() };
        renderer.render(&gpu_scene, &camera, &lights, &settings, &target.target()).expect("render");
        (renderer.frame_stats(), target.read_back(&device).expect("read back"))
    };
    let (instanced, instanced_image) = render(true);
    let (single, single_image) = render(false);
    println!("1000 objects: {} draw calls instanced, {} without", instanced.draw_calls, single.draw_calls);
    assert_eq!((single.draw_calls, single.objects), (1000, 1000));
    assert_eq!(instanced.objects, 1000);
    // 20 material runs of 50; every tenth row (y = 9) is mirrored and breaks its run in three.
    assert!(instanced.draw_calls <= 60 && instanced.draw_calls >= 20, "{} draw calls", instanced.draw_calls);
    assert!(instanced_image == single_image, "instancing changed the image");
    let covered = instanced_image.chunks_exact(4).filter(|p| p[3] == 255).count();
    assert!(covered > 128 * 128 / 4, "the objects cover only {covered} pixels");
    common::assert_validation_clean(&device);
}
