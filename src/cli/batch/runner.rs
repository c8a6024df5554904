//! One worker of a batch: a renderer on the batch's device that renders jobs one after the
//! other, loading each scene file once, uploading it once per material variant, baking (or
//! reading from the cache) each environment once, and keeping a target per size. A job draws
//! exactly what `glint render` with the same options draws.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{anyhow, bail, Result};
use clap::Parser;

use super::manifest::Job;
use crate::app::setup;
use crate::cli::render::{output_files, turned, write_output, RenderArgs};
use glint::compare::{compare_files, heatmap, Comparison};
use glint::gpu::Device;
use glint::{Environment, GpuScene, OffscreenTarget, Renderer, Scene};

/// A job's command line, parsed as `glint render` parses its own.
#[derive(Parser, Debug)]
#[command(name = "job", no_binary_name = true)]
struct JobLine {
    #[command(flatten)]
    render: RenderArgs,
}

/// What became of a job.
#[derive(Clone, Debug)]
pub struct JobResult {
    pub job: Job,
    /// `passed` / `failed` (against `expected`), `rendered` (nothing to compare) or `error`.
    pub status: &'static str,
    /// The error, or why the comparison failed.
    pub message: String,
    pub outputs: Vec<PathBuf>,
    pub render_ms: f64,
    pub compare_ms: f64,
    /// The comparison with `expected`, the figure judged and its threshold.
    pub comparison: Option<(Comparison, f64, f64)>,
    /// The heat map written for a failed comparison.
    pub diff: Option<PathBuf>,
}

/// A scene uploaded for one material variant, and the pose it was last given.
type Upload = (GpuScene, Option<(usize, f32)>);

pub struct Runner {
    renderer: Renderer,
    scenes: HashMap<PathBuf, Arc<(Scene, String)>>,
    /// Per (file, variant, posed): the upload, and the pose it was last given. An upload that
    /// was never posed is kept apart: `render` without --time draws the upload unposed, which
    /// is not the rig's rest pose for a skin.
    uploads: HashMap<(PathBuf, Option<usize>, bool), Upload>,
    environments: HashMap<(String, Option<PathBuf>), Option<Arc<Environment>>>,
    targets: HashMap<(u32, u32), OffscreenTarget>,
    /// Per scene file: the index of the last job that draws it (after which it is dropped).
    last_use: Arc<HashMap<PathBuf, usize>>,
}

impl Runner {
    pub fn new(device: &Arc<Device>, last_use: Arc<HashMap<PathBuf, usize>>) -> Result<Self> {
        Ok(Self {
            last_use,
            renderer: Renderer::new(device)?,
            scenes: HashMap::new(),
            uploads: HashMap::new(),
            environments: HashMap::new(),
            targets: HashMap::new(),
        })
    }

    /// Renders (and compares) one job; never fails: an error is the job's result.
    pub fn run(&mut self, job: &Job) -> JobResult {
        let started = Instant::now();
        let mut result = JobResult {
            job: job.clone(),
            status: "error",
            message: String::new(),
            outputs: Vec::new(),
            render_ms: 0.0,
            compare_ms: 0.0,
            comparison: None,
            diff: None,
        };
        let rendered = self.render(job, &mut result);
        self.forget_scenes_done_by(job.index);
        match rendered {
            Ok(()) => result.render_ms = started.elapsed().as_secs_f64() * 1e3,
            Err(e) => {
                result.message = crate::one_sentence(&e);
                return result;
            }
        }
        let Some(expected) = &job.expected else {
            result.status = "rendered";
            return result;
        };
        let started = Instant::now();
        match judge(job, expected, &mut result) {
            Ok(()) => {}
            Err(e) => {
                result.status = "error";
                result.message = crate::one_sentence(&e);
            }
        }
        result.compare_ms = started.elapsed().as_secs_f64() * 1e3;
        result
    }

