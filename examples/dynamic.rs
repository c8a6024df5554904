//! Many moving objects through the live scene API: a scene built from handles (two meshes,
//! three materials, `count` instances, a light), every instance moved every frame, some removed
//! and others added, drawn with culling and instancing. Prints the CPU time of the transform
//! updates and of recording each frame.
//!     cargo run --release --example dynamic -- 10000 60
use std::error::Error;
use std::time::Instant;

use glam::{Mat4, Quat, Vec3};
use glint::gpu::{Device, DeviceDesc};
use glint::scene::{Instance, Material, Mesh, Scene};
use glint::{Camera, FrameSettings, InstanceHandle, Light, OffscreenTarget, Renderer};

/// Medians over the frames, and what the last one looked like.
pub struct Report {
    /// Glint's part of moving the objects: the `set_instance_transform` calls (and the
    /// removals and additions), not computing where the objects go.
    pub update_ms: f64,
    /// Recording the frame (culling, batching, constants, commands), without the GPU wait.
    pub record_ms: f64,
    pub frame_ms: f64,
    pub draw_calls: usize,
    pub objects: usize,
    pub culled: usize,
    /// The last frame (RGBA8) and, for checking, the scene with every instance where the last
    /// frame drew it.
    pub pixels: Vec<u8>,
    pub final_scene: Scene,
}

pub const SIZE: u32 = 128;

/// Where object `i` is at frame `frame`: a ring of rings, turning.
fn place(i: usize, frame: usize) -> Mat4 {
    let angle = i as f32 * 0.013 + frame as f32 * 0.05;
    let radius = 5.0 + (i % 97) as f32 * 0.15;
    let position = Vec3::new(radius * angle.cos(), ((i % 13) as f32 - 6.0) * 0.5, radius * angle.sin());
    Mat4::from_scale_rotation_translation(Vec3::splat(0.12), Quat::from_rotation_y(angle), position)
}

/// The camera (looking over the rings from one side, so part of them is out of view) and the light.
pub fn view() -> (Camera, Vec<Light>) {
    let camera = Camera {
        eye: Vec3::new(0.0, 6.0, 14.0),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fov_y: 0.8,
        near: 0.1,
        far: None,
        orthographic: None,
    };
    (camera, vec![Light::directional(Vec3::new(-0.3, -1.0, -0.4), Vec3::ONE, 3.0)])
}

pub fn run(device: &std::sync::Arc<Device>, count: usize, frames: usize) -> Result<Report, Box<dyn Error>> {
    let meshes = vec![Mesh::uv_sphere(1.0, 12, 6), Mesh::uv_sphere(1.0, 6, 3)];
    let materials: Vec<Material> = (0..3)
        .map(|m| Material { base_color: [0.8, 0.3, 0.2 + 0.3 * m as f32, 1.0].into(), ..Default::default() })
        .collect();
    let kind = |i: usize| ((i / 256) % 2, (i / 512) % 3);
    let mut renderer = Renderer::new(device)?;
    let mut live = renderer.create_scene()?;
    let mesh_handles = meshes.iter().map(|m| live.add_mesh(m)).collect::<Result<Vec<_>, _>>()?;
    let material_handles = materials.iter().map(|m| live.add_material(m)).collect::<Result<Vec<_>, _>>()?;
    let handles = |i: usize| (mesh_handles[kind(i).0], material_handles[kind(i).1]);
    let (camera, lights) = view();
    live.add_light(lights[0]);
    // (handle, object id) of every live instance, in drawing order.
    let mut objects: Vec<(InstanceHandle, usize)> = Vec::with_capacity(count);
    for id in 0..count {
        let (mesh, material) = handles(id);
        objects.push((live.add_instance(mesh, material, place(id, 0))?, id));
    }
    let mut next_id = count;
    let target = OffscreenTarget::new(device, SIZE, SIZE)?;
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    let (mut update_ms, mut record_ms, mut frame_ms) = (Vec::new(), Vec::new(), Vec::new());
    for frame in 1..=frames {
        // The engine's simulation (not Glint's time): where everything is this frame.
        let mut transforms: Vec<Mat4> = objects.iter().map(|&(_, id)| place(id, frame)).collect();
        let start = Instant::now();
        // Every tenth frame: the first 1 % go, as many new ones come.
        if frame % 10 == 0 {
            let gone = (objects.len() / 100).max(1);
            for (handle, _) in objects.drain(..gone) {
                live.remove_instance(handle);
            }
            transforms.drain(..gone);
            for _ in 0..gone {
                let (mesh, material) = handles(next_id);
                let handle = live.add_instance(mesh, material, place(next_id, frame))?;
                objects.push((handle, next_id));
                transforms.push(place(next_id, frame));
                next_id += 1;
            }
        }
        for (&(handle, _), transform) in objects.iter().zip(&transforms) {
            live.set_instance_transform(handle, *transform);
        }
        update_ms.push(start.elapsed().as_secs_f64() * 1e3);
        let start = Instant::now();
        renderer.render(&live, &camera, live.lights(), &settings, &target.target())?;
        frame_ms.push(start.elapsed().as_secs_f64() * 1e3);
        record_ms.push(renderer.last_record_ms());
        // On a CPU Vulkan device the GPU's threads would otherwise run beside the next
        // update and inflate its time; a hardware GPU needs no wait.
        renderer.finish()?;
    }
    let stats = renderer.frame_stats();
    let pixels = target.read_back(device)?;
    let instances = objects
        .iter()
        .map(|&(_, id)| Instance { mesh: kind(id).0, material: kind(id).1, transform: place(id, frames) })
        .collect();
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied().unwrap_or(0.0)
    };
    Ok(Report {
        update_ms: median(update_ms),
        record_ms: median(record_ms),
        frame_ms: median(frame_ms),
        draw_calls: stats.draw_calls,
        objects: stats.objects,
        culled: stats.culled,
        pixels,
        final_scene: Scene { meshes, materials, instances, lights, ..Default::default() },
    })
}

#[allow(dead_code)] // the tests call run directly
fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<usize> = std::env::args().skip(1).map(|a| a.parse()).collect::<Result<_, _>>()?;
    let (count, frames) = (args.first().copied().unwrap_or(10_000), args.get(1).copied().unwrap_or(60));
    let device = Device::new(&DeviceDesc::default())?;
    let report = run(&device, count, frames)?;
    println!(
        "{count} objects, {frames} frames: update {:.3} ms, record {:.3} ms, frame {:.1} ms (CPU, median; render() call, GPU excluded); last frame {} draw calls, {} objects drawn, {} culled",
        report.update_ms, report.record_ms, report.frame_ms, report.draw_calls, report.objects, report.culled
    );
    Ok(())
}
