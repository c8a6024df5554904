//! Frustum culling: objects outside the view are not drawn (draw counts), and leaving them out
//! changes no pixel.

mod common;

use glam::{Mat4, Vec3};
use glint::scene::{Instance, Material};
use glint::{Camera, FrameSettings, Light, OffscreenTarget, Renderer};

#[test]
fn objects_outside_the_view_cost_no_draw_and_change_no_pixel() {
    let Some(device) = common::gpu() else { return };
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
        culled_stats.draws, culled_stats.culled, all_stats.draws
    );
    assert_eq!(all_stats.draws, total);
    assert_eq!(all_stats.culled, 0);
    assert!((9..=11).contains(&culled_stats.draws), "{} draws with culling", culled_stats.draws);
    assert_eq!(culled_stats.draws + culled_stats.culled, total);
    assert!(culled_image == all_image, "culling changed the image");
    let lit = culled_image.chunks_exact(4).filter(|p| p[3] == 255).count();
    assert!(lit > 300, "the visible spheres cover only {lit} pixels");
    common::assert_validation_clean(&device);
}