    fn render(&mut self, job: &Job, result: &mut JobResult) -> Result<()> {
        let line = JobLine::try_parse_from(&job.args).map_err(|e| anyhow!(crate::clap_sentence(&e)))?;
        let args = line.render;
        let options = &args.frame;
        if job.expected.is_some() && args.orbit_steps.is_some() {
            bail!("\"expected\" compares one image, but \"orbit-steps\" writes several");
        }
        let outputs = output_files(&args.output, args.orbit_steps)?;
        result.outputs = outputs.iter().map(|o| o.path().to_path_buf()).collect();

        let environment = self.environment(options)?;
        self.renderer.set_environment(environment.clone());
        let scene = self.scene(job.scene.as_ref(), setup::cache_dir(options).as_deref())?;
        let (cpu, name) = &*scene;
        let (camera, lights, background) = setup::view_of(cpu, options, environment.is_some())?;
        let animation = setup::select_animation(cpu, options)?;
        let variant = setup::select_variant(cpu, options)?;
        let pose = animation.zip(options.time);
        let key = (job.scene.clone().unwrap_or_default(), variant, pose.is_some());
        if !self.uploads.contains_key(&key) {
            let mut variant_scene = cpu.clone();
            variant_scene.select_variant(variant);
            let upload = self.renderer.upload(&variant_scene)?;
            for warning in &upload.warnings {
                log::warn!("{name}: {warning}");
            }
            self.uploads.insert(key.clone(), (upload, None));
        }
        let (gpu, posed) = self.uploads.get_mut(&key).expect("uploaded above");
        if *posed != pose {
            // Only uploads for jobs with --time get here, as `render` poses its fresh upload.
            gpu.pose(pose);
            *posed = pose;
        }
        let settings = setup::settings_for(options, background, &self.renderer, (false, false));
        let size = options.size;
        if !self.targets.contains_key(&size) {
            self.targets.insert(size, OffscreenTarget::new(self.renderer.device(), size.0, size.1)?);
        }
        let target = &self.targets[&size];
        let steps = outputs.len() as u32;
        for (k, output) in outputs.into_iter().enumerate() {
            let camera = if args.orbit_steps.is_some() {
                turned(&camera, options, k as f32 * 360.0 / steps as f32)
            } else {
                camera
            };
            for _ in 0..args.frames {
                self.renderer.render(gpu, &camera, &lights, &settings, &target.target())?;
                self.renderer.finish()?;
            }
            write_output(output, target, &mut self.renderer)?;
        }
        Ok(())
    }

    /// Drops the scenes no job after `index` draws (jobs are taken in order), so that a long
    /// batch holds only the files still to come.
    fn forget_scenes_done_by(&mut self, index: usize) {
        let done = |path: &PathBuf| self.last_use.get(path).is_none_or(|&last| last <= index);
        self.scenes.retain(|path, _| !done(path));
        self.uploads.retain(|(path, _, _), _| !done(path));
    }

    /// The environment `--env` names, baked (or read from the cache) the first time.
    fn environment(&mut self, options: &crate::app::options::FrameOptions) -> Result<Option<Arc<Environment>>> {
        let cache = setup::cache_dir(options);
        let key = (options.env.clone(), cache.clone());
        if let Some(environment) = self.environments.get(&key) {
            return Ok(environment.clone());
        }
        let environment = match setup::load_environment(&options.env)? {
            Some(image) => {
                let device = self.renderer.device();
                Some(Arc::new(Environment::load_or_bake(device, &image, cache.as_deref())?.0))
            }
            None => None,
        };
        self.environments.insert(key, environment.clone());
        Ok(environment)
    }

    /// The scene file (or the demo), loaded the first time (its images read from the image cache
    /// in `cache_dir` where it holds them).
    fn scene(&mut self, path: Option<&PathBuf>, cache_dir: Option<&std::path::Path>) -> Result<Arc<(Scene, String)>> {
        let key = path.cloned().unwrap_or_default();
        if let Some(scene) = self.scenes.get(&key) {
            return Ok(scene.clone());
        }
        let (scene, name, _) = setup::load_scene(path.map(|p| p.as_path()), cache_dir)?;
        let scene = Arc::new((scene, name));
        self.scenes.insert(key, scene.clone());
        Ok(scene)
    }
}

/// Compares the job's output with `expected`; a failure writes a heat map beside the output.
fn judge(job: &Job, expected: &std::path::Path, result: &mut JobResult) -> Result<()> {
    let comparison = compare_files(expected, &job.output)?;
    let threshold = job.threshold.unwrap_or(job.metric.default_threshold());
    let value = job.metric.value(&comparison);
    if job.metric.passes(value, threshold) {
        result.status = "passed";
    } else {
        result.status = "failed";
        result.message = format!("{} {value:.5} is over the threshold {threshold}", job.metric.name());
        let stem = job.output.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let diff = job.output.with_file_name(format!("{stem}-diff.png"));
        let rgb = heatmap(job.metric.map(&comparison));
        image::save_buffer(&diff, &rgb, comparison.width, comparison.height, image::ExtendedColorType::Rgb8)
            .map_err(|e| anyhow!("cannot write '{}': {e}", diff.display()))?;
        result.diff = Some(diff);
    }
    result.comparison = Some((comparison, value, threshold));
    Ok(())
}
