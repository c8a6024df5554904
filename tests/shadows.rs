//! Shadows against shadow rays: the f64 ray caster (`glint::reference::shadows`) decides per
//! pixel whether each light reaches the point; the GPU's shadow maps must agree outside a
//! penumbra band as wide as their filter, for a directional (cascaded), a spot and a point
//! light, and lit pixels must keep the unshadowed oracle radiance. No acne on a plane lit from
//! 5° to 85°; a cube's shadow touches its base; a masked checker casts a checker.

mod common;

use glam::{DVec3, Mat4, Vec2, Vec3, Vec4};
use glint::reference::shadows::{render, Object, ShadedPixel, Shape};
use glint::scene::texture::{Filter, Image, ImageData, SamplerInfo, Texture, Wrap};
use glint::scene::{AlphaMode, Instance, Mesh, TextureRef};
use glint::{Camera, FrameSettings, Light, Material, OffscreenTarget, Renderer, Scene, Tonemap};

const SIZE: u32 = 256;
/// Half-width of the penumbra band the comparisons leave out (world units): the 3×3 PCF and
/// the normal offset blur an edge over about ±3 texels of the coarsest map these scenes use.
const BAND: f64 = 0.05;

fn quad_y(half: f32, uv: bool) -> Mesh {
    let p = [
        Vec3::new(-half, 0.0, -half),
        Vec3::new(-half, 0.0, half),
        Vec3::new(half, 0.0, half),
        Vec3::new(half, 0.0, -half),
    ];
    Mesh {
        positions: p.to_vec(),
        normals: vec![Vec3::Y; 4],
        uv0: if uv {
            p.iter().map(|q| Vec2::new(q.x / (2.0 * half) + 0.5, q.z / (2.0 * half) + 0.5)).collect()
        } else {
            vec![Vec2::ZERO; 4]
        },
        indices: vec![0, 1, 2, 0, 2, 3],
        ..Default::default()
    }
}

fn cuboid(min: Vec3, max: Vec3) -> Mesh {
    let mut mesh = Mesh::default();
    let (c, h) = ((min + max) * 0.5, (max - min) * 0.5);
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            let t = if axis == 2 { Vec3::X } else { Vec3::Z };
            let b = n.cross(t);
            let base = mesh.positions.len() as u32;
            for (s, r) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                mesh.positions.push(c + (n + t * s + b * r) * h);
                mesh.normals.push(n);
                mesh.uv0.push(Vec2::ZERO);
            }
            // Counter-clockwise seen from outside: t × b = n.
            mesh.indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    mesh
}

/// The GPU scene of the oracle's objects (spheres tessellated finely, checker tiles as a MASK
/// texture with nearest filtering).
fn gpu_scene(objects: &[Object]) -> Scene {
    let mut scene = Scene::default();
    for (i, o) in objects.iter().enumerate() {
        let mut material = o.material.clone();
        let (mesh, transform) = match o.shape {
            Shape::Sphere { center, radius } => {
                (Mesh::uv_sphere(radius as f32, 192, 96), Mat4::from_translation(center.as_vec3()))
            }
            Shape::Cuboid { min, max } => (cuboid(min.as_vec3(), max.as_vec3()), Mat4::IDENTITY),
            Shape::Tile { center, half, checker } => {
                if let Some(cell) = checker {
                    let n = (2.0 * half / cell).round() as u32;
                    let texels: Vec<u8> = (0..n * n)
                        .flat_map(|k| {
                            let (col, row) = (k % n, k / n);
                            let solid = (col + row) % 2 == 0;
                            [255, 255, 255, if solid { 255 } else { 0 }]
                        })
                        .collect();
                    scene.images.push(Image {
                        name: "checker".into(),
                        width: n,
                        height: n,
                        data: ImageData::Rgba8(texels),
                    });
                    let sampler = SamplerInfo {
                        mag: Filter::Nearest,
                        min: Filter::Nearest,
                        mipmap: None,
                        wrap_u: Wrap::ClampToEdge,
                        wrap_v: Wrap::ClampToEdge,
                    };
                    scene.textures.push(Texture { image: scene.images.len() - 1, sampler });
                    material.base_color_texture = Some(TextureRef {
                        texture: scene.textures.len() - 1,
                        tex_coord: 0,
                        transform: Default::default(),
                    });
                    material.alpha_mode = AlphaMode::Mask(0.5);
                }
                material.double_sided = true;
                (quad_y(half as f32, checker.is_some()), Mat4::from_translation(center.as_vec3()))
            }
        };
        scene.meshes.push(mesh);
        scene.materials.push(material);
        scene.instances.push(Instance { mesh: i, material: i, transform });
    }
    scene
}

