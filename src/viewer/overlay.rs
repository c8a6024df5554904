//! The UI layer: egui's winit integration for input, and egui-ash-renderer drawing into the
//! swapchain image on our own device, inside the frame's command buffer (through
//! `Renderer::render_with`'s overlay hook). The only viewer file that records Vulkan commands.

use std::collections::VecDeque;
use std::sync::Arc;

use anyhow::{Context, Result};
use ash::vk;
use egui_ash_renderer::{DynamicRendering, Options, RenderMode};
use winit::window::Window;

use glint::gpu::command::CommandPool;
use glint::gpu::{Device, FRAMES_IN_FLIGHT};
use glint::RenderTarget;

use super::texture_mirror::TextureMirror;

pub struct Overlay {
    pub ctx: egui::Context,
    state: egui_winit::State,
    painter: egui_ash_renderer::Renderer<egui_ash_renderer::allocator::DefaultAllocator>,
    /// Texture uploads (font atlas, …) allocate one-time command buffers here.
    upload_pool: CommandPool,
    /// Textures egui released, freed once the frame that last drew them has completed.
    to_free: VecDeque<(u64, Vec<egui::TextureId>)>,
    /// CPU copies of egui's textures, so that the painter is only given whole ones.
    mirror: TextureMirror,
    device: Arc<Device>,
}

/// One frame of UI, tessellated and ready to record.
pub struct UiFrame {
    primitives: Vec<egui::ClippedPrimitive>,
    pixels_per_point: f32,
    free: Vec<egui::TextureId>,
}

impl Overlay {
    pub fn new(device: &Arc<Device>, window: &Window, format: vk::Format) -> Result<Self> {
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::dark());
        let state = egui_winit::State::new(
            ctx.clone(),
            egui::ViewportId::ROOT,
            window,
            Some(window.scale_factor() as f32),
            None,
            Some(device.info.max_image_dimension_2d as usize),
        );
        let painter = egui_ash_renderer::Renderer::with_default_allocator(
            device.ash_instance(),
            device.physical_device(),
            device.ash_device().clone(),
            dynamic_rendering(format),
            Options { in_flight_frames: FRAMES_IN_FLIGHT, srgb_framebuffer: false, ..Default::default() },
        )
        .context("creating the egui renderer")?;
        let upload_pool = CommandPool::new(device, "egui texture uploads")?;
        Ok(Self {
            ctx,
            state,
            painter,
            upload_pool,
            to_free: VecDeque::new(),
            mirror: TextureMirror::default(),
            device: device.clone(),
        })
    }

    /// Feeds a window event to egui; true when egui wants it for itself (e.g. a drag on the
    /// panel), so the camera must not also react.
    pub fn on_window_event(&mut self, window: &Window, event: &winit::event::WindowEvent) -> bool {
        self.state.on_window_event(window, event).consumed
    }

    pub fn wants_pointer(&self) -> bool {
        self.ctx.egui_wants_pointer_input() || self.ctx.is_pointer_over_egui()
    }

    pub fn wants_keyboard(&self) -> bool {
        self.ctx.egui_wants_keyboard_input()
    }

    /// The swapchain format changed (recreation): rebuild the pipeline for it.
    pub fn set_format(&mut self, format: vk::Format) -> Result<()> {
        self.painter.set_render_mode(dynamic_rendering(format)).context("rebuilding the egui pipeline")
    }

    /// Runs the UI code and uploads changed textures. Waits for the queue only when egui
    /// changes a texture (the font atlas at start, new glyphs later).
    pub fn run(&mut self, window: &Window, ui: impl FnMut(&mut egui::Ui)) -> Result<UiFrame> {
        let input = self.state.take_egui_input(window);
        let mut output = self.ctx.run_ui(input, ui);
        // Both halves of the delta are handled here (egui asserts that none is dropped).
        let set = std::mem::take(&mut output.textures_delta.set);
        let free: Vec<_> = std::mem::take(&mut output.textures_delta.free).into_iter().collect();
        self.state.handle_platform_output(window, output.platform_output);
        let primitives = self.ctx.tessellate(output.shapes, output.pixels_per_point);
        if !set.is_empty() {
            let pool = self.upload_pool.raw();
            let (painter, mirror) = (&mut self.painter, &mut self.mirror);
            self.device
                .with_queue(|queue| {
                    for (id, deltas) in &set {
                        for delta in deltas {
                            // A patch goes in as the whole texture (`texture_mirror`).
                            let whole = mirror.whole(*id, delta);
                            painter.set_texture(queue, pool, *id, whole.as_ref().unwrap_or(delta))?;
                        }
                    }
                    Ok::<_, egui_ash_renderer::RendererError>(())
                })
                .context("uploading egui textures")?;
        }
        Ok(UiFrame { primitives, pixels_per_point: output.pixels_per_point, free })
    }

    /// Records the UI over `target` (a colour attachment holding the rendered frame).
    pub fn record(&mut self, cmd: vk::CommandBuffer, target: &RenderTarget, frame: &UiFrame) -> glint::gpu::Result<()> {
        let attachments = [vk::RenderingAttachmentInfo::default()
            .image_view(target.view)
            .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::LOAD)
            .store_op(vk::AttachmentStoreOp::STORE)];
        let rendering = vk::RenderingInfo::default()
            .render_area(vk::Rect2D { offset: vk::Offset2D::default(), extent: target.extent })
            .layer_count(1)
            .color_attachments(&attachments);
        let device = self.device.ash_device();
        // SAFETY: cmd is recording; the target view is alive until the frame completes.
        unsafe { device.cmd_begin_rendering(cmd, &rendering) };
        let drawn = self.painter.cmd_draw(cmd, target.extent, frame.pixels_per_point, &frame.primitives);
        // SAFETY: matches the begin above.
        unsafe { device.cmd_end_rendering(cmd) };
        drawn.map_err(|e| glint::gpu::Error::Unsupported(format!("drawing the UI failed: {e}")))
    }

    /// After the frame with timeline value `submitted`: schedule its freed textures, and free
    /// those whose last frame has completed.
    pub fn end_frame(&mut self, frame: UiFrame, submitted: u64) -> Result<()> {
        if !frame.free.is_empty() {
            self.to_free.push_back((submitted, frame.free));
        }
        let completed = self.device.completed_value()?;
        while self.to_free.front().is_some_and(|(value, _)| *value <= completed) {
            let (_, ids) = self.to_free.pop_front().expect("checked above");
            for id in ids {
                self.painter.free_texture(id).context("freeing egui textures")?;
                self.mirror.free(id);
            }
        }
        Ok(())
    }
}

fn dynamic_rendering(format: vk::Format) -> RenderMode {
    RenderMode::DynamicRendering(DynamicRendering {
        color_attachment_format: format,
        depth_attachment_format: None,
        stencil_attachment_format: None,
    })
}
