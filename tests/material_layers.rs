//! KHR_materials_clearcoat, _specular, _sheen and _iridescence: the GPU forward pass against the f64
//! oracle (`glint::reference::layers`, written from the extensions' texts) on an analytic
//! sphere under a directional, a point and a spot light (mean ≤ 0.5 %, p99 ≤ 3 % over covered
//! pixels, as for the core BRDF), with a negative control that the metric sees each layer; and
//! the layered BRDFs' directional albedo against the core bound on an (N·V, roughness) grid.

mod common;

use common::sphere_oracle::{assert_spheres_match_the_oracle, compare, lights, SIZE};
use glam::{DVec3, Vec3};
use glint::reference::brdf::{F_Schlick_scalar, Surface};
use glint::reference::layers::{layered_response, Coat, Layers, SheenLayer, SpecularLayer};
use glint::reference::quadrature::integrate_about_mirror;
use glint::reference::raycast::{render_sphere, render_sphere_framed, Sphere};
use glint::scene::demo::single_sphere;
use glint::scene::{Anisotropy, Clearcoat, Iridescence, Sheen, Specular};
use glint::{BrdfVariant, Camera, FrameSettings, Material, OffscreenTarget, Renderer, Tonemap};

fn layered_materials() -> Vec<(&'static str, Material)> {
    let base = Material::new("base", Vec3::new(0.8, 0.3, 0.2), 0.0, 0.7);
    let coat = |factor, roughness| Some(Clearcoat { factor, roughness, ..Default::default() });
    vec![
        ("smooth coat over rough red", Material { clearcoat: coat(1.0, 0.1), ..base.clone() }),
        ("half rough coat over rough red", Material { clearcoat: coat(0.5, 0.45), ..base.clone() }),
        (
            "coat over gold",
            Material { clearcoat: coat(1.0, 0.2), ..Material::new("gold", Vec3::new(1.0, 0.71, 0.29), 1.0, 0.5) },
        ),
        (
            "green specular colour",
            Material {
                specular: Some(Specular { factor: 1.0, color: Vec3::new(0.2, 3.0, 0.5), ..Default::default() }),
                roughness: 0.3,
                ..base.clone()
            },
        ),
        (
            "half specular",
            Material { specular: Some(Specular { factor: 0.5, ..Default::default() }), roughness: 0.3, ..base.clone() },
        ),
        (
            "white sheen over dark red",
            Material {
                sheen: Some(Sheen { color: Vec3::splat(0.9), roughness: 0.5, ..Default::default() }),
                ..Material::new("velvet", Vec3::new(0.3, 0.02, 0.03), 0.0, 0.8)
            },
        ),
        (
            "rough blue sheen",
            Material {
                sheen: Some(Sheen { color: Vec3::new(0.2, 0.4, 1.0), roughness: 1.0, ..Default::default() }),
                ..base.clone()
            },
        ),
        (
            "smooth sheen under a coat",
            Material {
                sheen: Some(Sheen { color: Vec3::new(1.0, 0.8, 0.3), roughness: 0.15, ..Default::default() }),
                clearcoat: coat(0.6, 0.2),
                ..base.clone()
            },
        ),
        (
            "400 nm film on a dielectric",
            Material {
                iridescence: Some(Iridescence { factor: 1.0, thickness_range: [100.0, 400.0], ..Default::default() }),
                roughness: 0.3,
                ..base.clone()
            },
        ),
        (
            "250 nm film (IOR 1.8) on gold, half strength",
            Material {
                iridescence: Some(Iridescence {
                    factor: 0.5,
                    ior: 1.8,
                    thickness_range: [100.0, 250.0],
                    ..Default::default()
                }),
                ..Material::new("gold", Vec3::new(1.0, 0.71, 0.29), 1.0, 0.35)
            },
        ),
        (
            "film over a specular colour",
            Material {
                iridescence: Some(Iridescence { factor: 0.8, thickness_range: [0.0, 600.0], ..Default::default() }),
                specular: Some(Specular { factor: 0.7, color: Vec3::new(1.0, 0.5, 2.0), ..Default::default() }),
                roughness: 0.25,
                ..base.clone()
            },
        ),
        (
            "brushed steel",
            Material {
                anisotropy: Some(Anisotropy { strength: 0.8, ..Default::default() }),
                ..Material::new("steel", Vec3::new(0.75, 0.75, 0.78), 1.0, 0.3)
            },
        ),
        (
            "anisotropy turned 1 rad on a dielectric",
            Material {
                anisotropy: Some(Anisotropy { strength: 0.6, rotation: 1.0, texture: None }),
                roughness: 0.4,
                ..base.clone()
            },
        ),
        (
            "specular and coat",
            Material {
                specular: Some(Specular { factor: 0.7, color: Vec3::new(1.0, 0.5, 2.0), ..Default::default() }),
                clearcoat: coat(0.8, 0.25),
                ..base
            },
        ),
    ]
}

