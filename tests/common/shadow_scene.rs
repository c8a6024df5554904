//! Scenes of spheres, boxes and tiles for the shadow tests, built both for the f64 shadow-ray
//! caster (`glint::reference::shadows`) and for the GPU, and the comparison of the two.

use glam::{DVec3, Mat4, Vec2, Vec3};
use glint::reference::shadows::{Object, ShadedPixel, Shape};
use glint::scene::texture::{Filter, Image, ImageData, SamplerInfo, Texture, Wrap};
use glint::scene::{AlphaMode, Instance, Mesh, TextureRef};
use glint::{Camera, FrameSettings, Light, Material, OffscreenTarget, Renderer, Scene, Tonemap};

pub const SIZE: u32 = 256;
/// Half-width of the penumbra band the comparisons leave out (world units): the 3×3 PCF and
/// the normal offset blur an edge over about ±3 texels of the coarsest map these scenes use.
pub const BAND: f64 = 0.05;

pub fn quad_y(half: f32, uv: bool) -> Mesh {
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

pub fn cuboid(min: Vec3, max: Vec3) -> Mesh {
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
pub fn gpu_scene(objects: &[Object]) -> Scene {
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

pub fn render_gpu(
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

pub fn settings() -> FrameSettings {
    FrameSettings {
        tonemap: Tonemap::Linear,
        msaa: 1,
        shadow_size: 1024,
        background: Some(Vec3::ZERO),
        ..Default::default()
    }
}

/// Pixels whose 3×3 neighbourhood shows one object (no silhouette).
pub fn interior(oracle: &[Option<ShadedPixel>], x: u32, y: u32) -> Option<&ShadedPixel> {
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

pub struct Agreement {
    pub agree: f64,
    pub compared: usize,
    pub shadowed: usize,
    pub lit_mean: f64,
    pub lit_p99: f64,
}

pub fn agreement(gpu: &[[f32; 4]], oracle: &[Option<ShadedPixel>]) -> Agreement {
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

pub fn ground_and_ball() -> Vec<Object> {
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
