//! The live scene API against uploads of the equivalent `Scene`, byte for byte:
//! - OrientationTest (30-odd instances) with one instance moved, one removed and one added, a
//!   material's factors changed, one light removed and another changed through handles;
//! - a textured glTF (Avocado) rebuilt from nothing through add_texture / add_material /
//!   add_mesh / add_instance;
//! - meshes and materials added and removed between frames (the material table growing past
//!   its buffer), with the removal rules, the deferred release and the incremental updates.

mod common;

use glam::{Mat4, Quat, Vec3, Vec4};
use glint::gpu::Error;
use glint::scene::{Instance, Material, Mesh, Scene};
use glint::{Camera, ColorSpace, FrameSettings, GpuScene, Light, OffscreenTarget, Renderer};

/// Renders `scene` at 128² with one light list, MSAA off; returns RGBA8.
fn render(renderer: &mut Renderer, scene: &GpuScene, camera: &Camera, lights: &[Light]) -> Vec<u8> {
    let device = renderer.device().clone();
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    renderer.render(scene, camera, lights, &settings, &target.target()).expect("render");
    target.read_back(&device).expect("read back")
}

#[test]
fn handle_edits_render_like_the_edited_scene() {
    let device = common::gpu();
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
    let (meshes, materials) = (live.mesh_handles(), live.material_handles());
    assert_eq!((meshes.len(), materials.len()), (scene.meshes.len(), scene.materials.len()));
    let new = live.add_instance(meshes[copied.mesh], materials[copied.material], added).expect("add");
    assert!(live.remove_instance(handles[5]));
    assert!(!live.remove_instance(handles[5]), "a removed handle stays removed");
    assert!(!live.set_instance_transform(handles[5], moved));
    assert_eq!(live.instance_count(), baked.instances.len());
    live.set_material_factors(materials[edited_material], recoloured).expect("set factors");
    let row = std::mem::size_of::<glint::render::gpu_types::GpuMaterial>();
    assert_eq!(live.pending_update_bytes(), row, "one material row (a GpuMaterial) is written, not the table");
    let baked_gpu = renderer.upload(&baked).expect("upload the baked scene");
    let unedited_gpu = renderer.upload(&scene).expect("upload");

    let camera = Camera::framing(&baked.bounds(), 30.0, 70.0, 45f32.to_radians(), 1.0);
    // Lights through handles: the first is recoloured, the second removed; the baked scene is
    // lit by the recoloured one alone.
    let key = Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0);
    let warm = Light { color: Vec3::new(1.0, 0.7, 0.4), intensity: 4.5, ..key };
    for light in live.light_handles() {
        assert!(live.remove_light(light)); // the file's own, if any
    }
    let key_handle = live.add_light(key);
    let fill = live.add_light(Light::point(Vec3::new(0.0, 20.0, 10.0), Vec3::ONE, 500.0, None));
    assert!(live.set_light(key_handle, warm));
    assert!(live.remove_light(fill) && !live.remove_light(fill) && !live.set_light(fill, key));
    assert_eq!(live.lights().last(), Some(&warm));
    let live_lights = live.lights().to_vec();
    let edited = render(&mut renderer, &live, &camera, &live_lights);
    assert_eq!(live.pending_update_bytes(), 0, "the frame wrote the edit");
    let expected = render(&mut renderer, &baked_gpu, &camera, &[warm]);
    let unedited = render(&mut renderer, &unedited_gpu, &camera, &[warm]);
    assert!(edited == expected, "handle edits differ from the baked edits");
    let changed = edited.iter().zip(&unedited).filter(|(a, b)| a != b).count();
    assert!(changed > 200, "the edits must show ({changed} bytes differ from the unedited scene)");
    // The added instance can be moved and removed like the others.
    assert!(live.set_instance_transform(new, Mat4::IDENTITY) && live.remove_instance(new));
    common::assert_validation_clean(&device);
}

