//! What the forward pass draws in a frame and in which order: the visible draws (frustum
//! culled), opaque first in scene order, then transmissive and blended ones back to front,
//! grouped into instanced draw calls.

use glam::Mat4;

use crate::render::gpu_scene::GpuScene;
use crate::scene::frustum::Frustum;

/// A run of consecutive entries of `DrawPlan::order` drawn by one instanced draw call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Batch {
    /// Index of its first entry in `order`, which is also its first instance record.
    pub first: u32,
    pub count: u32,
}

/// What the forward pass draws this frame: the visible draws in drawing order, grouped into
/// instanced draw calls.
#[derive(Clone, Debug, Default)]
pub struct DrawPlan {
    pub order: Vec<usize>,
    pub batches: Vec<Batch>,
    /// With a transmissive draw in view: the first batch after the opaque ones (the scene
    /// colour is copied before it).
    pub transmissive_from: Option<usize>,
}

impl DrawPlan {
    /// The first batch that is not opaque or masked (blended or transmissive), or the count.
    pub fn first_unopaque(&self, scene: &GpuScene) -> usize {
        self.batches
            .iter()
            .position(|b| {
                let draw = &scene.draws[self.order[b.first as usize]];
                draw.blend || draw.transmissive()
            })
            .unwrap_or(self.batches.len())
    }

    /// Opaque and masked draws in scene order, then blended draws farthest first; with a
    /// frustum, only the draws whose world bounds it intersects. With `instancing`, each run of
    /// consecutive opaque draws that share mesh, material, facing and winding (and are not
    /// deformed) becomes one draw call: the same triangles in the same order, so the same image.
    pub fn new(scene: &GpuScene, view: Mat4, frustum: Option<&Frustum>, instancing: bool) -> Self {
        let order = draw_order(scene, view, frustum);
        let mut batches: Vec<Batch> = Vec::new();
        for (position, &i) in order.iter().enumerate() {
            let draw = &scene.draws[i];
            if let Some(last) = batches.last_mut().filter(|_| instancing) {
                let previous = &scene.draws[order[position - 1]];
                let same = !draw.blend
                    && !previous.blend
                    && !draw.transmissive()
                    && !previous.transmissive()
                    && draw.deform.is_none()
                    && previous.deform.is_none()
                    && draw.mesh == previous.mesh
                    && draw.material == previous.material
                    && draw.double_sided == previous.double_sided
                    && draw.mirrored == previous.mirrored;
                if same {
                    last.count += 1;
                    continue;
                }
            }
            batches.push(Batch { first: position as u32, count: 1 });
        }
        let transmissive_from = order.iter().any(|&i| scene.draws[i].transmissive()).then(|| {
            let first_after_opaque = batches.iter().position(|b| {
                let draw = &scene.draws[order[b.first as usize]];
                draw.blend || draw.transmissive()
            });
            first_after_opaque.expect("a transmissive draw has a batch")
        });
        Self { order, batches, transmissive_from }
    }
}

/// Opaque and masked draws in scene order, then transmissive and then blended draws, each
/// farthest first; with a frustum, only the draws whose world bounds it intersects. Skinned and
/// morphed draws are always kept: their posed vertices (and so their bounds) exist only on the GPU.
fn draw_order(scene: &GpuScene, view: Mat4, frustum: Option<&Frustum>) -> Vec<usize> {
    let visible = |i: usize| {
        let draw = &scene.draws[i];
        draw.deform.is_some() || frustum.is_none_or(|f| f.intersects(&draw.world_bounds))
    };
    let opaque = |i: usize| !scene.draws[i].blend && !scene.draws[i].transmissive();
    let mut order: Vec<usize> = (0..scene.draws.len()).filter(|&i| opaque(i) && visible(i)).collect();
    let back_to_front = |keep: &dyn Fn(usize) -> bool| {
        let mut sorted: Vec<(f32, usize)> = (0..scene.draws.len())
            .filter(|&i| keep(i) && visible(i))
            .map(|i| (view.transform_point3(scene.draws[i].center).z, i))
            .collect();
        // View space looks down −Z: the most negative z is the farthest.
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        sorted.into_iter().map(|(_, i)| i)
    };
    order.extend(back_to_front(&|i| !scene.draws[i].blend && scene.draws[i].transmissive()));
    order.extend(back_to_front(&|i| scene.draws[i].blend));
    order
}
