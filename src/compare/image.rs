//! Images as the comparison sees them: display-encoded RGBA in [0, 1] with straight alpha.
//! PNG, JPEG and WebP are read as stored (sRGB-encoded); OpenEXR holds linear premultiplied
//! values, which are divided by alpha, clamped to [0, 1] and sRGB-encoded, so that every metric
//! compares what a display would show.

use std::path::{Path, PathBuf};

/// Why an image could not be compared; its message names the file.
#[derive(Debug, thiserror::Error)]
#[error("'{}': {message}", path.display())]
pub struct ImageError {
    /// The file.
    pub path: PathBuf,
    /// What is wrong with it.
    pub message: String,
}

/// RGBA pixels, row 0 at the top, each channel in [0, 1], alpha straight (not premultiplied).
#[derive(Clone, Debug, PartialEq)]
pub struct RgbaImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Rows top to bottom.
    pub pixels: Vec<[f32; 4]>,
}

impl RgbaImage {
    /// Reads a PNG, JPEG, WebP or OpenEXR file.
    pub fn load(path: &Path) -> Result<Self, ImageError> {
        let error = |message: String| ImageError { path: path.to_path_buf(), message };
        let bytes = std::fs::read(path).map_err(|e| error(format!("cannot read it: {e}")))?;
        let image = if bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
            read_exr(path).map_err(|e| error(format!("cannot read it as OpenEXR: {e}")))?
        } else {
            let decoded = image::load_from_memory(&bytes)
                .map_err(|e| error(format!("not an image this can read (PNG, JPEG, WebP or OpenEXR): {e}")))?;
            let rgba = decoded.into_rgba8();
            let (width, height) = rgba.dimensions();
            let pixels = rgba.pixels().map(|p| p.0.map(|c| c as f32 / 255.0)).collect();
            Self { width, height, pixels }
        };
        if image.width == 0 || image.height == 0 {
            return Err(error("the image has zero size".into()));
        }
        Ok(image)
    }

    /// The pixel at (x, y).
    pub fn at(&self, x: u32, y: u32) -> [f32; 4] {
        self.pixels[(y * self.width + x) as usize]
    }

    /// 8-bit RGBA, rounded.
    pub fn to_rgba8(&self) -> Vec<u8> {
        self.pixels.iter().flat_map(|p| p.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)).collect()
    }
}

fn read_exr(path: &Path) -> Result<RgbaImage, exr::error::Error> {
    let image = exr::prelude::read_first_rgba_layer_from_file(
        path,
        |resolution, _| RgbaImage {
            width: resolution.width() as u32,
            height: resolution.height() as u32,
            pixels: vec![[0.0; 4]; resolution.width() * resolution.height()],
        },
        |image: &mut RgbaImage, position, (r, g, b, a): (f32, f32, f32, f32)| {
            let i = position.y() * image.width as usize + position.x();
            // OpenEXR colour is premultiplied by alpha.
            let straight = if a > 0.0 { 1.0 / a } else { 1.0 };
            let encode = |c: f32| srgb_encode(c * straight);
            image.pixels[i] = [encode(r), encode(g), encode(b), a.clamp(0.0, 1.0)];
        },
    )?;
    Ok(image.layer_data.channel_data.pixels)
}

/// The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1] first.
fn srgb_encode(linear: f32) -> f32 {
    let c = if linear.is_nan() { 0.0 } else { linear.clamp(0.0, 1.0) };
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}
