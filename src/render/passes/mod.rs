//! The passes the Renderer runs in a fixed order: pbr_forward (with scene_color between its
//! opaque and transmissive halves when a transmissive material is drawn) → tonemap.

pub mod ambient_occlusion;
pub mod draw_plan;
pub mod pbr_forward;
pub mod scene_color;
pub mod tonemap;

use ash::vk;

/// What a pass gets to record one frame (STYLE.md: never `&mut Renderer`).
pub struct FrameCtx<'a> {
    pub cmd: vk::CommandBuffer,
    pub descriptors: &'a crate::gpu::descriptors::DescriptorPool,
    pub extent: vk::Extent2D,
    /// Where the frame's instance records are (`GpuInstance`, read as vertex binding 1 by the
    /// geometry passes), for passes that draw the scene.
    pub instances: Option<(vk::Buffer, vk::DeviceSize)>,
}

/// Full-target viewport with negative height, so clip-space +Y is up (VK_KHR_maintenance1,
/// core since Vulkan 1.1).
pub fn flipped_viewport(extent: vk::Extent2D) -> vk::Viewport {
    vk::Viewport {
        x: 0.0,
        y: extent.height as f32,
        width: extent.width as f32,
        height: -(extent.height as f32),
        min_depth: 0.0,
        max_depth: 1.0,
    }
}

pub fn full_scissor(extent: vk::Extent2D) -> vk::Rect2D {
    vk::Rect2D { offset: vk::Offset2D::default(), extent }
}
