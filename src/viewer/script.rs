//! Scripted runs: `--frames N [--screenshot PATH]`, `--drop FILE`, and the resize storm test
//! aid. Frames are counted once the window is settled: after the storm and while no load is in
//! progress, so the screenshot shows the final state.

use std::path::PathBuf;

use anyhow::Result;
use winit::dpi::PhysicalSize;

use super::view::View;
use super::ViewArgs;
use crate::app::output::OutputFile;
use crate::app::stats::{current_rss_mb, median, peak_rss_mb};

pub struct Script {
    frames: Option<u32>,
    counted: u32,
    screenshot: Option<OutputFile>,
    drops: Vec<PathBuf>,
    dropped: bool,
    storm: Option<Storm>,
    stats: bool,
    /// Resident memory after the first frame, and the highest during the storm's first tenth
    /// (the comparison's baseline). Recreating swapchains brings in a one-time working set of the
    /// driver and WSI (~31 MiB on lavapipe under Xvfb, with or without the validation layer) that
    /// then oscillates within ±12 MiB however long the storm runs (10 to 600 resizes measured);
    /// the baseline excludes that warm-up so the comparison catches what grows per resize.
    rss_first_frame_mb: Option<f64>,
    rss_before_mb: Option<f64>,
}

struct Storm {
    total: u32,
    done: u32,
    restore: PhysicalSize<u32>,
    rng: u64,
}

impl Storm {
    /// Step i's size: every fifth is 0×0 (minimised), the next 1×1, the rest pseudo-random up
    /// to 640×480 (xorshift64, fixed seed: the same storm every run).
    fn size(&mut self) -> PhysicalSize<u32> {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        match self.done % 5 {
            0 => PhysicalSize::new(0, 0),
            1 => PhysicalSize::new(1, 1),
            _ => PhysicalSize::new(2 + (self.rng % 639) as u32, 2 + ((self.rng >> 20) % 479) as u32),
        }
    }
}

/// Resident memory after returning freed heap pages to the OS: what is live, not what glibc
/// happens to keep cached (the storm's before/after comparison uses both ends this way).
fn live_rss_mb() -> f64 {
    crate::release_freed_memory();
    if std::env::var_os("GLINT_DEBUG_RSS").is_some() {
        let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
        for l in status.lines().filter(|l| l.starts_with("Rss") || l.starts_with("Threads")) {
            eprintln!("{l}");
        }
    }
    current_rss_mb()
}

impl Script {
    pub fn new(args: &ViewArgs, screenshot: Option<OutputFile>) -> Self {
        let frames = args.frames.or(screenshot.as_ref().map(|_| 1));
        let storm = args.resize_storm.map(|total| Storm {
            total,
            done: 0,
            restore: PhysicalSize::new(args.frame.size.0, args.frame.size.1),
            rng: 0x9E37_79B9_7F4A_7C15,
        });
        Self {
            frames,
            counted: 0,
            screenshot,
            drops: args.drops.clone(),
            dropped: false,
            storm,
            stats: args.frame.stats,
            rss_first_frame_mb: None,
            rss_before_mb: None,
        }
    }

    /// Whether the window must keep drawing without input.
    pub fn is_running(&self) -> bool {
        self.frames.is_some() || self.storm.as_ref().is_some_and(|s| s.done < s.total)
    }

    pub fn before_frame(&mut self, view: &mut View) -> Result<()> {
        let Some(storm) = self.storm.as_mut().filter(|s| s.done < s.total) else { return Ok(()) };
        if view.frames_presented == 0 {
            return Ok(()); // the first frame is drawn at the starting size
        }
        if self.rss_first_frame_mb.is_none() {
            self.rss_first_frame_mb = Some(live_rss_mb());
        }
        if storm.done <= (storm.total / 10).max(2) {
            // The warm-up's high-water mark (the working set oscillates; see rss_first_frame_mb).
            self.rss_before_mb = Some(self.rss_before_mb.unwrap_or(0.0).max(live_rss_mb()));
        }
        let size = storm.size();
        storm.done += 1;
        let size = if storm.done == storm.total { storm.restore } else { size };
        if size.width > 0 && size.height > 0 {
            let _ = view.window.request_inner_size(size);
        }
        // Applied at once, as a Resized event would; the window's own event follows later and
        // recreates again if the server settled on another size.
        view.resized(size);
        Ok(())
    }

    /// After each draw; true when the scripted run is over.
    pub fn after_frame(&mut self, view: &mut View, presented: bool) -> Result<bool> {
        if !self.dropped && presented {
            self.dropped = true;
            for path in &self.drops {
                view.open(path);
            }
        }
        let Some(frames) = self.frames else { return Ok(false) };
        if self.storm.as_ref().is_some_and(|s| s.done < s.total) || view.is_loading() {
            return Ok(false);
        }
        if presented {
            self.counted += 1;
        }
        if self.counted < frames {
            return Ok(false);
        }
        if let Some(output) = self.screenshot.take() {
            let path = output.path().to_path_buf();
            view.write_screenshot(output)?;
            println!("{}", view.command_line(&path));
        }
        if let Some(status) = view.state.status.as_ref().filter(|s| s.error) {
            eprintln!("glint view: {}", status.text);
        }
        if self.stats {
            let json = format!(
                "{{\"first_frame_ms\":{:.3},\"frame_ms\":{:.3},\"frame_wall_ms\":{:.3},\"frames\":{},\"recreations\":{},\"resizes\":{},\"rss_first_frame_mb\":{:.1},\"rss_before_mb\":{:.1},\"rss_after_mb\":{:.1},\"peak_rss_mb\":{:.1}}}",
                view.first_frame_ms,
                median(&view.frame_gpu_ms),
                median(&view.frame_wall_ms),
                view.frames_presented,
                view.recreations,
                self.storm.as_ref().map_or(0, |s| s.done),
                self.rss_first_frame_mb.unwrap_or(0.0),
                self.rss_before_mb.unwrap_or(0.0),
                live_rss_mb(),
                peak_rss_mb()
            );
            println!("{json}");
        }
        Ok(true)
    }
}