fn render_gpu(
    renderer: &mut Renderer,
    scene: &Scene,
    camera: &Camera,
    light: Light,
    settings: &FrameSettings,
) -> Vec<[f32; 4]> {
    let device = renderer.device().clone();
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let gpu = renderer.upload(scene).expect("upload");
    renderer.render(&gpu, camera, &[light], settings, &target.target()).expect("render");
    renderer.read_back_hdr().expect("read back")
}

fn settings() -> FrameSettings {
    FrameSettings {
        tonemap: Tonemap::Linear,
        msaa: 1,
        shadow_size: 1024,
        background: Some(Vec3::ZERO),
        ..Default::default()
    }
}

/// Pixels whose 3×3 neighbourhood shows one object (no silhouette).
fn interior(oracle: &[Option<ShadedPixel>], x: u32, y: u32) -> Option<&ShadedPixel> {
    let p = oracle[(y * SIZE + x) as usize].as_ref()?;
    let same = (-1i64..=1).all(|dy| {
        (-1i64..=1).all(|dx| {
            let (nx, ny) = (x as i64 + dx, y as i64 + dy);
            nx >= 0
                && ny >= 0
                && nx < SIZE as i64
                && ny < SIZE as i64
                && oracle[(ny as u32 * SIZE + nx as u32) as usize].as_ref().is_some_and(|q| q.object == p.object)
        })
    });
    same.then_some(p)
}

struct Agreement {
    agree: f64,
    compared: usize,
    shadowed: usize,
    lit_mean: f64,
    lit_p99: f64,
}

fn agreement(gpu: &[[f32; 4]], oracle: &[Option<ShadedPixel>]) -> Agreement {
    let brightest = oracle.iter().flatten().map(|p| p.unshadowed.element_sum()).fold(0.0, f64::max);
    let (mut compared, mut agree, mut shadowed) = (0, 0, 0);
    let mut errors = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(p) = interior(oracle, x, y) else { continue };
            let reference = p.unshadowed.element_sum();
            if p.penumbra[0] || reference < 0.02 * brightest {
                continue;
            }
            let g = gpu[(y * SIZE + x) as usize];
            let g = DVec3::new(g[0] as f64, g[1] as f64, g[2] as f64);
            let gpu_lit = g.element_sum() > 0.5 * reference;
            compared += 1;
            if gpu_lit == p.lit[0] {
                agree += 1;
            }
            if !p.lit[0] {
                shadowed += 1;
            } else {
                errors.push((g - p.unshadowed).abs().element_sum() / reference);
            }
        }
    }
    errors.sort_by(f64::total_cmp);
    let lit_mean = errors.iter().sum::<f64>() / errors.len().max(1) as f64;
    let lit_p99 = errors.get((errors.len() as f64 * 0.99) as usize).copied().unwrap_or(0.0);
    Agreement { agree: agree as f64 / compared.max(1) as f64, compared, shadowed, lit_mean, lit_p99 }
}

fn ground_and_ball() -> Vec<Object> {
    vec![
        Object {
            shape: Shape::Tile { center: DVec3::ZERO, half: 3.0, checker: None },
            material: Material::new("ground", Vec3::splat(0.8), 0.0, 0.9),
        },
        Object {
            shape: Shape::Sphere { center: DVec3::new(0.0, 1.0, 0.0), radius: 0.5 },
            material: Material::new("ball", Vec3::new(0.9, 0.5, 0.3), 0.0, 0.5),
        },
    ]
}

#[test]
fn a_sphere_over_a_plane_casts_the_shadow_rays_find_for_every_light_type() {
    let Some(device) = common::gpu() else { return };
    let mut renderer = Renderer::new(&device).expect("renderer");
    let camera = Camera::look_at(Vec3::new(2.6, 3.2, 4.2), Vec3::new(0.0, 0.3, 0.0), 45f32.to_radians());
    let objects = ground_and_ball();
    let scene = gpu_scene(&objects);
    let lights = [
        ("directional", Light::directional(Vec3::new(-0.45, -1.0, -0.3), Vec3::ONE, 3.0)),
        ("spot", Light::spot(Vec3::new(1.0, 3.2, 0.8), Vec3::new(-1.0, -3.2, -0.8), Vec3::ONE, 40.0, None, 0.35, 0.6)),
        ("point", Light::point(Vec3::new(-0.7, 2.4, 0.5), Vec3::ONE, 15.0, None)),
    ];
    let mut failures = Vec::new();
    for (name, light) in lights {
        let gpu = render_gpu(&mut renderer, &scene, &camera, light, &settings());
        let oracle = render(&objects, &[light], &camera, (SIZE, SIZE), BAND);
        let a = agreement(&gpu, &oracle);
        println!(
            "{name}: {:.3} % of {} px agree lit/shadowed ({} shadowed); lit pixels mean {:.3} %, p99 {:.3} %",
            a.agree * 100.0,
            a.compared,
            a.shadowed,
            a.lit_mean * 100.0,
            a.lit_p99 * 100.0
        );
        if a.agree < 0.995 || a.lit_mean > 0.005 || a.lit_p99 > 0.03 {
            failures.push(name);
        }
        assert!(a.shadowed > 500, "{name}: the shadow covers only {} px", a.shadowed);
        // Without shadows the same pixels must disagree (the metric sees the shadow).
        let off = render_gpu(&mut renderer, &scene, &camera, light, &FrameSettings { shadows: false, ..settings() });
        assert!(agreement(&off, &oracle).agree < 0.99, "{name}: no shadow and yet agreement");
    }
    assert!(failures.is_empty(), "shadow mismatches: {failures:?}");
    common::assert_validation_clean(&device);
}