#[test]
fn layered_spheres_match_the_oracle() {
    let strip = |m: &Material| Material {
        clearcoat: None,
        specular: None,
        sheen: None,
        iridescence: None,
        anisotropy: None,
        ..m.clone()
    };
    assert_spheres_match_the_oracle(&layered_materials(), &lights(), strip, "the layers");
}

/// ∫ response(l) dω over the sphere of directions for a view at `n_dot_v` (n = +Z).
fn albedo(surface: &Surface, layers: &Layers, n_dot_v: f64) -> f64 {
    let v = DVec3::new((1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v);
    let alpha = (surface.roughness * surface.roughness).min(layers.coat.map_or(1.0, |c| c.roughness * c.roughness));
    integrate_about_mirror(v, alpha, (96, 128, 256), |l| layered_response(BrdfVariant::Khronos, surface, layers, v, l))
        .max_element()
}

#[test]
fn layered_directional_albedo_stays_within_the_core_bound() {
    // The core white dielectric may exceed 1 by at most F(0.04, N·V) (tests/oracle.rs: the
    // Lambert lobe is weighted per light direction); layering must not add to that. A white
    // base under a white coat, with and without the specular extension, sheen and anisotropy
    // (its direction oblique to the view's plane), on an 8×8 grid.
    let mut worst: (f64, f64, f64) = (0.0, 0.0, 0.0);
    for i in 0..8 {
        for j in 0..8 {
            let n_dot_v = 0.05 + 0.95 * i as f64 / 7.0;
            let roughness = 0.05 + 0.95 * j as f64 / 7.0;
            let surface = Surface { normal: DVec3::Z, base_color: DVec3::ONE, metallic: 0.0, roughness, f0: 0.04 };
            let bound = 1.0 + F_Schlick_scalar(0.04, n_dot_v) + 1e-3;
            let cases = [
                (0.1, None, None, None),
                (0.6, Some((0.5, DVec3::new(2.0, 1.0, 0.5))), None, None),
                (0.3, None, Some(0.5), None),
                (0.8, None, Some(0.1), None),
                (0.2, None, None, Some(0.8)),
                (0.5, Some((0.8, DVec3::ONE)), Some(0.3), Some(0.4)),
            ];
            for (coat_roughness, specular, sheen, anisotropy) in cases {
                let layers = Layers {
                    coat: Some(Coat { factor: 1.0, roughness: coat_roughness, normal: DVec3::Z }),
                    specular: specular.map(|(weight, color)| SpecularLayer { weight, color }),
                    sheen: sheen.map(|roughness| SheenLayer { color: DVec3::ONE, roughness }),
                    iridescence: None,
                    anisotropy: anisotropy.map(|strength| glint::reference::anisotropy::AnisotropyLayer {
                        strength,
                        t: DVec3::new(0.6, 0.8, 0.0),
                        b: DVec3::new(-0.8, 0.6, 0.0),
                    }),
                    transmission: None,
                };
                let e = albedo(&surface, &layers, n_dot_v);
                assert!(
                    e <= bound,
                    "N·V {n_dot_v:.3} roughness {roughness:.3} coat {coat_roughness}: {e:.5} > {bound:.5}"
                );
                if e > worst.0 {
                    worst = (e, n_dot_v, roughness);
                }
            }
        }
    }
    println!("largest layered directional albedo {:.4} at N·V {:.3}, roughness {:.3}", worst.0, worst.1, worst.2);
}

#[test]
fn clearcoat_and_sheen_debug_views_show_their_lobe_alone() {
    // Over a base that reflects nothing (black, specular factor 0) the whole oracle image is
    // the coat's or the sheen's light, so the debug view must match it; the other view of the
    // same sphere must be black.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let camera = Camera::look_at(Vec3::new(0.8, 1.1, 3.0), Vec3::ZERO, 45f32.to_radians());
    let sphere = Sphere { center: DVec3::ZERO, radius: 1.0 };
    let light = lights()[0].1;
    let silent = Material {
        specular: Some(Specular { factor: 0.0, ..Default::default() }),
        ..Material::new("black", Vec3::ZERO, 0.0, 0.5)
    };
    let cases = [
        (
            glint::DebugView::Clearcoat,
            glint::DebugView::Sheen,
            Material {
                clearcoat: Some(Clearcoat { factor: 1.0, roughness: 0.2, ..Default::default() }),
                ..silent.clone()
            },
        ),
        (
            glint::DebugView::Sheen,
            glint::DebugView::Clearcoat,
            Material {
                sheen: Some(Sheen { color: Vec3::ONE, roughness: 0.4, ..Default::default() }),
                ..silent.clone()
            },
        ),
    ];
    for (view, other, material) in cases {
        let gpu_scene = renderer.upload(&single_sphere(material.clone(), vec![light], 512)).expect("upload");
        let oracle = render_sphere(&sphere, &material, &[light], &camera, SIZE, SIZE, BrdfVariant::Khronos, 1.0);
        let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, debug_view: view, ..Default::default() };
        renderer.render(&gpu_scene, &camera, &[light], &settings, &target.target()).expect("render");
        let e = compare(&renderer.read_back_hdr().expect("read back"), &oracle);
        println!("{view:?} view: mean {:.3} %, p99 {:.3} %", e.mean * 100.0, e.p99 * 100.0);
        assert!(e.mean <= 0.005 && e.p99 <= 0.03, "{view:?} view differs from the lobe alone");
        let settings = FrameSettings { debug_view: other, ..settings };
        renderer.render(&gpu_scene, &camera, &[light], &settings, &target.target()).expect("render");
        let brightest =
            renderer.read_back_hdr().expect("read back").iter().map(|p| p[0].max(p[1]).max(p[2])).fold(0.0, f32::max);
        assert_eq!(brightest, 0.0, "{other:?} view of a material without that lobe");
    }
    common::assert_validation_clean(&device);
}

