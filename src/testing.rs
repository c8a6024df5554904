//! Golden-image assertions for tests of code that renders with Glint (feature `testing`).
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use glint::gpu::{Device, DeviceDesc};
//! use glint::{Camera, FrameSettings, FrameView, Renderer};
//!
//! let device = Device::new(&DeviceDesc::default())?;
//! let mut renderer = Renderer::new(&device)?;
//! let import = glint::scene::gltf::load("model.glb".as_ref())?;
//! let scene = renderer.upload(&import.scene)?;
//! let camera = Camera::framing(&scene.bounds(), 0.0, 90.0, 45f32.to_radians(), 1.0);
//! let settings = FrameSettings::default();
//! let view = FrameView { camera: &camera, lights: scene.lights(), settings: &settings };
//! // Panics with the figures and a heat map when the mean FLIP is over 0.01; with
//! // GLINT_BLESS=1 it writes the render as the golden instead.
//! glint::testing::assert_render_matches(&mut renderer, &scene, &view, (256, 256), "tests/goldens/model.png", 0.01);
//! # Ok(())
//! # }
//! ```

use std::path::{Path, PathBuf};

use crate::compare::{compare, heatmap, Comparison, RgbaImage};
use crate::render::{FrameView, GpuScene, OffscreenTarget, Renderer};

/// What a golden check found.
#[derive(Debug)]
pub enum Verdict {
    /// The render is within the threshold; its mean FLIP.
    Matches(f64),
    /// Over the threshold: the figures, and where the render and its heat map were written.
    Differs {
        /// Every figure of the comparison.
        comparison: Box<Comparison>,
        /// The render.
        actual: PathBuf,
        /// FLIP's error through its magma colour map.
        heatmap: PathBuf,
    },
    /// GLINT_BLESS=1: the render was written as the golden.
    Blessed,
}

/// Where renders and heat maps of failed checks go: `GLINT_TEST_ARTEFACTS`, else the system's
/// temporary directory.
fn artefact_dir() -> PathBuf {
    std::env::var_os("GLINT_TEST_ARTEFACTS")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("glint-testing"))
}

/// Renders `scene` as `view` says at `size`, and compares the tone-mapped image with the PNG
/// `golden` by mean FLIP against `threshold`; with GLINT_BLESS=1 the render becomes the golden.
pub fn render_matches(
    renderer: &mut Renderer,
    scene: &GpuScene,
    view: &FrameView<'_>,
    size: (u32, u32),
    golden: impl AsRef<Path>,
    threshold: f64,
) -> Result<Verdict, String> {
    let golden = golden.as_ref();
    let device = renderer.device().clone();
    let target = OffscreenTarget::new(&device, size.0, size.1).map_err(|e| e.to_string())?;
    renderer.render(scene, view.camera, view.lights, view.settings, &target.target()).map_err(|e| e.to_string())?;
    renderer.finish().map_err(|e| e.to_string())?;
    let rgba = target.read_back(&device).map_err(|e| e.to_string())?;
    image_matches(size, &rgba, golden, threshold)
}

/// Compares straight-alpha RGBA8 pixels (rows top to bottom) with the PNG `golden`; with
/// GLINT_BLESS=1 writes them as the golden.
pub fn image_matches(size: (u32, u32), rgba: &[u8], golden: &Path, threshold: f64) -> Result<Verdict, String> {
    if rgba.len() != 4 * size.0 as usize * size.1 as usize {
        return Err(format!("{} bytes are not {}×{} RGBA8 pixels", rgba.len(), size.0, size.1));
    }
    let name = golden.file_stem().map_or_else(|| "golden".into(), |s| s.to_string_lossy().into_owned());
    let save = |path: &Path, data: &[u8], kind: image::ExtendedColorType| {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("cannot create '{}': {e}", dir.display()))?;
        }
        image::save_buffer(path, data, size.0, size.1, kind)
            .map_err(|e| format!("cannot write '{}': {e}", path.display()))
    };
    if std::env::var("GLINT_BLESS").as_deref() == Ok("1") {
        save(golden, rgba, image::ExtendedColorType::Rgba8)?;
        return Ok(Verdict::Blessed);
    }
    let expected = RgbaImage::load(golden).map_err(|e| format!("{e} (GLINT_BLESS=1 writes it)"))?;
    if (expected.width, expected.height) != size {
        return Err(format!(
            "'{}' is {}×{}, the render {}×{}",
            golden.display(),
            expected.width,
            expected.height,
            size.0,
            size.1
        ));
    }
    let pixels = rgba.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]].map(|c| c as f32 / 255.0)).collect();
    let actual = RgbaImage { width: size.0, height: size.1, pixels };
    let comparison = compare(&expected, &actual);
    if comparison.flip <= threshold {
        return Ok(Verdict::Matches(comparison.flip));
    }
    let dir = artefact_dir();
    let (actual_path, heatmap_path) = (dir.join(format!("{name}-actual.png")), dir.join(format!("{name}-diff.png")));
    save(&actual_path, rgba, image::ExtendedColorType::Rgba8)?;
    save(&heatmap_path, &heatmap(&comparison.flip_map), image::ExtendedColorType::Rgb8)?;
    Ok(Verdict::Differs { comparison: Box::new(comparison), actual: actual_path, heatmap: heatmap_path })
}

/// `render_matches`, panicking with the figures and the paths of the render and its heat map
/// when the render is over the threshold (or cannot be made or compared).
pub fn assert_render_matches(
    renderer: &mut Renderer,
    scene: &GpuScene,
    view: &FrameView<'_>,
    size: (u32, u32),
    golden: impl AsRef<Path>,
    threshold: f64,
) {
    let golden = golden.as_ref();
    match render_matches(renderer, scene, view, size, golden, threshold) {
        Ok(Verdict::Matches(_) | Verdict::Blessed) => {}
        Ok(Verdict::Differs { comparison, actual, heatmap }) => panic!(
            "{}: mean FLIP {:.5} > {threshold} (db {:.2}, psnr {:.2}, max {:.4}); the render is {}, its heat map {}",
            golden.display(),
            comparison.flip,
            comparison.db,
            comparison.psnr,
            comparison.max,
            actual.display(),
            heatmap.display()
        ),
        Err(e) => panic!("{}: {e}", golden.display()),
    }
}
