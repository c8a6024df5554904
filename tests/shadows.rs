//! Shadows against shadow rays: the f64 ray caster (`glint::reference::shadows`) decides per
//! pixel whether each light reaches the point; the GPU's shadow maps must agree outside a
//! penumbra band as wide as their filter, for a directional (cascaded), a spot and a point
//! light, and lit pixels must keep the unshadowed oracle radiance. No acne on a plane lit from
//! 5° to 85°; a cube's shadow touches its base; a masked checker casts a checker; cascades meet
//! without a seam.

mod common;

use common::shadow_scene::*;
use glam::{DVec3, Vec3, Vec4};
use glint::reference::shadows::{render, Object, ShadedPixel, Shape};
use glint::{Camera, FrameSettings, Light, Material, Renderer};

#[test]
fn a_sphere_over_a_plane_casts_the_shadow_rays_find_for_every_light_type() {
    let device = common::gpu();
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
    let device = common::gpu();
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
    let device = common::gpu();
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
fn cascades_meet_without_a_seam_along_a_row_of_posts() {
    // A long plane with a post every 4 m seen from eye height under a low sun: the posts'
    // shadows cross every cascade boundary. Outside a band of three texels of the cascade a
    // point falls in (its texels grow with distance; the band is taken as 1 % of the distance
    // from the eye, ≥ 3 texels of any cascade here) the GPU agrees with shadow rays,
    // which a seam — a jump of the boundary at a split — would break.
    let device = common::gpu();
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

#[test]
fn sub_texel_camera_steps_shift_the_cascades_by_whole_texels() {
    // The cascades' maps after a camera step far smaller than a texel equal the maps before,
    // shifted by a whole number of texels: the same depths texel for texel (to 1 % of the depth
    // step between neighbouring texels, which a sub-texel shift would change by its fraction),
    // so the shadow's edge cannot crawl while the camera moves.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let scene = gpu_scene(&ground_and_ball());
    let sun = Light::directional(Vec3::new(-0.45, -1.0, -0.3), Vec3::ONE, 3.0);
    let s = FrameSettings { shadow_size: 256, ..settings() };
    let camera = Camera::look_at(Vec3::new(2.6, 3.2, 4.2), Vec3::new(0.0, 0.3, 0.0), 45f32.to_radians());
    let step = Vec3::new(0.0031, 0.0, 0.0017);
    let moved = Camera { eye: camera.eye + step, target: camera.target + step, ..camera };
    let mut maps = Vec::new();
    for c in [&camera, &moved] {
        render_gpu(&mut renderer, &scene, c, sun, &s);
        maps.push((0..4).map(|layer| renderer.read_back_shadow_layer(layer).expect("read back")).collect::<Vec<_>>());
    }
    let mut checked = 0;
    for (cascade, ((n, a), (_, b))) in maps[0].iter().zip(&maps[1]).enumerate() {
        let n = *n as i64;
        if a.iter().filter(|&&d| d < 1.0).count() < 1000 {
            println!("cascade {cascade}: covers (almost) none of the scene");
            continue;
        }
        checked += 1;
        // How far a map moved by a fraction f of a texel would change: f × the depth step
        // between neighbouring texels on the tilted ground.
        let mut steps: Vec<f32> = (4..n - 5)
            .flat_map(|y| (4..n - 5).map(move |x| (y, x)))
            .map(|(y, x)| {
                let here = a[(y * n + x) as usize];
                let along_x = (a[(y * n + x + 1) as usize] - here).abs();
                let along_y = (a[((y + 1) * n + x) as usize] - here).abs();
                along_x.max(along_y)
            })
            .filter(|d| *d > 0.0 && *d < 0.01)
            .collect();
        steps.sort_by(f32::total_cmp);
        let texel_step = steps[steps.len() / 2];
        let worst = |dx: i64, dy: i64| {
            let mut worst = 0.0f32;
            for y in 4..n - 4 {
                for x in 4..n - 4 {
                    worst = worst.max((a[(y * n + x) as usize] - b[((y + dy) * n + x + dx) as usize]).abs());
                }
            }
            worst
        };
        let (diff, dx, dy) = (-2..=2)
            .flat_map(|dy| (-2..=2).map(move |dx| (dx, dy)))
            .map(|(dx, dy)| (worst(dx, dy), dx, dy))
            .min_by(|p, q| p.0.total_cmp(&q.0))
            .expect("shifts");
        println!(
            "cascade {cascade}: the old map shifted by ({dx}, {dy}) texels, largest depth difference {diff:e} \
             (a texel's depth step {texel_step:e})"
        );
        assert!(diff < 0.01 * texel_step, "cascade {cascade} moved by a fraction of a texel");
    }
    assert!(checked >= 2, "only {checked} cascades see the scene");
    common::assert_validation_clean(&device);
}
