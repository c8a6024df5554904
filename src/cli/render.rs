//! `glint render`: one image of a scene to PNG or EXR.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Result;
use clap::Args;

use super::frames::render_frames;
use crate::app::options::{FrameOptions, SceneArg};
use crate::app::output::{OutputFile, OutputFormat};
use crate::app::setup::{self, ms_since};
use crate::app::stats::ProcessClock;
use glint::{Camera, OffscreenTarget, Renderer};

#[derive(Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArg,

    /// Output file: .png (tone-mapped, sRGB, RGBA8) or .exr (linear RGBA f32 radiance ×
    /// exposure, before tone mapping)
    #[arg(short = 'o', long = "output", value_name = "OUT.png|OUT.exr")]
    pub output: PathBuf,

    /// A turntable: N images around the scene from one load, the camera turned 360/N degrees
    /// about the vertical through its target between them, written as OUT-000.png, OUT-001.png, …
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=3600))]
    pub orbit_steps: Option<u32>,

    /// Frames to render (the image is the last; --stats reports medians over all)
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: u32,

    #[command(flatten)]
    pub frame: FrameOptions,
}

pub fn run(args: RenderArgs, clock: &ProcessClock) -> Result<()> {
    // Check the outputs before spending time on the render.
    let outputs = output_files(&args.output, args.orbit_steps)?;
    let mut session = setup::start(args.scene.scene.as_deref(), &args.frame)?;
    let (width, height) = session.size;
    let target = OffscreenTarget::new(&session.device, width, height)?;
    let first = session.camera;
    let steps = outputs.len() as u32;
    for (k, output) in outputs.into_iter().enumerate() {
        if args.orbit_steps.is_some() {
            session.camera = turned(&first, &args.frame, k as f32 * 360.0 / steps as f32);
        }
        let (mut stats, _) = render_frames(&mut session, &target, args.frames, clock, Default::default())?;
        let (readback_ms, write_ms) = write_output(output, &target, &mut session.renderer)?;
        (stats.readback_ms, stats.write_ms) = (Some(readback_ms), Some(write_ms));
        if args.frame.stats {
            println!("{}", stats.to_json());
        }
    }
    Ok(())
}

/// Writes the frame last rendered into `target`: tone-mapped to PNG, or its linear radiance to
/// EXR. Returns how long the read-back and the file's encoding and writing took (ms).
pub(crate) fn write_output(
    output: OutputFile,
    target: &OffscreenTarget,
    renderer: &mut Renderer,
) -> Result<(f64, f64)> {
    let extent = target.image.extent();
    let (width, height) = (extent.width, extent.height);
    let started = Instant::now();
    let read_ms;
    match output.format {
        OutputFormat::Png => {
            let rgba = target.read_back(renderer.device())?;
            read_ms = ms_since(started);
            output.write_png(width, height, &rgba)?;
        }
        OutputFormat::Exr => {
            let rgba = renderer.read_back_hdr()?;
            read_ms = ms_since(started);
            output.write_exr(width, height, &rgba)?;
        }
    }
    Ok((read_ms, ms_since(started) - read_ms))
}

/// The files a render writes: OUT itself, or OUT-000 … for a turntable of `steps`.
pub(crate) fn output_files(output: &Path, steps: Option<u32>) -> Result<Vec<OutputFile>> {
    match steps {
        None => Ok(vec![OutputFile::create(output)?]),
        Some(steps) => (0..steps).map(|k| OutputFile::create(&step_path(output, k))).collect(),
    }
}

/// OUT.png → OUT-007.png for step 7.
fn step_path(output: &Path, k: u32) -> PathBuf {
    let stem = output.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let extension = output.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_default();
    output.with_file_name(format!("{stem}-{k:03}.{extension}"))
}

/// The camera turned by `degrees` about the vertical through its target (+Z towards +X, like
/// --orbit's θ). With --orbit the step is that orbit at θ + degrees, so that each image is the one
/// `render --orbit` draws at that angle.
pub(crate) fn turned(first: &Camera, options: &FrameOptions, degrees: f32) -> Camera {
    if let (Some((theta, phi, radius)), None, None) = (options.orbit, options.eye, options.camera) {
        return Camera::orbit(first.target, theta + degrees, phi, radius, first.fov_y);
    }
    let offset = glam::Quat::from_rotation_y(degrees.to_radians()) * (first.eye - first.target);
    Camera { eye: first.target + offset, ..*first }
}
