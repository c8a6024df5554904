//! Rendering N frames of a session while timing each (shared by `render` and `bench`).

use anyhow::Result;
use std::time::Instant;

use crate::app::setup::{ms_since, Session};
use crate::app::stats::{median, peak_rss_mb, ProcessClock, Stats};
use glint::OffscreenTarget;

/// What changes before each frame `render_frames` draws.
#[derive(Clone, Copy, Debug, Default)]
pub struct PerFrame {
    /// Pose the session's animation 1/60 s further on.
    pub animate: bool,
    /// Render the shadow maps again (to time them).
    pub shadows: bool,
    /// Compute the ambient occlusion again (to time it).
    pub ssao: bool,
}

/// Renders `frames` frames into `target`, each waited for, and returns the timings.
pub fn render_frames(
    session: &mut Session,
    target: &OffscreenTarget,
    frames: u32,
    clock: &ProcessClock,
    each: PerFrame,
) -> Result<(Stats, Vec<f64>)> {
    let mut cpu_ms = Vec::new();
    let mut gpu_ms = Vec::new();
    let mut timings = Vec::new();
    let mut pose_ms = Vec::new();
    let mut first_frame_ms = 0.0;
    for i in 0..frames.max(1) {
        if let (true, Some(animation)) = (each.animate, session.animation) {
            let start = Instant::now();
            session.scene.pose(Some((animation, i as f32 / 60.0)));
            pose_ms.push(ms_since(start));
        }
        if each.shadows {
            session.renderer.invalidate_shadows();
        }
        if each.ssao {
            session.renderer.invalidate_ambient_occlusion();
        }
        let start = Instant::now();
        session.renderer.render(
            &session.scene,
            &session.camera,
            &session.lights,
            &session.settings,
            &target.target(),
        )?;
        let completed = session.renderer.finish_timings()?;
        gpu_ms.extend(completed.iter().map(|t| t.total_ms));
        timings.extend(completed);
        cpu_ms.push(ms_since(start));
        if i == 0 {
            first_frame_ms = ms_since(clock.0);
            crate::app::stats::log_rss("first frame");
        }
    }
    let stats = Stats {
        load_ms: session.load_ms,
        bake_ms: session.bake_ms,
        upload_ms: session.upload_ms,
        first_frame_ms,
        frame_ms: median(&gpu_ms),
        gpu_passes_ms: pass_medians(&timings),
        frame_cpu_ms: median(&cpu_ms),
        frames: cpu_ms.len(),
        peak_rss_mb: peak_rss_mb(),
        pose_ms: median(&pose_ms),
        draw_calls: session.renderer.frame_stats().draw_calls,
        objects: session.renderer.frame_stats().objects,
        culled: session.renderer.frame_stats().culled,
        covered_pixels: None,
        pipelines_ms: session.device.pipeline_creation_ms(),
        readback_ms: None,
        write_ms: None,
    };
    Ok((stats, gpu_ms))
}

/// Each pass's median GPU time over the frames that ran it, and how many did, in the order the
/// passes first ran.
fn pass_medians(timings: &[glint::gpu::FrameTiming]) -> Vec<(&'static str, f64, usize)> {
    let mut by_pass: Vec<(&'static str, Vec<f64>)> = Vec::new();
    for &(label, ms) in timings.iter().flat_map(|t| &t.passes) {
        match by_pass.iter_mut().find(|(l, _)| *l == label) {
            Some((_, times)) => times.push(ms),
            None => by_pass.push((label, vec![ms])),
        }
    }
    by_pass.into_iter().map(|(label, times)| (label, median(&times), times.len())).collect()
}