#[test]
fn anisotropy_at_strength_zero_draws_the_isotropic_image_bit_for_bit() {
    // The anisotropic pipeline variant with strength 0 against the core one, under punctual
    // lights and an environment: the same bits (both the stored HDR values and their count).
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let env = glint::scene::environment::EnvironmentImage::from_fn(128, 64, |d| {
        Vec3::new(0.2 + d.x.max(0.0), 0.3 + d.y.max(0.0), 0.25 + 0.5 * d.z.abs())
    });
    renderer.set_environment(Some(std::sync::Arc::new(renderer.bake_environment(&env).expect("bake"))));
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::look_at(Vec3::new(0.8, 1.1, 3.0), Vec3::ZERO, 45f32.to_radians());
    // Without shadows: the sphere's self-shadowing terminator is filtered by comparisons that
    // another pipeline variant's compiled code may round to the other side by one ulp.
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, shadows: false, ..Default::default() };
    let all_lights: Vec<_> = lights().into_iter().map(|(_, l)| l).collect();
    let mut images = Vec::new();
    for anisotropy in [None, Some(Anisotropy { strength: 0.0, rotation: 0.7, texture: None })] {
        let material = Material { anisotropy, ..Material::new("steel", Vec3::new(0.8, 0.6, 0.4), 0.4, 0.35) };
        let scene = renderer.upload(&single_sphere(material, all_lights.clone(), 256)).expect("upload");
        renderer.render(&scene, &camera, &all_lights, &settings, &target.target()).expect("render");
        images.push(renderer.read_back_hdr().expect("read back"));
    }
    let differing = images[0].iter().zip(&images[1]).filter(|(a, b)| a != b).count();
    let lit = images[0].iter().filter(|p| p[0] > 0.0).count();
    assert!(lit > 5_000, "the sphere covers {lit} px");
    assert_eq!(differing, 0, "{differing} of {lit} lit pixels differ");
    common::assert_validation_clean(&device);
}

