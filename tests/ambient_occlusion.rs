//! Screen-space ambient occlusion against rays: the f64 ray caster
//! (`glint::reference::ambient_occlusion`, itself checked against the closed form of a floor in
//! front of a wall) gives each pixel's cosine-weighted visibility within the radius; the GPU's
//! GTAO must agree on a floor with a wall and a box, computed at full and at half resolution,
//! stay open on a plane seen from grazing to steep, dim only the environment light (by exactly
//! its visibility), and be computed again only when the view changes (which the frame's pass
//! timings show as well).

mod common;

use common::shadow_scene::{gpu_scene, SIZE};
use glam::{DVec3, Vec3};
use glint::reference::ambient_occlusion::{render, OccludedPixel};
use glint::reference::shadows::{Object, Shape};
use glint::scene::environment::EnvironmentImage;
use glint::{
    Camera, DebugView, FrameSettings, Light, Material, OffscreenTarget, Renderer, Scene, SsaoResolution, Tonemap,
};

const RADIUS: f32 = 0.5;
/// The GPU's fade of occluders over the last fifth of the radius (gtao.frag).
const FADE_START: f64 = 0.8;

fn settings(debug_view: DebugView) -> FrameSettings {
    FrameSettings {
        tonemap: Tonemap::Linear,
        msaa: 1,
        background: Some(Vec3::ZERO),
        shadows: false,
        ssao: true,
        ssao_radius: Some(RADIUS),
        debug_view,
        ..Default::default()
    }
}

fn grey(name: &str) -> Material {
    Material::new(name, Vec3::splat(0.8), 0.0, 1.0)
}

fn floor_wall_and_box() -> Vec<Object> {
    vec![
        Object { shape: Shape::Tile { center: DVec3::ZERO, half: 4.0, checker: None }, material: grey("floor") },
        Object {
            shape: Shape::Cuboid { min: DVec3::new(-4.0, 0.0, -2.0), max: DVec3::new(4.0, 2.5, -1.5) },
            material: grey("wall"),
        },
        Object {
            shape: Shape::Cuboid { min: DVec3::new(0.3, 0.0, -0.6), max: DVec3::new(0.9, 0.6, 0.0) },
            material: grey("box"),
        },
    ]
}

/// Width and height in pixels.
type Size = (u32, u32);

/// The red channel of each pixel of a SIZE² frame (the debug views write grey values).
fn render_red(
    renderer: &mut Renderer,
    scene: &Scene,
    camera: &Camera,
    lights: &[Light],
    s: &FrameSettings,
) -> Vec<f64> {
    render_red_at((SIZE, SIZE), renderer, scene, camera, lights, s)
}

/// The red channel of each pixel of a frame of `size`.
fn render_red_at(
    (w, h): Size,
    renderer: &mut Renderer,
    scene: &Scene,
    camera: &Camera,
    lights: &[Light],
    s: &FrameSettings,
) -> Vec<f64> {
    let device = renderer.device().clone();
    let target = OffscreenTarget::new(&device, w, h).expect("target");
    let gpu = renderer.upload(scene).expect("upload");
    renderer.render(&gpu, camera, lights, s, &target.target()).expect("render");
    renderer.read_back_hdr().expect("read back").iter().map(|p| p[0] as f64).collect()
}

/// Pixels whose 5×5 neighbourhood shows one object (GTAO rebuilds normals from neighbours and
/// the denoiser spans 4×4).
fn interior(oracle: &[Option<OccludedPixel>], (w, h): Size, x: u32, y: u32) -> Option<&OccludedPixel> {
    let p = oracle[(y * w + x) as usize].as_ref()?;
    let same = (-2i64..=2).all(|dy| {
        (-2i64..=2).all(|dx| {
            let (nx, ny) = (x as i64 + dx, y as i64 + dy);
            (0..w as i64).contains(&nx)
                && (0..h as i64).contains(&ny)
                && oracle[(ny as u32 * w + nx as u32) as usize].as_ref().is_some_and(|q| q.object == p.object)
        })
    });
    same.then_some(p)
}

struct Comparison {
    compared: usize,
    mean: f64,
    p95: f64,
    /// Over the pixels the rays find at least 10 % occluded.
    occluded: usize,
    occluded_mean: f64,
}

