//! The `glint` command line: one file per subcommand.

pub mod bake;
pub mod bench;
mod frames;
pub mod info;
pub mod options;
pub mod output;
pub mod render;
pub mod setup;
pub mod stats;

use anyhow::Result;
use clap::{Parser, Subcommand};

use stats::ProcessClock;

#[derive(Parser, Debug)]
#[command(
    name = "glint",
    version,
    about = "A physically based glTF 2.0 renderer on Vulkan",
    long_about = "A physically based glTF 2.0 renderer on Vulkan.\n\n\
        Without a SCENE, the built-in demo (a 7×7 metalness × roughness sphere grid under a \
        directional, a point and a spot light) is rendered.\n\n\
        Environment: GLINT_DEVICE=<name substring> picks the Vulkan device; GLINT_VALIDATION=1 \
        enables the Khronos validation layer (any message makes the command fail); GLINT_LOG \
        sets the log level (error, warn, info, debug)."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render a scene to a PNG (tone-mapped) or an EXR (linear radiance)
    Render(render::RenderArgs),
    /// Render a scene repeatedly and print frame timings
    Bench(bench::BenchArgs),
    /// Open a scene in a window: orbit camera, drag-and-drop, a UI panel (H hides it)
    View(crate::viewer::ViewArgs),
    /// Bake an environment's IBL maps into KTX2 files
    Bake(bake::BakeArgs),
    /// Describe a glTF file: contents, textures, extensions and import warnings
    Info(info::InfoArgs),
}

pub fn run(cli: Cli, clock: &ProcessClock) -> Result<()> {
    match cli.command {
        Command::Render(args) => render::run(args, clock),
        Command::Bench(args) => bench::run(args, clock),
        Command::View(args) => crate::viewer::run(args, clock),
        Command::Bake(args) => bake::run(args),
        Command::Info(args) => info::run(args),
    }
}