#[test]
fn coat_and_sheen_stay_within_the_white_furnace_and_a_film_of_no_thickness_is_no_film() {
    // In a uniform environment of radiance 1 a white sphere under a white coat and a white
    // sheen reflects 1 within the core furnace's tolerance (tests/ibl_furnace.rs: 0.98–1.005);
    // an iridescent film of thickness 0 draws the plain Fresnel's image.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let uniform = glint::scene::environment::EnvironmentImage::uniform(256, 128, Vec3::ONE);
    renderer.set_environment(Some(std::sync::Arc::new(renderer.bake_environment(&uniform).expect("bake"))));
    let target = OffscreenTarget::new(&device, 128, 128).expect("target");
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 3.5), Vec3::ZERO, 45f32.to_radians());
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, background: None, ..Default::default() };
    let mut render = |material: Material| {
        let scene = renderer.upload(&single_sphere(material, vec![], 256)).expect("upload");
        renderer.render(&scene, &camera, &[], &settings, &target.target()).expect("render");
        renderer.read_back_hdr().expect("read back")
    };
    let mut failures = Vec::new();
    for (coat_roughness, sheen_roughness, base_roughness) in [(0.1, 0.3, 0.5), (0.5, 0.8, 0.2), (0.3, 1.0, 1.0)] {
        let material = Material {
            clearcoat: Some(Clearcoat { factor: 1.0, roughness: coat_roughness, ..Default::default() }),
            sheen: Some(Sheen { color: Vec3::ONE, roughness: sheen_roughness, ..Default::default() }),
            ..Material::new("white", Vec3::ONE, 0.0, base_roughness)
        };
        let hdr = render(material);
        let covered: Vec<f64> =
            hdr.iter().filter(|p| p[3] >= 1.0).flat_map(|p| [p[0], p[1], p[2]]).map(f64::from).collect();
        assert!(covered.len() > 3 * 3000, "sphere too small");
        let mean = covered.iter().sum::<f64>() / covered.len() as f64;
        println!("coat {coat_roughness} + sheen {sheen_roughness} over roughness {base_roughness}: {mean:.4}");
        if !(0.98..=1.005).contains(&mean) {
            failures.push(format!("coat {coat_roughness} sheen {sheen_roughness} base {base_roughness}: {mean:.4}"));
        }
    }
    assert!(failures.is_empty(), "furnace failures: {failures:?}");
    let base = Material::new("red", Vec3::new(0.8, 0.3, 0.2), 0.0, 0.3);
    let plain = render(base.clone());
    let film = Iridescence { factor: 1.0, thickness_range: [0.0, 0.0], ..Default::default() };
    let filmed = render(Material { iridescence: Some(film), ..base });
    let worst =
        plain.iter().zip(&filmed).flat_map(|(a, b)| (0..4).map(move |c| (a[c] - b[c]).abs())).fold(0.0, f32::max);
    println!("film of thickness 0 against none: largest difference {worst:e}");
    assert!(worst < 1e-5, "a film of no thickness changes the image by {worst}");
    common::assert_validation_clean(&device);
}

#[test]
fn anisotropy_follows_the_mesh_tangent_frame_and_its_bitangent_sign() {
    // The sphere with authored tangents along the parallels and w = −1 (B = −N × T): the
    // direction turned by 1 rad towards that B, against the oracle with the same frame; the
    // oracle with w = +1 (the direction turned the other way) must not match.
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, SIZE, SIZE).expect("target");
    let camera = Camera::look_at(Vec3::new(0.8, 1.1, 3.0), Vec3::ZERO, 45f32.to_radians());
    let sphere = Sphere { center: DVec3::ZERO, radius: 1.0 };
    let settings = FrameSettings { tonemap: Tonemap::Linear, msaa: 1, ..Default::default() };
    let material = Material {
        anisotropy: Some(Anisotropy { strength: 0.9, rotation: 1.0, texture: None }),
        ..Material::new("steel", Vec3::new(0.7, 0.7, 0.75), 1.0, 0.25)
    };
    let (_, light) = lights().into_iter().next().expect("a light");
    let mut scene = single_sphere(material.clone(), vec![light], 512);
    let mesh = &mut scene.meshes[0];
    mesh.tangents = mesh.normals.iter().map(|n| Vec3::new(n.z, 0.0, -n.x).normalize_or(Vec3::X).extend(-1.0)).collect();
    let gpu_scene = renderer.upload(&scene).expect("upload");
    renderer.render(&gpu_scene, &camera, &[light], &settings, &target.target()).expect("render");
    let gpu = renderer.read_back_hdr().expect("read back");
    let oracle =
        |w| render_sphere_framed(&sphere, &material, &[light], &camera, (SIZE, SIZE), BrdfVariant::Khronos, 1.0, w);
    let e = compare(&gpu, &oracle(-1.0));
    let flipped = compare(&gpu, &oracle(1.0));
    println!(
        "w = −1: mean {:.3} %, p99 {:.3} % (against w = +1: mean {:.2} %, p99 {:.2} %)",
        e.mean * 100.0,
        e.p99 * 100.0,
        flipped.mean * 100.0,
        flipped.p99 * 100.0
    );
    assert!(e.mean <= 0.005 && e.p99 <= 0.03, "over the limits");
    assert!(flipped.mean > 0.005 || flipped.p99 > 0.03, "the bitangent sign does not show");
    common::assert_validation_clean(&device);
}
