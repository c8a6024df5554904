//! Image comparison for regression tests: FLIP, the render-fidelity dB metric, PSNR and the
//! largest channel difference of two images of the same size (PNG, JPEG, WebP or OpenEXR), a
//! verdict against a threshold, and heat maps of where they differ.

mod image;
mod metrics;

pub use image::{ImageError, RgbaImage};
pub use metrics::{compare, heatmap, Comparison};

use std::path::Path;

/// Which figure a verdict is taken on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// Mean FLIP error; passes at or below the threshold.
    Flip,
    /// The render-fidelity dB metric; passes at or below the threshold.
    Db,
    /// PSNR in dB; passes at or above the threshold.
    Psnr,
    /// The largest channel difference in [0, 1]; passes at or below the threshold.
    Max,
}

impl Metric {
    /// The threshold used when none is given: the project's golden tests' mean FLIP (0.01),
    /// model-viewer's regression limit (−22 dB), 40 dB PSNR, and one 8-bit step.
    pub fn default_threshold(self) -> f64 {
        match self {
            Metric::Flip => 0.01,
            Metric::Db => -22.0,
            Metric::Psnr => 40.0,
            Metric::Max => 1.0 / 255.0,
        }
    }

    /// The figure of `comparison` this metric judges.
    pub fn value(self, comparison: &Comparison) -> f64 {
        match self {
            Metric::Flip => comparison.flip,
            Metric::Db => comparison.db,
            Metric::Psnr => comparison.psnr,
            Metric::Max => comparison.max,
        }
    }

    /// Whether `value` is within `threshold` (a NaN never is). The largest difference is
    /// judged with a margin of 1e-6: channels are stored as f32, whose 1/255 is above f64's.
    pub fn passes(self, value: f64, threshold: f64) -> bool {
        match self {
            Metric::Psnr => value >= threshold,
            Metric::Max => value <= threshold + 1e-6,
            _ => value <= threshold,
        }
    }

    /// Its name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Flip => "flip",
            Metric::Db => "db",
            Metric::Psnr => "psnr",
            Metric::Max => "max",
        }
    }

    /// The per-pixel error a heat map of this metric shows: FLIP's own for FLIP, the largest
    /// channel difference otherwise.
    pub fn map(self, comparison: &Comparison) -> &[f32] {
        match self {
            Metric::Flip => &comparison.flip_map,
            _ => &comparison.difference_map,
        }
    }
}

/// Why two files cannot be compared.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// A file is missing or not an image.
    #[error(transparent)]
    Image(#[from] ImageError),
    /// The images differ in size.
    #[error("'{}' is {}×{} but '{}' is {}×{}: only images of the same size can be compared", .expected.display(), .expected_size.0, .expected_size.1, .actual.display(), .actual_size.0, .actual_size.1)]
    SizeMismatch {
        /// The reference image.
        expected: std::path::PathBuf,
        /// Its width and height.
        expected_size: (u32, u32),
        /// The image judged.
        actual: std::path::PathBuf,
        /// Its width and height.
        actual_size: (u32, u32),
    },
}

/// Loads and compares two image files.
pub fn compare_files(expected: &Path, actual: &Path) -> Result<Comparison, CompareError> {
    let e = RgbaImage::load(expected)?;
    let a = RgbaImage::load(actual)?;
    if (e.width, e.height) != (a.width, a.height) {
        return Err(CompareError::SizeMismatch {
            expected: expected.to_path_buf(),
            expected_size: (e.width, e.height),
            actual: actual.to_path_buf(),
            actual_size: (a.width, a.height),
        });
    }
    Ok(compare(&e, &a))
}

/// A figure as JSON (`null` for ±∞ and NaN, which JSON cannot hold).
pub fn json_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".into()
    }
}