#[test]
fn a_textured_scene_built_from_handles_renders_like_its_upload() {
    let device = common::gpu();
    let file = common::assets().join("models/Avocado/glTF/Avocado.gltf");
    let mut scene = glint::scene::gltf::load(&file).unwrap_or_else(|e| panic!("{e}")).scene;
    scene.rig = Default::default(); // instances where the file's nodes put them, unposed
    let mut renderer = Renderer::new(&device).expect("renderer");
    let uploaded = renderer.upload(&scene).expect("upload");

    let mut live = renderer.create_scene().expect("empty scene");
    assert_eq!((live.instance_count(), live.bounds().is_empty()), (0, true));
    // One texture per (scene texture, colour space) a material reads it in.
    let mut textures = std::collections::HashMap::new();
    let mut materials = Vec::new();
    for source in &scene.materials {
        let mut material = source.clone();
        let slots = [
            (&mut material.base_color_texture, ColorSpace::Srgb),
            (&mut material.metallic_roughness_texture, ColorSpace::Linear),
            (&mut material.normal_texture, ColorSpace::Linear),
            (&mut material.occlusion_texture, ColorSpace::Linear),
            (&mut material.emissive_texture, ColorSpace::Srgb),
        ];
        for (slot, color) in slots {
            let Some(reference) = slot.as_mut() else { continue };
            let texture = &scene.textures[reference.texture];
            let handle = *textures.entry((reference.texture, color)).or_insert_with(|| {
                live.add_texture(&scene.images[texture.image], texture.sampler, color).expect("add texture")
            });
            reference.texture = handle.index();
        }
        materials.push(live.add_material(&material).expect("add material"));
    }
    assert!(textures.len() >= 3, "Avocado has base colour, metallic-roughness and normal textures");
    let meshes: Vec<_> = scene.meshes.iter().map(|m| live.add_mesh(m).expect("add mesh")).collect();
    for instance in &scene.instances {
        live.add_instance(meshes[instance.mesh], materials[instance.material], instance.transform).expect("add");
    }
    assert_eq!(live.triangle_count(), uploaded.triangle_count());

    let camera = Camera::framing(&scene.bounds(), 30.0, 70.0, 45f32.to_radians(), 1.0);
    let lights = [Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0)];
    let built = render(&mut renderer, &live, &camera, &lights);
    let expected = render(&mut renderer, &uploaded, &camera, &lights);
    let covered = expected.chunks_exact(4).filter(|p| p[3] > 0).count();
    assert!(covered > 2000, "the avocado covers {covered} pixels");
    assert!(built == expected, "the scene built through handles differs from its upload");

    // A texture in the wrong colour space for its slot is refused with the reason.
    let linear = *textures.keys().find(|(_, c)| *c == ColorSpace::Linear).expect("a linear texture");
    let mut wrong = scene.materials[0].clone();
    wrong.base_color_texture.as_mut().expect("Avocado's base colour texture").texture = textures[&linear].index();
    let error = live.add_material(&wrong).expect_err("a linear texture as base colour");
    assert!(error.to_string().contains("base colour texture is linear"), "{error}");

    // The upload kept only the channels its materials read: Avocado's metallic-roughness map
    // (green and blue) serves that slot again, and a slot reading red as well is refused.
    let mut uploaded = uploaded;
    let reference = scene.materials[0].metallic_roughness_texture.expect("Avocado's metallic-roughness texture");
    let mut packed = Vec::new();
    for handle in uploaded.texture_handles() {
        let mut as_normal = scene.materials[0].clone();
        as_normal.normal_texture = Some(glint::scene::TextureRef { texture: handle.index(), ..reference });
        if let Err(error) = uploaded.add_material(&as_normal) {
            if error.to_string().contains("only the channels") {
                packed.push(handle);
            }
        }
    }
    assert_eq!(packed.len(), 1, "one texture (metallic-roughness) was packed");
    let mut as_metallic_roughness = scene.materials[0].clone();
    as_metallic_roughness.metallic_roughness_texture =
        Some(glint::scene::TextureRef { texture: packed[0].index(), ..reference });
    uploaded.add_material(&as_metallic_roughness).expect("the packed texture in the slot it was packed for");
    common::assert_validation_clean(&device);
}

