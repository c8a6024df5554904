//! Rendering N frames of a session while timing each (shared by `render` and `bench`).

use anyhow::Result;
use std::time::Instant;

use crate::app::setup::{ms_since, Session};
use crate::app::stats::{median, peak_rss_mb, ProcessClock, Stats};
use glint::OffscreenTarget;

/// Renders `frames` frames into `target`, each waited for, and returns the timings. With
/// `animate`, each frame first poses the session's animation 1/60 s further on; with
/// `refresh_shadows` every frame renders its shadow maps again (to time them).
pub fn render_frames(
    session: &mut Session,
    target: &OffscreenTarget,
    frames: u32,
    clock: &ProcessClock,
    (animate, refresh_shadows): (bool, bool),
) -> Result<(Stats, Vec<f64>)> {
    let mut cpu_ms = Vec::new();
    let mut gpu_ms = Vec::new();
    let mut pose_ms = Vec::new();
    let mut first_frame_ms = 0.0;
    for i in 0..frames.max(1) {
        if let (true, Some(animation)) = (animate, session.animation) {
            let start = Instant::now();
            session.scene.pose(Some((animation, i as f32 / 60.0)));
            pose_ms.push(ms_since(start));
        }
        if refresh_shadows {
            session.renderer.invalidate_shadows();
        }
        let start = Instant::now();
        session.renderer.render(
            &session.scene,
            &session.camera,
            &session.lights,
            &session.settings,
            &target.target(),
        )?;
        gpu_ms.extend(session.renderer.finish()?);
        cpu_ms.push(ms_since(start));
        if i == 0 {
            first_frame_ms = ms_since(clock.0);
        }
    }
    let stats = Stats {
        load_ms: session.load_ms,
        bake_ms: session.bake_ms,
        upload_ms: session.upload_ms,
        first_frame_ms,
        frame_ms: median(&gpu_ms),
        frame_cpu_ms: median(&cpu_ms),
        frames: cpu_ms.len(),
        peak_rss_mb: peak_rss_mb(),
        pose_ms: median(&pose_ms),
        draw_calls: session.renderer.frame_stats().draw_calls,
        objects: session.renderer.frame_stats().objects,
        culled: session.renderer.frame_stats().culled,
    };
    Ok((stats, gpu_ms))
}
