//! Editing an uploaded scene through handles equals uploading the edited scene: OrientationTest
//! (a glTF with 30-odd instances) with one instance moved, one removed and one added, a
//! material's factors changed and a light left out, renders byte-identically to the same file's
//! scene with those edits made before upload.

mod common;

use glam::{Mat4, Quat, Vec3};
use glint::scene::Instance;
use glint::{Camera, FrameSettings, Light, OffscreenTarget, Renderer};

#[test]
fn handle_edits_render_like_the_edited_scene() {
    let Some(device) = common::gpu() else { return };
    let file = common::assets().join("models/OrientationTest/glTF/OrientationTest.gltf");
    let scene = glint::scene::gltf::load(&file).unwrap_or_else(|e| panic!("{e}")).scene;
    assert!(scene.instances.len() > 10, "{} instances", scene.instances.len());
    let moved =
        Mat4::from_scale_rotation_translation(Vec3::splat(1.5), Quat::from_rotation_z(0.7), Vec3::new(2.0, 8.0, 0.0));
    let added = Mat4::from_translation(Vec3::new(-6.0, -8.0, 3.0));

    // The edits baked into the scene before upload (as a scene built in code: the node hierarchy
    // would re-place the instances at upload).
    let mut baked = scene.clone();
    baked.rig = Default::default();
    baked.instances[3].transform = moved;
    let copied = baked.instances[0].clone();
    baked.instances.push(Instance { transform: added, ..copied });
    baked.instances.remove(5);
    let recoloured = glint::MaterialFactors {
        base_color: glam::Vec4::new(0.1, 0.8, 0.2, 1.0),
        metallic: 1.0,
        roughness: 0.3,
        emissive: Vec3::new(0.0, 0.0, 0.2),
    };
    let edited_material = 1;
    let users = baked.instances.iter().filter(|i| i.material == edited_material).count();
    assert!(users > 0, "no instance uses material {edited_material}");
    let m = &mut baked.materials[edited_material];
    (m.base_color, m.metallic, m.roughness, m.emissive) =
        (recoloured.base_color, recoloured.metallic, recoloured.roughness, recoloured.emissive);

    let mut renderer = Renderer::new(&device).expect("renderer");
    let mut live = renderer.upload(&scene).expect("upload");
    let handles = live.instance_handles();
    assert!(live.set_instance_transform(handles[3], moved));
    let new = live.add_instance(copied.mesh, copied.material, added).expect("add");
    assert!(live.remove_instance(handles[5]));
    assert!(!live.remove_instance(handles[5]), "a removed handle stays removed");
    assert!(!live.set_instance_transform(handles[5], moved));
    assert_eq!(live.instance_count(), baked.instances.len());
    assert!(live.add_instance(999, 0, added).is_err(), "an unknown mesh is refused");
    live.set_material_factors(edited_material, recoloured).expect("set factors");
    assert!(live.set_material_factors(999, recoloured).is_err(), "an unknown material is refused");
    let baked_gpu = renderer.upload(&baked).expect("upload the baked scene");
    let unedited_gpu = renderer.upload(&scene).expect("upload");

    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::framing(&baked.bounds(), 30.0, 70.0, 45f32.to_radians(), 1.0);
    let lights = [
        Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0),
        Light::point(Vec3::new(0.0, 20.0, 10.0), Vec3::ONE, 500.0, None),
    ];
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    let mut render = |scene: &glint::GpuScene, lights: &[Light]| {
        renderer.render(scene, &camera, lights, &settings, &target.target()).expect("render");
        target.read_back(&device).expect("read back")
    };
    // "Light removed": lights are per frame; the second one is left out of both frames.
    let edited = render(&live, &lights[..1]);
    let expected = render(&baked_gpu, &lights[..1]);
    let unedited = render(&unedited_gpu, &lights[..1]);
    assert!(edited == expected, "handle edits differ from the baked edits");
    let changed = edited.iter().zip(&unedited).filter(|(a, b)| a != b).count();
    assert!(changed > 200, "the edits must show ({changed} bytes differ from the unedited scene)");
    // The added instance can be moved and removed like the others.
    assert!(live.set_instance_transform(new, Mat4::IDENTITY) && live.remove_instance(new));
    common::assert_validation_clean(&device);
}
