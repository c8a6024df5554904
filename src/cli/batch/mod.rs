//! `glint batch JOBS.json`: many renders in one process (one device; pipelines compiled, each
//! environment baked and each scene loaded once per worker), optionally each compared with an
//! expected image; a shard of the manifest for CI matrices; JSON and JUnit reports. A failing
//! job never stops the batch; the exit status says whether any failed.

mod manifest;
mod report;
mod runner;

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;

use glint::gpu::Device;
use manifest::Job;
use runner::{JobResult, Runner};

#[derive(Args, Debug)]
pub struct BatchArgs {
    /// The manifest: {"defaults": {OPTION: VALUE, …}, "jobs": [{"scene": …, "output": …,
    /// OPTION: VALUE, …, "expected": …, "metric": …, "threshold": …}, …]}
    pub manifest: PathBuf,

    /// Run only every N-th job from the I-th (1-based, in manifest order), e.g. one machine of a
    /// CI matrix of N
    #[arg(long, value_name = "I/N", value_parser = manifest::parse_shard)]
    pub shard: Option<(usize, usize)>,

    /// Render this many jobs at a time, each worker with its own renderer on the one device
    #[arg(long, value_name = "K", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub jobs: u32,

    /// Write the JSON report here
    #[arg(long, value_name = "REPORT.json")]
    pub report: Option<PathBuf>,

    /// Write a JUnit XML report here
    #[arg(long, value_name = "REPORT.xml")]
    pub junit: Option<PathBuf>,
}

pub fn run(args: BatchArgs) -> Result<()> {
    let started = Instant::now();
    let all = manifest::read(&args.manifest)?;
    let shard = args.shard.unwrap_or((1, 1));
    let jobs: Vec<Job> = all.into_iter().filter(|j| j.index % shard.1 == shard.0 - 1).collect();
    let device = Device::new(&crate::app::device::desc_from_env())?;
    let cache_dir = all_cache_dir(&jobs);
    let _pipeline_cache = crate::app::pipeline_cache::PipelineCacheFile::open(&device, cache_dir.as_deref());
    let results = run_jobs(&device, &jobs, args.jobs as usize)?;
    let seconds = started.elapsed().as_secs_f64();
    for r in &results {
        let line = match r.status {
            "error" | "failed" => format!("{}: {} ({})", r.job.name, r.status, r.message),
            _ => format!("{}: {} in {:.0} ms", r.job.name, r.status, r.render_ms + r.compare_ms),
        };
        println!("{line}");
    }
    let bad = results.iter().filter(|r| r.status == "failed" || r.status == "error").count();
    println!(
        "glint batch: {} jobs (shard {}/{}) in {seconds:.2} s, {bad} failed, with {} worker(s)",
        results.len(),
        shard.0,
        shard.1,
        args.jobs
    );
    if let Some(path) = &args.report {
        std::fs::write(path, report::json(&results, shard, seconds))
            .with_context(|| format!("cannot write '{}'", path.display()))?;
    }
    if let Some(path) = &args.junit {
        std::fs::write(path, report::junit(&results, seconds))
            .with_context(|| format!("cannot write '{}'", path.display()))?;
    }
    if bad > 0 {
        bail!("{bad} of {} jobs failed", results.len());
    }
    Ok(())
}

/// The cache directory of the batch's pipelines: the default one, unless a job names its own
/// or none (then the first job's choice).
fn all_cache_dir(jobs: &[Job]) -> Option<PathBuf> {
    let first = jobs.first().map(|j| j.args.as_slice()).unwrap_or_default();
    if first.iter().any(|a| a == "--no-cache") {
        return None;
    }
    match first.iter().position(|a| a == "--cache-dir") {
        Some(i) => first.get(i + 1).map(PathBuf::from),
        None => crate::app::setup::cache_dir_default(),
    }
}

/// Runs `jobs` on `workers` runners taking the next job in turn; results in job order.
fn run_jobs(device: &Arc<Device>, jobs: &[Job], workers: usize) -> Result<Vec<JobResult>> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<JobResult>>> = Mutex::new(vec![None; jobs.len()]);
    let work = |mut runner: Runner| loop {
        let i = next.fetch_add(1, Ordering::Relaxed);
        let Some(job) = jobs.get(i) else { break };
        let result = runner.run(job);
        results.lock().expect("no worker panics holding it")[i] = Some(result);
    };
    let mut last_use = std::collections::HashMap::new();
    for job in jobs {
        last_use.insert(job.scene.clone().unwrap_or_default(), job.index);
    }
    let last_use = Arc::new(last_use);
    let runners = (0..workers.min(jobs.len()).max(1))
        .map(|_| Runner::new(device, last_use.clone()))
        .collect::<Result<Vec<_>>>()?;
    std::thread::scope(|scope| {
        for runner in runners {
            scope.spawn(|| work(runner));
        }
    });
    Ok(results.into_inner().expect("no worker panicked").into_iter().flatten().collect())
}