fn compare(gpu: &[f64], oracle: &[Option<OccludedPixel>], (w, h): Size) -> Comparison {
    let mut errors = Vec::new();
    let mut occluded = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let Some(p) = interior(oracle, (w, h), x, y) else { continue };
            let e = (gpu[(y * w + x) as usize] - p.visibility).abs();
            errors.push(e);
            if p.visibility < 0.9 {
                occluded.push(e);
            }
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let (compared, mean_all, occluded_mean) = (errors.len(), mean(&errors), mean(&occluded));
    errors.sort_by(f64::total_cmp);
    let p95 = errors.get(errors.len() * 95 / 100).copied().unwrap_or(0.0);
    Comparison { compared, mean: mean_all, p95, occluded: occluded.len(), occluded_mean }
}

/// The GPU's visibility beside the rays', for a look (target/test-artefacts).
fn save_side_by_side(file: &str, gpu: &[f64], oracle: &[Option<OccludedPixel>], (w, h): Size) {
    let mut image = image::GrayImage::new(2 * w, h);
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            let rays = oracle[i].map_or(0.0, |p| p.visibility);
            image.put_pixel(x, y, image::Luma([(gpu[i].clamp(0.0, 1.0) * 255.0).round() as u8]));
            image.put_pixel(w + x, y, image::Luma([(rays * 255.0).round() as u8]));
        }
    }
    image.save(common::artefact_dir("ambient_occlusion").join(file)).expect("save");
}

#[test]
fn gtao_matches_ray_cast_visibility_at_a_wall_and_around_a_box() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let objects = floor_wall_and_box();
    let scene = gpu_scene(&objects);
    let mut failures = Vec::new();
    for (view, eye) in [("front", Vec3::new(0.2, 1.4, 2.4)), ("side", Vec3::new(2.3, 1.1, 1.6))] {
        let camera = Camera::look_at(eye, Vec3::new(0.3, 0.2, -0.8), 50f32.to_radians());
        let oracle = render(&objects, &camera, (SIZE, SIZE), RADIUS as f64, FADE_START, 24);
        // An odd size too: the half-resolution texels then round up at the right and bottom.
        let odd = (SIZE - 1, SIZE - 3);
        let odd_oracle = render(&objects, &camera, odd, RADIUS as f64, FADE_START, 24);
        let mut images = Vec::new();
        let runs = [
            ("full resolution", SsaoResolution::Full, (SIZE, SIZE), &oracle),
            ("half resolution", SsaoResolution::Half, (SIZE, SIZE), &oracle),
            ("half resolution, odd size", SsaoResolution::Half, odd, &odd_oracle),
        ];
        for (label, ssao_resolution, size, oracle) in runs {
            let name = format!("{view}, {label}");
            let s = FrameSettings { ssao_resolution, ..settings(DebugView::AmbientOcclusion) };
            let gpu = render_red_at(size, &mut renderer, &scene, &camera, &[], &s);
            let c = compare(&gpu, oracle, size);
            save_side_by_side(
                &format!("{view}-{}.png", label.replace(", ", "-").replace(' ', "-")),
                &gpu,
                oracle,
                size,
            );
            println!(
                "{name}: {} px, |GPU − rays| mean {:.4}, p95 {:.4}; {} occluded px, mean {:.4}",
                c.compared, c.mean, c.p95, c.occluded, c.occluded_mean
            );
            assert!(c.occluded > 2000, "{name}: only {} px are occluded", c.occluded);
            if c.mean > 0.015 || c.p95 > 0.07 || c.occluded_mean > 0.06 {
                failures.push(name);
            }
            images.push(gpu);
        }
        assert_ne!(images[0], images[1], "{view}: half resolution drew the full-resolution image");
        let name = view;
        // Without it every pixel shows 1, which the comparison must see.
        let off = render_red(
            &mut renderer,
            &scene,
            &camera,
            &[],
            &FrameSettings { ssao: false, ..settings(DebugView::AmbientOcclusion) },
        );
        assert!(compare(&off, &oracle, (SIZE, SIZE)).occluded_mean > 0.1, "{name}: no occlusion and yet agreement");
    }
    assert!(failures.is_empty(), "ambient occlusion mismatches: {failures:?}");
    common::assert_validation_clean(&device);
}

