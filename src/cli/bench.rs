//! `glint bench`: render a scene N times and print a timing table (and --stats JSON).

use anyhow::Result;
use clap::Args;

use super::frames::render_frames;
use super::options::{FrameOptions, SceneArg};
use super::setup;
use super::stats::ProcessClock;
use glint::OffscreenTarget;

#[derive(Args, Debug)]
pub struct BenchArgs {
    #[command(flatten)]
    pub scene: SceneArg,

    /// Frames to time
    #[arg(long, value_name = "N", default_value_t = 30, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: u32,

    #[command(flatten)]
    pub frame: FrameOptions,
}

pub fn run(args: BenchArgs, clock: &ProcessClock) -> Result<()> {
    let mut session = setup::start(args.scene.scene.as_deref(), &args.frame)?;
    let (width, height) = session.size;
    let target = OffscreenTarget::new(&session.device, width, height)?;
    let (stats, gpu_ms) = render_frames(&mut session, &target, args.frames, clock)?;
    let min = gpu_ms.iter().copied().fold(f64::INFINITY, f64::min);
    let max = gpu_ms.iter().copied().fold(0.0, f64::max);
    println!(
        "glint bench: {} scene ({} triangles, {} lights), {width}x{height}, msaa {}, brdf {:?}, on '{}'",
        session.scene_name,
        session.scene.triangle_count,
        session.lights.len(),
        session.settings.msaa,
        session.settings.brdf,
        session.device.info.name
    );
    println!("  {:<22}{:>10.1} ms", "load", stats.load_ms);
    println!("  {:<22}{:>10.1} ms", "IBL bake", stats.bake_ms);
    println!("  {:<22}{:>10.1} ms", "upload", stats.upload_ms);
    println!("  {:<22}{:>10.1} ms", "start to first frame", stats.first_frame_ms);
    println!(
        "  {:<22}{:>10.1} ms  (median of {}, min {min:.1}, max {max:.1})",
        "frame, GPU",
        stats.frame_ms,
        gpu_ms.len()
    );
    println!("  {:<22}{:>10.1} ms  (record + submit + wait)", "frame, CPU wall", stats.frame_cpu_ms);
    println!("  {:<22}{:>10.1} MiB", "peak RSS", stats.peak_rss_mb);
    if args.frame.stats {
        println!("{}", stats.to_json());
    }
    Ok(())
}
