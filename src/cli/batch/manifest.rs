//! The batch manifest: JSON with optional `defaults` and a list of `jobs`. Each job names a
//! `scene` and an `output` and may set any `glint render` option by its long name (`"size":
//! "512x512"`, `"no-ssao": true`, `"light": ["dir:0,-1,0:3", …]`), over the defaults; with
//! `expected` (and optionally `metric`, `threshold`) the job becomes a test of its output.
//! Relative paths are taken from the current directory, as `glint render` takes them.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde_json::{Map, Value};

use glint::compare::Metric;

/// One job as the manifest states it.
#[derive(Clone, Debug)]
pub struct Job {
    /// Position in the manifest (0-based): the stable order shards are cut from.
    pub index: usize,
    /// The job's `name`, or its output's file name.
    pub name: String,
    pub scene: Option<PathBuf>,
    pub output: PathBuf,
    /// `glint render`'s arguments for it (scene, -o, then every option).
    pub args: Vec<String>,
    pub expected: Option<PathBuf>,
    pub metric: Metric,
    pub threshold: Option<f64>,
}

/// Keys that are not `render` options.
const JOB_KEYS: [&str; 6] = ["name", "scene", "output", "expected", "metric", "threshold"];

/// Reads and checks the manifest; one sentence naming the file (and the job) when it is wrong.
pub fn read(path: &Path) -> Result<Vec<Job>> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read '{}'", path.display()))?;
    let root: Value =
        serde_json::from_str(&text).map_err(|e| anyhow::anyhow!("'{}' is not valid JSON: {e}", path.display()))?;
    let empty = Map::new();
    let defaults = match root.get("defaults") {
        None => &empty,
        Some(Value::Object(map)) => map,
        Some(_) => bail!("'{}': \"defaults\" must be an object of render options", path.display()),
    };
    let Some(Value::Array(jobs)) = root.get("jobs") else {
        bail!("'{}' has no \"jobs\" array", path.display());
    };
    jobs.iter()
        .enumerate()
        .map(|(index, job)| {
            let Value::Object(job) = job else {
                bail!("'{}': job {index} is not an object", path.display());
            };
            parse_job(index, defaults, job).map_err(|e| anyhow::anyhow!("'{}': job {index}: {e}", path.display()))
        })
        .collect()
}

fn parse_job(index: usize, defaults: &Map<String, Value>, job: &Map<String, Value>) -> Result<Job> {
    let text = |key: &str| -> Result<Option<String>> {
        match job.get(key).or_else(|| defaults.get(key)) {
            None | Some(Value::Null) => Ok(None),
            Some(Value::String(s)) => Ok(Some(s.clone())),
            Some(_) => bail!("\"{key}\" must be a string"),
        }
    };
    let output = PathBuf::from(text("output")?.ok_or_else(|| anyhow::anyhow!("it has no \"output\""))?);
    let scene = text("scene")?.map(PathBuf::from);
    let metric = match text("metric")?.as_deref() {
        None | Some("flip") => Metric::Flip,
        Some("db") => Metric::Db,
        Some("psnr") => Metric::Psnr,
        Some("max") => Metric::Max,
        Some(other) => bail!("\"metric\" is '{other}', not flip, db, psnr or max"),
    };
    let threshold = match job.get("threshold").or_else(|| defaults.get("threshold")) {
        None | Some(Value::Null) => None,
        Some(v) => Some(v.as_f64().ok_or_else(|| anyhow::anyhow!("\"threshold\" must be a number"))?),
    };
    let mut args = Vec::new();
    args.extend(scene.iter().map(|s| s.display().to_string()));
    args.extend(["-o".to_string(), output.display().to_string()]);
    // The defaults first, then the job's own options (a later value overrides an earlier one).
    let mut options: Vec<(&String, &Value)> = defaults.iter().filter(|(k, _)| !job.contains_key(*k)).collect();
    options.extend(job.iter());
    for (key, value) in options {
        if JOB_KEYS.contains(&key.as_str()) {
            continue;
        }
        let flag = format!("--{key}");
        match value {
            Value::Bool(true) => args.push(flag),
            Value::Bool(false) | Value::Null => {}
            Value::String(s) => args.extend([flag, s.clone()]),
            Value::Number(n) => args.extend([flag, n.to_string()]),
            Value::Array(items) => {
                for item in items {
                    match item {
                        Value::String(s) => args.extend([flag.clone(), s.clone()]),
                        Value::Number(n) => args.extend([flag.clone(), n.to_string()]),
                        _ => bail!("\"{key}\" must list strings or numbers"),
                    }
                }
            }
            Value::Object(_) => bail!("\"{key}\" must be a string, number, boolean or list"),
        }
    }
    let name = match text("name")? {
        Some(name) if job.contains_key("name") => name,
        _ => output.file_name().map_or_else(|| output.display().to_string(), |n| n.to_string_lossy().into_owned()),
    };
    Ok(Job { index, name, scene, output, args, expected: text("expected")?.map(PathBuf::from), metric, threshold })
}

/// `I/N` (1-based): the jobs whose index is I − 1 modulo N.
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (i, n) = s.split_once('/').ok_or_else(|| format!("'{s}' is not I/N"))?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| format!("'{s}' is not I/N"))?,
        n.trim().parse().map_err(|_| format!("'{s}' is not I/N"))?,
    );
    if n == 0 || i == 0 || i > n {
        return Err(format!("'{s}': I must be 1 to N"));
    }
    Ok((i, n))
}