#[test]
fn an_open_plane_stays_unoccluded_from_grazing_to_steep_views() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let objects =
        vec![Object { shape: Shape::Tile { center: DVec3::ZERO, half: 4.0, checker: None }, material: grey("floor") }];
    let scene = gpu_scene(&objects);
    for (height, ssao_resolution) in
        [0.15f32, 0.6, 2.0, 6.0].into_iter().flat_map(|h| [(h, SsaoResolution::Full), (h, SsaoResolution::Half)])
    {
        let camera = Camera::look_at(Vec3::new(0.0, height, 3.0), Vec3::new(0.0, 0.0, -0.5), 50f32.to_radians());
        let s = FrameSettings { ssao_resolution, ..settings(DebugView::AmbientOcclusion) };
        let gpu = render_red(&mut renderer, &scene, &camera, &[], &s);
        let oracle = render(&objects, &camera, (SIZE, SIZE), RADIUS as f64, FADE_START, 4);
        let seen: Vec<f64> = (0..SIZE * SIZE)
            .filter(|&i| interior(&oracle, (SIZE, SIZE), i % SIZE, i / SIZE).is_some())
            .map(|i| gpu[i as usize])
            .collect();
        let lowest = seen.iter().copied().fold(1.0, f64::min);
        let mean = seen.iter().sum::<f64>() / seen.len() as f64;
        println!(
            "eye height {height}, {ssao_resolution:?}: {} px, visibility mean {mean:.4}, lowest {lowest:.4}",
            seen.len()
        );
        assert!(seen.len() > 10_000, "height {height}: the plane covers {} px", seen.len());
        assert!(
            mean > 0.999 && lowest > 0.995,
            "height {height}: a flat plane occludes itself (mean {mean}, lowest {lowest})"
        );
    }
    common::assert_validation_clean(&device);
}

#[test]
fn occlusion_dims_the_environment_light_by_its_visibility_and_leaves_lights_alone() {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let objects = floor_wall_and_box();
    let scene = gpu_scene(&objects);
    let camera = Camera::look_at(Vec3::new(0.2, 1.4, 2.4), Vec3::new(0.3, 0.2, -0.8), 50f32.to_radians());
    let sun = [Light::directional(Vec3::new(-0.3, -1.0, -0.4), Vec3::ONE, 3.0)];

    // Punctual light only: the same image with and without, and nothing computed.
    let lit = render_red(&mut renderer, &scene, &camera, &sun, &settings(DebugView::None));
    assert!(!renderer.frame_stats().ssao_computed, "computed without an environment to dim");
    let lit_off =
        render_red(&mut renderer, &scene, &camera, &sun, &FrameSettings { ssao: false, ..settings(DebugView::None) });
    assert_eq!(lit, lit_off, "ambient occlusion changed what a punctual light lights");

    // Under an environment the Lambert IBL term is scaled by exactly the visibility.
    let environment = renderer.bake_environment(&EnvironmentImage::uniform(256, 128, Vec3::ONE)).expect("bake");
    renderer.set_environment(Some(std::sync::Arc::new(environment)));
    let visibility = render_red(&mut renderer, &scene, &camera, &[], &settings(DebugView::AmbientOcclusion));
    let lights_on = render_red(&mut renderer, &scene, &camera, &sun, &settings(DebugView::Lights));
    let lights_off =
        render_red(&mut renderer, &scene, &camera, &sun, &FrameSettings { ssao: false, ..settings(DebugView::Lights) });
    assert_eq!(lights_on, lights_off, "ambient occlusion changed what a punctual light lights");
    let dimmed = render_red(&mut renderer, &scene, &camera, &[], &settings(DebugView::Diffuse));
    let open =
        render_red(&mut renderer, &scene, &camera, &[], &FrameSettings { ssao: false, ..settings(DebugView::Diffuse) });
    let (mut compared, mut worst, mut darkest) = (0, 0.0f64, 1.0f64);
    for i in 0..dimmed.len() {
        if open[i] > 0.05 {
            compared += 1;
            worst = worst.max((dimmed[i] / open[i] - visibility[i]).abs());
            darkest = darkest.min(visibility[i]);
        }
    }
    println!("{compared} px: |dimmed/open − visibility| ≤ {worst:.2e}; lowest visibility {darkest:.3}");
    assert!(compared > 20_000 && darkest < 0.7, "the scene shows no occlusion ({compared} px, lowest {darkest})");
    assert!(worst < 3e-3, "the diffuse IBL is not scaled by the visibility (worst {worst})");
    common::assert_validation_clean(&device);
}

/// The floor, wall and box under a uniform white environment, uploaded, a target of `w`×`h` and
/// a camera looking at the box.
fn lit_room(
    w: u32,
    h: u32,
) -> (std::sync::Arc<glint::gpu::Device>, Renderer, glint::GpuScene, OffscreenTarget, Camera) {
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let environment = renderer.bake_environment(&EnvironmentImage::uniform(64, 32, Vec3::ONE)).expect("bake");
    renderer.set_environment(Some(std::sync::Arc::new(environment)));
    let scene = renderer.upload(&gpu_scene(&floor_wall_and_box())).expect("upload");
    let target = OffscreenTarget::new(&device, w, h).expect("target");
    let camera = Camera::look_at(Vec3::new(0.2, 1.4, 2.4), Vec3::new(0.3, 0.2, -0.8), 50f32.to_radians());
    (device, renderer, scene, target, camera)
}

