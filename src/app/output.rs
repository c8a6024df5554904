//! Writing the rendered image: PNG (tone-mapped RGBA8) or EXR (linear RGBA f32). The file is
//! written to a temporary sibling and renamed into place, so a failed run never leaves a
//! truncated image or destroys an existing one.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputFormat {
    Png,
    Exr,
}

/// An output path checked before rendering, with its temporary sibling already created.
pub struct OutputFile {
    path: PathBuf,
    temp: PathBuf,
    pub format: OutputFormat,
}

impl OutputFile {
    pub fn create(path: &Path) -> Result<Self> {
        let format = match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("png") => OutputFormat::Png,
            Some("exr") => OutputFormat::Exr,
            _ => bail!("cannot write '{}': the output must end in .png or .exr", path.display()),
        };
        if path.is_dir() {
            bail!("cannot write '{}': it is a directory", path.display());
        }
        let file_name = path.file_name().expect("a path with an extension has a file name").to_string_lossy();
        let temp = path.with_file_name(format!(".{file_name}.glint-{}.tmp", std::process::id()));
        File::create(&temp).map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))?;
        Ok(Self { path: path.to_path_buf(), temp, format })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Straight-alpha RGBA8 rows, top to bottom.
    pub fn write_png(self, width: u32, height: u32, rgba: &[u8]) -> Result<()> {
        let file = File::create(&self.temp).with_context(|| format!("cannot write '{}'", self.path.display()))?;
        image::write_buffer_with_format(
            &mut BufWriter::new(file),
            rgba,
            width,
            height,
            image::ExtendedColorType::Rgba8,
            image::ImageFormat::Png,
        )
        .with_context(|| format!("cannot write '{}'", self.path.display()))?;
        self.commit()
    }

    /// Linear RGBA f32 rows, top to bottom (premultiplied alpha, as OpenEXR defines it).
    pub fn write_exr(self, width: u32, height: u32, rgba: &[[f32; 4]]) -> Result<()> {
        exr::prelude::write_rgba_file(&self.temp, width as usize, height as usize, |x, y| {
            let p = rgba[y * width as usize + x];
            (p[0], p[1], p[2], p[3])
        })
        .with_context(|| format!("cannot write '{}'", self.path.display()))?;
        self.commit()
    }

    fn commit(self) -> Result<()> {
        std::fs::rename(&self.temp, &self.path).with_context(|| format!("cannot write '{}'", self.path.display()))?;
        std::mem::forget(self);
        Ok(())
    }
}

impl Drop for OutputFile {
    /// Removes the temporary file when the run fails before committing.
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.temp);
    }
}
