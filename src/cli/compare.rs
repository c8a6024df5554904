//! `glint compare EXPECTED ACTUAL`: the figures of `glint::compare` for two images, a verdict
//! against a threshold (exit 0 within it, 1 over it, 2 when the files cannot be compared), an
//! optional heat map and a one-line JSON report.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::{Args, ValueEnum};

use crate::app::output::{OutputFile, OutputFormat};
use glint::compare::{compare_files, heatmap, json_number, Comparison, Metric};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MetricArg {
    /// mean FLIP error, 0–1 (passes at or below the threshold; default 0.01)
    Flip,
    /// the render-fidelity YIQ RMS ratio in dB, over ACTUAL's covered pixels (at or below;
    /// default −22)
    Db,
    /// PSNR of RGB in dB (at or above; default 40)
    Psnr,
    /// the largest channel difference, 0–1 (at or below; default 1/255)
    Max,
}

impl From<MetricArg> for Metric {
    fn from(m: MetricArg) -> Self {
        match m {
            MetricArg::Flip => Metric::Flip,
            MetricArg::Db => Metric::Db,
            MetricArg::Psnr => Metric::Psnr,
            MetricArg::Max => Metric::Max,
        }
    }
}

#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The reference image (PNG, JPEG, WebP or OpenEXR)
    pub expected: PathBuf,
    /// The image to judge, of the same size
    pub actual: PathBuf,
    /// The figure the verdict is taken on
    #[arg(long, value_enum, default_value_t = MetricArg::Flip)]
    pub metric: MetricArg,
    /// The limit of that figure [default: per metric, see --metric]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub threshold: Option<f64>,
    /// Write where they differ as a PNG: FLIP's error through its magma colour map for
    /// `flip`, the largest channel difference through the same map otherwise
    #[arg(long, value_name = "DIFF.png")]
    pub heatmap: Option<PathBuf>,
    /// Print one JSON line with every figure instead of the text report
    #[arg(long)]
    pub json: bool,
}

/// Runs the comparison; the exit status is the verdict (2 with one sentence on stderr when the
/// inputs cannot be compared).
pub fn run(args: CompareArgs) -> ExitCode {
    match judge(&args) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("glint: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn judge(args: &CompareArgs) -> Result<bool> {
    let metric = Metric::from(args.metric);
    let threshold = args.threshold.unwrap_or(metric.default_threshold());
    if threshold.is_nan() {
        bail!("--threshold must be a number");
    }
    // The heat map's path is checked before the work.
    let heatmap_file = match &args.heatmap {
        Some(path) => {
            let file = OutputFile::create(path)?;
            if file.format != OutputFormat::Png {
                bail!("cannot write '{}': a heat map is a .png", path.display());
            }
            Some(file)
        }
        None => None,
    };
    let started = std::time::Instant::now();
    let comparison = compare_files(&args.expected, &args.actual)?;
    let seconds = started.elapsed().as_secs_f64();
    let value = metric.value(&comparison);
    let pass = metric.passes(value, threshold);
    if let Some(file) = heatmap_file {
        let rgb = heatmap(metric.map(&comparison));
        let rgba: Vec<u8> = rgb.chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect();
        file.write_png(comparison.width, comparison.height, &rgba)?;
    }
    if args.json {
        println!("{}", json(args, &comparison, metric, threshold, pass, seconds));
    } else {
        let verdict = if pass { "within" } else { "over" };
        println!(
            "{}: {} {verdict} {threshold} (flip {:.5}, db {:.2}, psnr {:.2}, max {:.5}; {} of {} pixels differ)",
            args.actual.display(),
            metric.name(),
            comparison.flip,
            comparison.db,
            comparison.psnr,
            comparison.max,
            comparison.differing,
            comparison.width as u64 * comparison.height as u64
        );
    }
    Ok(pass)
}

fn json(args: &CompareArgs, c: &Comparison, metric: Metric, threshold: f64, pass: bool, seconds: f64) -> String {
    let path = |p: &PathBuf| serde_json::Value::String(p.display().to_string()).to_string();
    format!(
        "{{\"expected\":{},\"actual\":{},\"width\":{},\"height\":{},\"flip\":{},\"db\":{},\"psnr\":{},\"max\":{},\"differing_pixels\":{},\"metric\":\"{}\",\"threshold\":{},\"pass\":{pass},\"seconds\":{seconds:.3}}}",
        path(&args.expected),
        path(&args.actual),
        c.width,
        c.height,
        json_number(c.flip),
        json_number(c.db),
        json_number(c.psnr),
        json_number(c.max),
        c.differing,
        metric.name(),
        json_number(threshold),
    )
}
