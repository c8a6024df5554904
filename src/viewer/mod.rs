//! `glint view`: a winit window on a Vulkan swapchain — the only code that knows about winit.
//! The renderer draws into the acquired swapchain image exactly as it draws into an offscreen
//! target for `glint render`; the UI (egui) is recorded on top through the overlay hook.
//!
//! Layout: `app` (winit's event loop callbacks), `view` (the window's GPU state and one frame),
//! `controls` (mouse and keys → camera, on `glint::scene::orbit`), `ui` (the egui panel),
//! `overlay` (egui on our device), `loader` (loading off the render thread), `script`
//! (`--frames`, `--screenshot`, `--drop`, the resize storm), `command` (the equivalent
//! `glint render` command line).

mod app;
mod command;
mod controls;
mod loader;
mod overlay;
mod script;
mod texture_mirror;
mod ui;
mod view;

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use winit::event_loop::{ControlFlow, EventLoop};

use crate::app::options::{FrameOptions, SceneArg};
use crate::app::stats::ProcessClock;

#[derive(Args, Debug)]
pub struct ViewArgs {
    #[command(flatten)]
    pub scene: SceneArg,

    /// Render N frames, then exit (scripted use; with --screenshot, the image is the last frame)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub frames: Option<u32>,

    /// Write the 3D view (without the UI) to PATH after the last frame and exit: .png
    /// (tone-mapped) or .exr (linear), as `glint render` writes them [implies --frames 1]
    #[arg(long, value_name = "PATH")]
    pub screenshot: Option<PathBuf>,

    /// Present without waiting for vertical blank (MAILBOX, else IMMEDIATE, when available)
    #[arg(long)]
    pub no_vsync: bool,

    /// Play animations during a scripted run too (they otherwise hold still at --time)
    #[arg(long)]
    pub play: bool,

    /// Start with the skeleton overlay on (skinned scenes; drawn with the UI panel)
    #[arg(long)]
    pub skeleton: bool,

    /// Start with the UI panel hidden (H toggles it)
    #[arg(long)]
    pub hide_ui: bool,

    /// Load FILE after the first frame as if it were dropped on the window (repeatable; with
    /// --frames, frames are counted once the loads have finished)
    #[arg(long = "drop", value_name = "FILE")]
    pub drops: Vec<PathBuf>,

    /// Test aid: N programmatic window resizes (including 0×0 and 1×1) before the counted
    /// frames
    #[arg(long, value_name = "N", hide = true)]
    pub resize_storm: Option<u32>,

    #[command(flatten)]
    pub frame: FrameOptions,
}

pub fn run(args: ViewArgs, clock: &ProcessClock) -> Result<()> {
    // Fail before opening a window when the screenshot cannot be written.
    let screenshot = args.screenshot.as_deref().map(crate::app::output::OutputFile::create).transpose()?;
    let event_loop = EventLoop::new().context(
        "cannot open a window: no X11 display (set DISPLAY, e.g. run under Xvfb; Wayland sessions need XWayland)",
    )?;
    event_loop.set_control_flow(ControlFlow::Wait);
    let mut app = app::App::new(args, screenshot, clock.0);
    event_loop.run_app(&mut app).context("the window's event loop failed")?;
    app.finish()
}
