//! `glint bake`: bake an environment's IBL set and write it as KTX2 files, with a progress bar
//! and per-stage timings.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use glint::gpu::Device;
use glint::scene::environment::EnvironmentImage;
use glint::Environment;

#[derive(Args, Debug)]
pub struct BakeArgs {
    /// An equirect .hdr/.exr panorama, or `studio` / `sky`
    #[arg(value_name = "ENV")]
    pub env: String,

    /// Output directory for irradiance.ktx2, prefiltered.ktx2, lut-khronos.ktx2, lut-seed.ktx2
    #[arg(short = 'o', long = "output", value_name = "DIR", default_value = "ibl")]
    pub output: PathBuf,
}

pub fn run(args: BakeArgs) -> Result<()> {
    let start = Instant::now();
    let image = match args.env.to_ascii_lowercase().as_str() {
        "studio" => EnvironmentImage::studio(1024),
        "sky" => EnvironmentImage::sky(1024),
        _ => EnvironmentImage::load(std::path::Path::new(&args.env))?,
    };
    let load_ms = start.elapsed().as_secs_f64() * 1e3;
    std::fs::create_dir_all(&args.output).with_context(|| format!("cannot create '{}'", args.output.display()))?;
    let device = Device::new(&crate::app::device::desc_from_env())?;

    let bar = ProgressBar::new(4);
    bar.set_style(
        ProgressStyle::with_template("{prefix:>10} [{bar:24}] {pos}/{len} {msg}")
            .expect("the template is valid")
            .progress_chars("=> "),
    );
    bar.set_prefix("baking");
    let mut stages = Vec::new();
    let environment = Environment::bake_with_progress(&device, &image, &mut |stage, ms| {
        bar.inc(1);
        bar.set_message(format!("{stage} {ms:.0} ms"));
        stages.push((stage.to_string(), ms));
    })?;
    bar.finish_and_clear();
    let write_start = Instant::now();
    environment.store(&device, &|name| args.output.join(format!("{name}.ktx2")))?;
    let write_ms = write_start.elapsed().as_secs_f64() * 1e3;

    println!("glint bake: {} ({}x{}) on '{}'", args.env, image.width, image.height, device.info.name);
    println!("  {:<14}{:>9.1} ms", "load", load_ms);
    for (stage, ms) in &stages {
        println!("  {:<14}{:>9.1} ms", stage, ms);
    }
    let bake_ms: f64 = stages.iter().map(|(_, ms)| ms).sum();
    println!("  {:<14}{:>9.1} ms", "bake total", bake_ms);
    println!("  {:<14}{:>9.1} ms  → {}", "write KTX2", write_ms, args.output.display());
    Ok(())
}