#[test]
fn no_acne_from_grazing_to_steep_light_and_a_cube_shadow_touches_its_base() {
    let Some(device) = common::gpu() else { return };
    let mut renderer = Renderer::new(&device).expect("renderer");
    let camera = Camera::look_at(Vec3::new(0.5, 2.8, 4.0), Vec3::new(0.0, 0.0, 0.5), 50f32.to_radians());
    let plane = vec![Object {
        shape: Shape::Tile { center: DVec3::ZERO, half: 3.0, checker: None },
        material: Material::new("ground", Vec3::splat(0.8), 0.0, 0.9),
    }];
    let plane_scene = gpu_scene(&plane);
    for elevation in [5.0f32, 30.0, 60.0, 85.0] {
        let e = elevation.to_radians();
        let light = Light::directional(Vec3::new(e.cos() * 0.8, -e.sin(), e.cos() * 0.6), Vec3::ONE, 3.0);
        let gpu = render_gpu(&mut renderer, &plane_scene, &camera, light, &settings());
        let oracle = render(&plane, &[light], &camera, (SIZE, SIZE), BAND);
        let mut darkened = 0;
        let mut lit = 0;
        for y in 0..SIZE {
            for x in 0..SIZE {
                let Some(p) = interior(&oracle, x, y) else { continue };
                let g = gpu[(y * SIZE + x) as usize];
                let reference = p.unshadowed.element_sum();
                lit += 1;
                if ((g[0] + g[1] + g[2]) as f64) < 0.98 * reference {
                    darkened += 1;
                }
            }
        }
        println!("plane lit from {elevation}°: {darkened} of {lit} px darker than the unshadowed oracle");
        assert!(lit > 20_000 && darkened == 0, "acne at {elevation}°: {darkened} px");
    }

    // A unit cube on the plane, the light 35° above the horizon along +X: between the cube's
    // base and 0.3 beyond it every plane pixel is in shadow (the shadow reaches x = 0.5 + cot 35°).
    let cube = vec![
        plane[0].clone(),
        Object {
            shape: Shape::Cuboid { min: DVec3::new(-0.5, 0.0, -0.5), max: DVec3::new(0.5, 1.0, 0.5) },
            material: Material::new("cube", Vec3::splat(0.7), 0.0, 0.8),
        },
    ];
    let e = 35f32.to_radians();
    let light = Light::directional(Vec3::new(e.cos(), -e.sin(), 0.0), Vec3::ONE, 3.0);
    let above = Camera::look_at(Vec3::new(1.2, 3.0, 2.5), Vec3::new(0.8, 0.0, 0.0), 40f32.to_radians());
    let debug = FrameSettings { debug_view: glint::DebugView::Shadows, ..settings() };
    let gpu = render_gpu(&mut renderer, &gpu_scene(&cube), &above, light, &debug);
    let oracle = render(&cube, &[light], &above, (SIZE, SIZE), BAND);
    let (mut gap, mut near_base) = (0.0f64, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(p) = interior(&oracle, x, y) else { continue };
            let beyond = p.position.x - 0.5;
            if p.object != 0 || p.position.z.abs() > 0.4 || !(0.0..0.3).contains(&beyond) {
                continue;
            }
            near_base += 1;
            // The shadows debug view shows visibility × a cascade tint ≤ 1.
            if gpu[(y * SIZE + x) as usize][0] > 0.5 {
                gap = gap.max(beyond);
            }
        }
    }
    // Two texels of the finest cascade that can cover the contact (a 3 m scene in a
    // 1024-texel map: 2 × 6 m / 1024) plus one pixel's footprint.
    let limit = 2.0 * 6.0 / 1024.0 + 0.02;
    println!("cube contact: {near_base} plane px within 0.3 of the base, lit gap {gap:.4} (limit {limit:.4})");
    assert!(near_base > 300, "the contact is not in view");
    assert!(gap <= limit, "the shadow leaves the cube's base by {gap:.4}");
    common::assert_validation_clean(&device);
}

