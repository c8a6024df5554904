//! The built-in demo scene and the single-sphere test scene.

use glam::{Mat4, Vec3};

use super::{Instance, Light, Material, Mesh, Scene};

/// Rows and columns of the demo's sphere grid.
pub const GRID: usize = 7;
/// Warm dielectric base colour (linear) of the metalness-0 row.
pub const DIELECTRIC_COLOR: Vec3 = Vec3::new(0.80, 0.28, 0.12);
/// Gold-ish base colour (linear) of the metalness-1 row — gold's F0 (Naty Hoffman's table).
pub const METAL_COLOR: Vec3 = Vec3::new(1.0, 0.71, 0.29);
/// The neutral grey background the demo asks for (linear radiance).
pub const BACKGROUND: Vec3 = Vec3::splat(0.05);

const SPHERE_RADIUS: f32 = 0.42;
const SPACING: f32 = 1.0;

/// A 7×7 grid of spheres in the XY plane facing +Z: metalness 0 → 1 down the rows, roughness
/// 0 → 1 across the columns, base colour from a warm dielectric to gold along metalness; lit
/// by one directional, one point and one spot light.
pub fn demo_scene() -> Scene {
    let mut scene = Scene { background: Some(BACKGROUND), ..Default::default() };
    // Each sphere is ~85 px across at 1280×720; with 64 segments a silhouette chord deviates
    // r·(1 − cos(π/64)) ≈ 0.05 px from the true circle (see Mesh::uv_sphere), so 64×32 is
    // visually exact and a quarter of the triangles of 128×64.
    scene.meshes.push(Mesh::uv_sphere(SPHERE_RADIUS, 64, 32));
    let half = (GRID - 1) as f32 * 0.5;
    for row in 0..GRID {
        let metallic = row as f32 / (GRID - 1) as f32;
        let base_color = DIELECTRIC_COLOR.lerp(METAL_COLOR, metallic);
        for column in 0..GRID {
            let roughness = column as f32 / (GRID - 1) as f32;
            let material = scene.materials.len();
            scene.materials.push(Material::new(
                format!("metallic {metallic:.2} roughness {roughness:.2}"),
                base_color,
                metallic,
                roughness,
            ));
            let position = Vec3::new((column as f32 - half) * SPACING, (half - row as f32) * SPACING, 0.0);
            scene.instances.push(Instance { mesh: 0, material, transform: Mat4::from_translation(position) });
        }
    }
    scene.lights = vec![
        // Key: a warm-white sun from the upper left, in front of the grid.
        Light::directional(Vec3::new(0.5, -0.6, -0.62), Vec3::new(1.0, 0.96, 0.9), 2.2),
        // Fill: a cool point light to the lower right.
        Light::point(Vec3::new(4.0, -2.5, 4.0), Vec3::new(0.75, 0.85, 1.0), 25.0, None),
        // Rim/top: a spot light from above aimed at the grid's centre.
        Light::spot(
            Vec3::new(-1.0, 6.0, 3.0),
            Vec3::new(1.0, -6.0, -3.0),
            Vec3::ONE,
            60.0,
            Some(30.0),
            20f32.to_radians(),
            35f32.to_radians(),
        ),
    ];
    scene
}

/// One sphere of radius 1 at the origin with the given material and lights (the analytic
/// oracle's scene, see `reference::raycast`).
pub fn single_sphere(material: Material, lights: Vec<Light>, segments: u32) -> Scene {
    Scene {
        meshes: vec![Mesh::uv_sphere(1.0, segments, segments / 2)],
        materials: vec![material],
        instances: vec![Instance { mesh: 0, material: 0, transform: Mat4::IDENTITY }],
        lights,
        ..Default::default()
    }
}

/// A benchmark scene of many objects: `count` small spheres (16 × 8 segments) of four
/// materials, in runs of 64, on a square grid in the XZ plane one metre apart, plus the
/// demo's lights. Framed from above its centre, about a quarter of the grid is in view.
pub fn instance_grid(count: usize) -> Scene {
    let side = (count as f32).sqrt().ceil().max(1.0) as usize;
    let colors =
        [Vec3::new(0.8, 0.2, 0.2), Vec3::new(0.2, 0.7, 0.3), Vec3::new(0.2, 0.3, 0.8), Vec3::new(0.8, 0.8, 0.8)];
    let materials =
        colors.iter().map(|c| Material { base_color: c.extend(1.0), roughness: 0.4, ..Default::default() }).collect();
    let instances = (0..count)
        .map(|i| {
            let (x, z) = ((i % side) as f32 - side as f32 / 2.0, (i / side) as f32 - side as f32 / 2.0);
            let transform =
                Mat4::from_scale_rotation_translation(Vec3::splat(0.4), glam::Quat::IDENTITY, Vec3::new(x, 0.0, z));
            Instance { mesh: 0, material: (i / 64) % colors.len(), transform }
        })
        .collect();
    Scene {
        meshes: vec![Mesh::uv_sphere(1.0, 16, 8)],
        materials,
        instances,
        lights: demo_scene().lights,
        ..Default::default()
    }
}

/// A benchmark scene: a 128 × 64 UV sphere (8,385 vertices) with `targets` morph targets
/// (each pushes a band of latitude outwards) and one looping animation of all their weights.
pub fn morph_stress(targets: usize) -> Scene {
    use super::animation::{Animation, Channel, Interpolation, LocalTransform, Node, Property, Rig, Sampler};
    use super::mesh::MorphTarget;
    let mut mesh = Mesh::uv_sphere(1.0, 128, 64);
    for t in 0..targets {
        let centre = -1.0 + 2.0 * (t as f32 + 0.5) / targets as f32;
        let deltas =
            mesh.positions.iter().map(|p| *p * (0.3 * (-(p.y - centre).powi(2) * 40.0).exp())).collect::<Vec<_>>();
        mesh.targets.push(MorphTarget { positions: deltas, ..Default::default() });
    }
    let keys = 16;
    let times: Vec<f32> = (0..keys).map(|k| k as f32 * 0.25).collect();
    let values: Vec<f32> =
        (0..keys).flat_map(|k| (0..targets).map(move |t| if (k + t) % 4 == 0 { 1.0 } else { 0.0 })).collect();
    let trs = LocalTransform::Trs { translation: Vec3::ZERO, rotation: glam::Quat::IDENTITY, scale: Vec3::ONE };
    Scene {
        meshes: vec![mesh],
        materials: vec![Material::new("stress", Vec3::new(0.8, 0.5, 0.3), 0.0, 0.5)],
        instances: vec![Instance { mesh: 0, material: 0, transform: Mat4::IDENTITY }],
        rig: Rig {
            nodes: vec![Node { parent: None, local: trs }],
            order: vec![0],
            instance_nodes: vec![0],
            instance_skins: vec![None],
            instance_weights: vec![vec![0.0; targets]],
            skins: Vec::new(),
        },
        animations: vec![Animation {
            name: "weights".into(),
            channels: vec![Channel {
                node: 0,
                property: Property::Weights,
                sampler: Sampler { interpolation: Interpolation::Linear, times, values },
            }],
        }],
        ..Default::default()
    }
}
