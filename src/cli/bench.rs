//! `glint bench`: render a scene N times and print a timing table (and --stats JSON).

use anyhow::Result;
use clap::Args;

use super::frames::{render_frames, PerFrame};
use crate::app::options::{FrameOptions, SceneArg};
use crate::app::setup;
use crate::app::stats::ProcessClock;
use glint::OffscreenTarget;

#[derive(Args, Debug)]
pub struct BenchArgs {
    #[command(flatten)]
    pub scene: SceneArg,

    /// Frames to time
    #[arg(long, value_name = "N", default_value_t = 30, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: u32,

    /// Advance the animation by 1/60 s before each frame (measures posing + deformation)
    #[arg(long)]
    pub animate: bool,

    /// Render the shadow maps every frame, as if a light or caster moved (they are otherwise
    /// rendered once for a still scene)
    #[arg(long)]
    pub shadow_refresh: bool,

    /// Compute the ambient occlusion every frame, as if the camera moved (it is otherwise
    /// computed once for a still view)
    #[arg(long)]
    pub ssao_refresh: bool,

    /// Instead of SCENE, a generated 8,385-vertex sphere with this many morph targets,
    /// all weights animated
    #[arg(long, value_name = "TARGETS", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub morph_stress: Option<u32>,

    /// Instead of SCENE, a generated grid of this many small spheres (four materials in runs
    /// of 64): measures culling and instancing (compare with --no-culling --no-instancing)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1_000_000), conflicts_with = "morph_stress")]
    pub many: Option<u32>,

    #[command(flatten)]
    pub frame: FrameOptions,
}

/// The pixels the scene covers: the same frame once more without background or skybox, its
/// pixels of nonzero alpha counted (a figure of shading work that does not depend on framing).
fn covered_pixels(session: &mut setup::Session, target: &OffscreenTarget) -> Result<u64> {
    let settings = glint::FrameSettings { background: None, skybox: None, ..session.settings.clone() };
    session.renderer.render(&session.scene, &session.camera, &session.lights, &settings, &target.target())?;
    session.renderer.finish()?;
    let rgba = target.read_back(&session.device)?;
    Ok(rgba.chunks_exact(4).filter(|p| p[3] > 0).count() as u64)
}

pub fn run(args: BenchArgs, clock: &ProcessClock) -> Result<()> {
    let start = setup::StartOptions {
        device: crate::app::device::desc_from_env(),
        skybox_by_default: false,
        ground_by_default: false,
        inspect: None,
        scene: args
            .morph_stress
            .map(|n| (glint::scene::demo::morph_stress(n as usize), format!("morph stress ({n} targets)")))
            .or_else(|| args.many.map(|n| (glint::scene::demo::instance_grid(n as usize), format!("{n} objects")))),
    };
    let mut session = setup::start_with(args.scene.scene.as_deref(), &args.frame, start)?;
    let (width, height) = session.size;
    let target = OffscreenTarget::new(&session.device, width, height)?;
    let (mut stats, gpu_ms) = render_frames(
        &mut session,
        &target,
        args.frames,
        clock,
        PerFrame { animate: args.animate, shadows: args.shadow_refresh, ssao: args.ssao_refresh },
    )?;
    // What the last timed frame did (the coverage frame after it is drawn with its maps cached).
    let last = session.renderer.frame_stats();
    stats.covered_pixels = Some(covered_pixels(&mut session, &target)?);
    let min = gpu_ms.iter().copied().fold(f64::INFINITY, f64::min);
    let max = gpu_ms.iter().copied().fold(0.0, f64::max);
    println!(
        "glint bench: {} scene ({} triangles, {} lights), {width}x{height}, msaa {}, brdf {:?}, on '{}'",
        session.scene_name,
        session.scene.triangle_count(),
        session.lights.len(),
        session.settings.msaa,
        session.settings.brdf,
        session.device.info.name
    );
    println!("  {:<22}{:>10.1} ms", "load", stats.load_ms);
    println!("  {:<22}{:>10.1} ms", "IBL bake", stats.bake_ms);
    println!("  {:<22}{:>10.1} ms", "upload", stats.upload_ms);
    println!("  {:<22}{:>10.1} ms", "start to first frame", stats.first_frame_ms);
    println!("  {:<22}{:>10.1} ms  (summed over the pipelines created)", "pipeline creation", stats.pipelines_ms);
    println!(
        "  {:<22}{:>10.1} ms  (median of {}, min {min:.1}, max {max:.1})",
        "frame, GPU",
        stats.frame_ms,
        gpu_ms.len()
    );
    for &(label, ms, frames) in &stats.gpu_passes_ms {
        let of = if frames < gpu_ms.len() { format!(", {frames} of {} frames", gpu_ms.len()) } else { String::new() };
        println!("    {label:<20}{ms:>10.1} ms  (median{of})");
    }
    println!("  {:<22}{:>10.1} ms  (record + submit + wait)", "frame, CPU wall", stats.frame_cpu_ms);
    let covered = stats.covered_pixels.unwrap_or(0);
    if covered > 0 {
        println!(
            "  {:<22}{:>10.1} ms  ({:.3} Mpx covered of {:.3})",
            "GPU per Mpx covered",
            stats.frame_ms / (covered as f64 / 1e6),
            covered as f64 / 1e6,
            (width * height) as f64 / 1e6
        );
    }
    println!("  {:<22}{:>10}  (last frame)", "shadow layers", last.shadow_layers_rendered);
    let ssao = if !session.settings.ssao {
        "off"
    } else if last.ssao_computed {
        "computed"
    } else {
        "cached"
    };
    println!("  {:<22}{:>10}  (last frame)", "ambient occlusion", ssao);
    println!(
        "  {:<22}{:>10} ({} objects drawn, {} culled)",
        "draw calls", stats.draw_calls, stats.objects, stats.culled
    );
    if args.animate {
        println!("  {:<22}{:>10.3} ms  (median, CPU)", "animation update", stats.pose_ms);
    }
    println!("  {:<22}{:>10.1} MiB", "peak RSS", stats.peak_rss_mb);
    if args.frame.stats {
        println!("{}", stats.to_json());
    }
    Ok(())
}