#[test]
fn occlusion_is_computed_again_only_when_the_view_or_the_scene_changes() {
    let (device, mut renderer, scene, target, mut camera) = lit_room(128, 128);
    let s = settings(DebugView::None);
    let mut computed = Vec::new();
    for frame in 0..5 {
        if frame == 3 {
            camera.eye.x += 0.01;
        }
        renderer.render(&scene, &camera, &[], &s, &target.target()).expect("render");
        computed.push(renderer.frame_stats().ssao_computed);
    }
    renderer.finish().expect("finish");
    assert_eq!(computed, [true, false, false, true, false], "when the occlusion was computed");
    common::assert_validation_clean(&device);
}

#[test]
fn frame_timings_name_the_passes_that_ran_in_order_and_add_up_to_the_frame() {
    // 1280×720 and up computes GTAO at half resolution, with its own copy of the depth.
    let (device, mut renderer, scene, target, mut camera) = lit_room(1280, 720);
    let s = settings(DebugView::None);
    let always = ["scene updates", "shadow maps"];
    let occlusion = ["depth pre-pass", "gtao depth", "gtao", "ao denoise"];
    let after = ["forward", "tone map", "other"];
    for frame in 0..3 {
        if frame == 2 {
            camera.eye.x += 0.01;
        }
        renderer.render(&scene, &camera, &[], &s, &target.target()).expect("render");
        let computed = renderer.frame_stats().ssao_computed;
        let timings = renderer.finish_timings().expect("finish");
        assert_eq!(timings.len(), 1, "frame {frame}: one timing per frame");
        let timing = &timings[0];
        let labels: Vec<&str> = timing.passes.iter().map(|&(label, _)| label).collect();
        let expected: Vec<&str> =
            always.iter().chain(if computed { &occlusion[..] } else { &[] }).chain(&after).copied().collect();
        assert_eq!(labels, expected, "frame {frame} (occlusion computed: {computed})");
        let sum: f64 = timing.passes.iter().map(|&(_, ms)| ms).sum();
        assert!(timing.passes.iter().all(|&(_, ms)| ms >= 0.0), "frame {frame}: {:?}", timing.passes);
        assert!(
            (sum - timing.total_ms).abs() <= 1e-6 * timing.total_ms.max(1.0) && timing.total_ms > 0.0,
            "frame {frame}: the passes add up to {sum} ms, the frame took {} ms",
            timing.total_ms
        );
        assert_eq!(computed, frame != 1, "frame {frame}: occlusion computed");
    }
    common::assert_validation_clean(&device);
}

#[test]
fn scenes_whose_draws_look_alike_do_not_share_shadow_maps_or_occlusion() {
    let device = common::gpu();
    let environment = EnvironmentImage::uniform(64, 32, Vec3::ONE);
    // One cuboid each, mesh 0 with material 0 at the identity: only the vertices differ.
    let scene_of = |max_y: f64| {
        gpu_scene(&[Object {
            shape: Shape::Cuboid { min: DVec3::new(-1.0, 0.0, -1.0), max: DVec3::new(1.0, max_y, 1.0) },
            material: grey("block"),
        }])
    };
    let camera = Camera::look_at(Vec3::new(2.5, 3.0, 4.0), Vec3::new(0.0, 0.3, 0.0), 45f32.to_radians());
    let sun = [Light::directional(Vec3::new(-0.4, -1.0, -0.2), Vec3::ONE, 3.0)];
    let s = FrameSettings { shadows: true, ..settings(DebugView::None) };
    let fresh = |scene: &Scene| {
        let mut renderer = Renderer::new(&device).expect("renderer");
        renderer.set_environment(Some(std::sync::Arc::new(renderer.bake_environment(&environment).expect("bake"))));
        render_red(&mut renderer, scene, &camera, &sun, &s)
    };
    let (low, high) = (scene_of(0.2), scene_of(1.5));
    let mut renderer = Renderer::new(&device).expect("renderer");
    renderer.set_environment(Some(std::sync::Arc::new(renderer.bake_environment(&environment).expect("bake"))));
    let _ = render_red(&mut renderer, &low, &camera, &sun, &s);
    let after_low = render_red(&mut renderer, &high, &camera, &sun, &s);
    assert!(renderer.frame_stats().ssao_computed && renderer.frame_stats().shadow_layers_rendered > 0);
    assert_eq!(after_low, fresh(&high), "the second scene was drawn with the first one's shadows or occlusion");
    common::assert_validation_clean(&device);
}