#[test]
fn meshes_and_materials_come_and_go_between_frames() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let mut live = renderer.create_scene().expect("empty scene");
    let camera = Camera {
        eye: Vec3::new(0.0, 0.0, 12.0),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fov_y: 0.9,
        near: 0.1,
        far: None,
        orthographic: None,
    };
    let lights = [Light::directional(Vec3::new(-0.3, -0.6, -1.0), Vec3::ONE, 3.0)];
    let sphere = Mesh::uv_sphere(0.45, 16, 8);
    let sphere_handle = live.add_mesh(&sphere).expect("add mesh");
    // 40 materials, 40 spheres: the material table (16 rows at first) is replaced twice, while
    // frames are drawn in between.
    let colour = |i: usize| Material {
        base_color: Vec4::new((i % 5) as f32 / 4.0, (i / 5 % 4) as f32 / 3.0, 0.5, 1.0),
        roughness: 0.2 + 0.02 * i as f32,
        metallic: (i % 2) as f32,
        ..Default::default()
    };
    let place = |i: usize| Mat4::from_translation(Vec3::new((i % 8) as f32 - 3.5, (i / 8) as f32 - 2.0, 0.0));
    let mut instances = Vec::new();
    for i in 0..40 {
        let material = live.add_material(&colour(i)).expect("add material");
        instances.push(live.add_instance(sphere_handle, material, place(i)).expect("add instance"));
        if i % 7 == 0 {
            render(&mut renderer, &live, &camera, &lights);
        }
    }
    let frame = render(&mut renderer, &live, &camera, &lights);
    let baked = Scene {
        meshes: vec![sphere.clone()],
        materials: (0..40).map(colour).collect(),
        instances: (0..40).map(|i| Instance { mesh: 0, material: i, transform: place(i) }).collect(),
        ..Default::default()
    };
    let baked_gpu = renderer.upload(&baked).expect("upload");
    let expected = render(&mut renderer, &baked_gpu, &camera, &lights);
    assert!(frame == expected, "40 materials added between frames differ from their upload");

    // A mesh or material in use cannot go; once its instances are gone, it can.
    let small = live.add_mesh(&Mesh::uv_sphere(0.4, 6, 3)).expect("add cube");
    let red = live.add_material(&colour(3)).expect("add material");
    let on_top = live.add_instance(small, red, Mat4::from_translation(Vec3::new(0.0, 0.0, 2.0))).expect("add");
    assert!(matches!(live.remove_mesh(small), Err(Error::InUse { users: 1, .. })));
    assert!(matches!(live.remove_material(red), Err(Error::InUse { users: 1, .. })));
    let with_cube = render(&mut renderer, &live, &camera, &lights);
    assert!(with_cube != frame, "the added cube shows");
    assert!(live.remove_instance(on_top));
    live.remove_mesh(small).expect("unused mesh");
    live.remove_material(red).expect("unused material");
    assert!(matches!(live.remove_mesh(small), Err(Error::InvalidHandle { kind: "mesh" })));
    assert!(matches!(live.add_instance(small, red, Mat4::IDENTITY), Err(Error::InvalidHandle { .. })));
    // The cube's buffers were read by the last frame: kept until both frame slots moved on.
    assert!(live.retired_resources() >= 1, "the removed mesh is kept for the frame in flight");
    let without_cube = render(&mut renderer, &live, &camera, &lights);
    assert!(without_cube == frame, "removing the cube restores the frame");
    render(&mut renderer, &live, &camera, &lights);
    assert_eq!(live.retired_resources(), 0, "released once no frame in flight can read it");
    common::assert_validation_clean(&device);
}
