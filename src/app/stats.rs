//! `--stats` timings: one JSON line on stdout.

use std::time::Instant;

/// Timings of one run, in milliseconds.
#[derive(Clone, Debug, Default)]
pub struct Stats {
    pub load_ms: f64,
    /// Image-based-lighting bake (0 without an environment).
    pub bake_ms: f64,
    pub upload_ms: f64,
    /// Process start until the first frame's GPU work completed.
    pub first_frame_ms: f64,
    /// Median GPU time per frame (timestamp queries), over all frames.
    pub frame_ms: f64,
    /// Median GPU time of each pass (`Renderer::finish_timings`) over the frames that ran it,
    /// and how many did, in the order they ran.
    pub gpu_passes_ms: Vec<(&'static str, f64, usize)>,
    /// Median CPU wall time per frame (record + submit + wait).
    pub frame_cpu_ms: f64,
    pub frames: usize,
    pub peak_rss_mb: f64,
    /// Median CPU time of posing the animation per frame (`bench --animate`), else 0.
    pub pose_ms: f64,
    /// Forward-pass draw calls of the last frame, the objects they drew, and the objects frustum
    /// culling left out.
    pub draw_calls: usize,
    pub objects: usize,
    pub culled: usize,
    /// Pixels the scene covers (`bench`): the frame drawn once more with no background.
    pub covered_pixels: Option<u64>,
    /// Pipeline creation up to the stats line, summed over the pipelines (part of
    /// `first_frame_ms`, the first frame's forward pipelines while the scene uploads; pipelines
    /// created side by side on several cores add up to more than the wall time they took).
    pub pipelines_ms: f64,
    /// `render`: reading the image back from the device, and encoding and writing the file.
    pub readback_ms: Option<f64>,
    pub write_ms: Option<f64>,
}

impl Stats {
    pub fn to_json(&self) -> String {
        let coverage = match self.covered_pixels {
            Some(px) if px > 0 => {
                format!(",\"covered_pixels\":{px},\"ms_per_mpx\":{:.3}", self.frame_ms / (px as f64 / 1e6))
            }
            Some(px) => format!(",\"covered_pixels\":{px}"),
            None => String::new(),
        };
        let mut extra = format!(",\"pipelines_ms\":{:.3}", self.pipelines_ms);
        if !self.gpu_passes_ms.is_empty() {
            let passes: Vec<_> =
                self.gpu_passes_ms.iter().map(|(label, ms, _)| format!("\"{label}\":{ms:.3}")).collect();
            extra += &format!(",\"gpu_passes_ms\":{{{}}}", passes.join(","));
        }
        if let (Some(readback), Some(write)) = (self.readback_ms, self.write_ms) {
            extra += &format!(",\"readback_ms\":{readback:.3},\"write_ms\":{write:.3}");
        }
        let json = format!(
            "{{\"load_ms\":{:.3},\"bake_ms\":{:.3},\"upload_ms\":{:.3},\"first_frame_ms\":{:.3},\"frame_ms\":{:.3},\"frame_cpu_ms\":{:.3},\"frames\":{},\"peak_rss_mb\":{:.1},\"pose_ms\":{:.4},\"draw_calls\":{},\"objects\":{},\"culled\":{}}}",
            self.load_ms, self.bake_ms, self.upload_ms, self.first_frame_ms, self.frame_ms, self.frame_cpu_ms, self.frames, self.peak_rss_mb, self.pose_ms, self.draw_calls, self.objects, self.culled
        );
        format!("{}{coverage}{extra}}}", &json[..json.len() - 1])
    }
}

pub fn median(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mid = sorted.len() / 2;
    if sorted.len().is_multiple_of(2) {
        (sorted[mid - 1] + sorted[mid]) / 2.0
    } else {
        sorted[mid]
    }
}

/// Peak resident set size (VmHWM) in MiB, 0 where /proc is unavailable.
pub fn peak_rss_mb() -> f64 {
    proc_status_mb("VmHWM:")
}

/// Current resident set size (VmRSS) in MiB, 0 where /proc is unavailable.
/// Logs (at debug level) the resident memory and the CPU time used so far (all threads) after a
/// start-up stage: where the peak comes from, and how busy the cores were.
pub fn log_rss(stage: &str) {
    let wall = PROCESS_START.get().map_or(0.0, |start| start.elapsed().as_secs_f64() * 1e3);
    log::debug!(
        "after {stage}: resident memory {:.1} MiB, CPU time {:.0} ms, wall time {wall:.0} ms",
        current_rss_mb(),
        cpu_time_ms()
    );
}

/// The instant `ProcessClock::start` captured, for the stage log's wall times.
static PROCESS_START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();

/// User and system time of the whole process, from /proc/self/stat (clock ticks of 10 ms).
fn cpu_time_ms() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the command name (which may hold spaces) start at the state, field 3.
    let fields: Vec<&str> = stat.rsplit_once(')').map_or(vec![], |(_, rest)| rest.split_whitespace().collect());
    let ticks = |i: usize| fields.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    (ticks(11) + ticks(12)) * 10.0
}

pub fn current_rss_mb() -> f64 {
    proc_status_mb("VmRSS:")
}

fn proc_status_mb(field: &str) -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            status
                .lines()
                .find_map(|l| l.strip_prefix(field))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        })
        .map_or(0.0, |kb| kb / 1024.0)
}

/// Process start, captured by main before anything else.
pub struct ProcessClock(pub Instant);

impl ProcessClock {
    /// Now, also kept for the stage log (`log_rss`).
    pub fn start() -> Self {
        let now = Instant::now();
        let _ = PROCESS_START.set(now);
        Self(now)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_even_and_odd() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        assert_eq!(median(&[]), 0.0);
    }
}