#[test]
fn a_masked_checker_casts_a_checker() {
    let Some(device) = common::gpu() else { return };
    let mut renderer = Renderer::new(&device).expect("renderer");
    let camera = Camera::look_at(Vec3::new(0.3, 3.5, 3.0), Vec3::new(0.0, 0.0, 0.0), 45f32.to_radians());
    let objects = vec![
        Object {
            shape: Shape::Tile { center: DVec3::ZERO, half: 3.0, checker: None },
            material: Material::new("ground", Vec3::splat(0.8), 0.0, 0.9),
        },
        Object {
            shape: Shape::Tile { center: DVec3::new(0.0, 1.2, 0.0), half: 1.0, checker: Some(0.25) },
            material: Material { base_color: Vec4::ONE, ..Material::new("mask", Vec3::ONE, 0.0, 0.9) },
        },
    ];
    let light = Light::directional(Vec3::new(0.2, -1.0, 0.1), Vec3::ONE, 3.0);
    let gpu = render_gpu(&mut renderer, &gpu_scene(&objects), &camera, light, &settings());
    let oracle = render(&objects, &[light], &camera, (SIZE, SIZE), BAND);
    // Only the ground: the checker's own holes show the ground, which the oracle hits too.
    let ground: Vec<Option<ShadedPixel>> = oracle.into_iter().map(|p| p.filter(|p| p.object == 0)).collect();
    let a = agreement(&gpu, &ground);
    println!("checker shadow: {:.3} % of {} px agree ({} shadowed)", a.agree * 100.0, a.compared, a.shadowed);
    assert!(a.shadowed > 1000 && a.compared > 2 * a.shadowed, "the checker's shadow is not in view");
    assert!(a.agree >= 0.995, "the masked caster's shadow is not its checker: {:.3} %", a.agree * 100.0);
    common::assert_validation_clean(&device);
}

#[test]
fn the_ground_contact_shadow_lies_straight_under_the_objects_and_is_transparent_elsewhere() {
    // A sphere floating over the floor level a cube stands on: the ground (at the bounds'
    // bottom, y = 0) must be dark (alpha = strength) where a vertical ray up meets an object,
    // clear (alpha ≈ 0) elsewhere, and the background fully transparent.
    let Some(device) = common::gpu() else { return };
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
    let Some(device) = common::gpu() else { return };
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
    let Some(device) = common::gpu() else { return };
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

#[test]
fn cascades_meet_without_a_seam_along_a_row_of_posts() {
    // A long plane with a post every 4 m seen from eye height under a low sun: the posts'
    // shadows cross every cascade boundary. Outside a band of three texels of the cascade a
    // point falls in (its texels grow with distance; the band is taken as 1 % of the distance
    // from the eye, ≥ 3 texels of any cascade here) the GPU agrees with shadow rays,
    // which a seam — a jump of the boundary at a split — would break.
    let Some(device) = common::gpu() else { return };
    let mut renderer = Renderer::new(&device).expect("renderer");
    let mut objects = vec![Object {
        shape: Shape::Tile { center: DVec3::new(0.0, 0.0, -25.0), half: 30.0, checker: None },
        material: Material::new("ground", Vec3::splat(0.8), 0.0, 0.9),
    }];
    for i in 0..12 {
        let z = -2.0 - 4.0 * i as f64;
        objects.push(Object {
            shape: Shape::Cuboid { min: DVec3::new(-0.5, 0.0, z - 0.5), max: DVec3::new(0.5, 3.0, z + 0.5) },
            material: Material::new("post", Vec3::splat(0.7), 0.0, 0.8),
        });
    }
    let camera = Camera::look_at(Vec3::new(-1.5, 1.7, 3.0), Vec3::new(1.0, 0.2, -20.0), 50f32.to_radians());
    let e = 20f32.to_radians();
    let sun = Light::directional(Vec3::new(e.cos() * 0.95, -e.sin(), e.cos() * 0.3), Vec3::ONE, 3.0);
    let gpu = render_gpu(&mut renderer, &gpu_scene(&objects), &camera, sun, &settings());
    let eye = camera.eye.as_dvec3();
    let oracle = glint::reference::shadows::render_banded(&objects, &[sun], &camera, (SIZE, SIZE), |p| {
        (0.01 * p.distance(eye)).max(BAND)
    });
    let a = agreement(&gpu, &oracle);
    println!(
        "posts: {:.3} % of {} px agree lit/shadowed ({} shadowed); lit mean {:.3} %",
        a.agree * 100.0,
        a.compared,
        a.shadowed,
        a.lit_mean * 100.0
    );
    assert!(a.shadowed > 300, "the posts' shadows are not in view");
    assert!(a.agree >= 0.995, "the cascades' shadow disagrees with shadow rays: {:.3} %", a.agree * 100.0);
    common::assert_validation_clean(&device);
}
