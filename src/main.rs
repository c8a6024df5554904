//! The `glint` binary: parses the command line and dispatches; nothing else.

mod app;
mod cli;
mod viewer;

use std::process::ExitCode;

use anyhow::Result;
use clap::error::ErrorKind;
use clap::{Parser, Subcommand};

use app::stats::ProcessClock;

#[global_allocator]
static ALLOCATOR: app::huge_pages::HugePageHint = app::huge_pages::HugePageHint;

fn main() -> ExitCode {
    let clock = ProcessClock::start();
    limit_mmap_threshold();
    env_logger::Builder::from_env(env_logger::Env::new().filter_or("GLINT_LOG", "warn").write_style("GLINT_LOG_STYLE"))
        .format_timestamp(None)
        .format_target(false)
        .init();
    std::panic::set_hook(Box::new(|info| {
        if glint::scene::gltf::guard::is_active() {
            return; // a dependency panicked inside a guarded call; it becomes an error message
        }
        let location = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        let payload = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        eprintln!("glint: internal error{location}: {payload} (this is a bug; please report it)");
    }));

    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(e),
    };
    // Its exit status is its verdict, and it uses no GPU.
    let cli = match cli.command {
        Command::Compare(args) => return cli::compare::run(args),
        command => Cli { command },
    };
    let validation = app::device::desc_from_env().validation;
    let result = run(cli, &clock);
    // Every GPU object is gone by now, so validation messages from destruction are counted.
    let messages = glint::gpu::instance::messages_reported();
    match result {
        Err(e) => {
            eprintln!("glint: {}", one_sentence(&e));
            ExitCode::FAILURE
        }
        Ok(()) if validation && messages > 0 => {
            eprintln!("glint: the Vulkan validation layer reported {messages} error(s) or warning(s) (see above)");
            ExitCode::from(3)
        }
        Ok(()) => ExitCode::SUCCESS,
    }
}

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
    Render(cli::render::RenderArgs),
    /// Render a scene repeatedly and print frame timings
    Bench(cli::bench::BenchArgs),
    /// Open a scene in a window: orbit camera, drag-and-drop, a UI panel (H hides it)
    View(viewer::ViewArgs),
    /// Bake an environment's IBL maps into KTX2 files
    Bake(cli::bake::BakeArgs),
    /// Describe a glTF file: contents, textures, extensions and import warnings
    Info(cli::info::InfoArgs),
    /// Compare two images (FLIP, render-fidelity dB, PSNR, largest difference): exit 0 within
    /// the threshold, 1 over it, 2 when they cannot be compared
    Compare(cli::compare::CompareArgs),
    /// Render a manifest of jobs in one process (optionally compared with expected images),
    /// sharded for CI, with JSON and JUnit reports
    Batch(cli::batch::BatchArgs),
}

pub fn run(cli: Cli, clock: &ProcessClock) -> Result<()> {
    match cli.command {
        Command::Render(args) => cli::render::run(args, clock),
        Command::Bench(args) => cli::bench::run(args, clock),
        Command::View(args) => viewer::run(args, clock),
        Command::Bake(args) => cli::bake::run(args),
        Command::Info(args) => cli::info::run(args),
        Command::Batch(args) => cli::batch::run(args),
        Command::Compare(_) => unreachable!("compare exits from main with its verdict"),
    }
}

/// Help and version go to stdout with status 0; anything else is one line on stderr.
fn usage_error(e: clap::Error) -> ExitCode {
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(2)
        }
        _ => {
            eprintln!("glint: {}", clap_sentence(&e));
            ExitCode::from(2)
        }
    }
}

/// clap's message up to its usage block, joined into one line (also for a batch job's options).
fn clap_sentence(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let lines: Vec<&str> = rendered
        .lines()
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .filter(|l| !l.trim_start().starts_with("tip:"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    lines.join(" ").trim_start_matches("error: ").to_string()
}

/// The error and its causes joined into one line, without repeating a cause already quoted,
/// and the install hint of a device error that has one.
fn one_sentence(e: &anyhow::Error) -> String {
    let mut text = e.to_string();
    for cause in e.chain().skip(1) {
        let cause = cause.to_string();
        if !text.contains(&cause) {
            text.push_str(": ");
            text.push_str(&cause);
        }
    }
    if let Some(hint) = e.chain().find_map(|c| c.downcast_ref::<glint::gpu::Error>()).and_then(app::device::hint) {
        text.push_str("; ");
        text.push_str(hint);
    }
    text
}

/// glibc raises its mmap threshold dynamically (up to 32 MiB) once large blocks are freed, after
/// which decoded textures and staging copies come from the heap and are not returned to the OS
/// when freed. Pinning the threshold at 1 MiB keeps pixel buffers mmapped: DamagedHelmet's peak
/// RSS measured 305 → 265 MiB.
fn limit_mmap_threshold() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator tuning; called before any other thread exists.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 1 << 20);
    }
}

/// Returns freed heap pages to the OS (glibc keeps them otherwise). The viewer calls it after
/// swapchain recreation, which frees a window-size worth of driver allocations each time.
pub fn release_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only releases unused pages of the allocator's own arenas.
    unsafe {
        libc::malloc_trim(0);
    }
}
