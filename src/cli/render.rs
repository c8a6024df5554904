//! `glint render`: one image of a scene to PNG or EXR.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use super::frames::render_frames;
use crate::app::options::{FrameOptions, SceneArg};
use crate::app::output::{OutputFile, OutputFormat};
use crate::app::setup;
use crate::app::stats::ProcessClock;
use glint::OffscreenTarget;

#[derive(Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArg,

    /// Output file: .png (tone-mapped, sRGB, RGBA8) or .exr (linear RGBA f32 radiance ×
    /// exposure, before tone mapping)
    #[arg(short = 'o', long = "output", value_name = "OUT.png|OUT.exr")]
    pub output: PathBuf,

    /// Frames to render (the image is the last; --stats reports medians over all)
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: u32,

    #[command(flatten)]
    pub frame: FrameOptions,
}

pub fn run(args: RenderArgs, clock: &ProcessClock) -> Result<()> {
    // Check the output before spending time on the render.
    let output = OutputFile::create(&args.output)?;
    let mut session = setup::start(args.scene.scene.as_deref(), &args.frame)?;
    let (width, height) = session.size;
    let target = OffscreenTarget::new(&session.device, width, height)?;
    let (stats, _) = render_frames(&mut session, &target, args.frames, clock, Default::default())?;

    match output.format {
        OutputFormat::Png => {
            let rgba = target.read_back(&session.device)?;
            output.write_png(width, height, &rgba)?;
        }
        OutputFormat::Exr => {
            let hdr = session.renderer.read_back_hdr()?;
            output.write_exr(width, height, &hdr)?;
        }
    }
    if args.frame.stats {
        println!("{}", stats.to_json());
    }
    Ok(())
}
