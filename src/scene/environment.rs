//! Equirectangular environment images on the CPU: Radiance `.hdr` (via
//! `image`) and OpenEXR (via `exr`: scanline or tiled, any compression the crate reads, largest
//! mip level, RGB or RGBA), plus the direction ↔ texel convention of DESIGN.md, shared with
//! three.js / model-viewer: u = 0.5 + atan2(d.z, d.x) / 2π, v = 0.5 + asin(d.y) / π, v = 1 on
//! the top row (+Y).

use std::path::{Path, PathBuf};

use glam::{Vec2, Vec3};

/// An environment image that could not be loaded; displays as `'path': message`.
#[derive(Debug, thiserror::Error)]
#[error("'{}': {message}", path.display())]
pub struct EnvironmentError {
    /// The file that failed to load.
    pub path: PathBuf,
    /// What went wrong, one sentence.
    pub message: String,
}

/// Linear RGB radiance, rows top (+Y) to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvironmentImage {
    /// Width in texels, spanning 360° of longitude.
    pub width: u32,
    /// Height in texels, spanning 180° of latitude.
    pub height: u32,
    /// `width × height` texels, row-major, top row (+Y) first.
    pub pixels: Vec<[f32; 3]>,
}

/// (u, v) in [0, 1]² for a unit direction; v = 1 is the top row.
pub fn direction_to_uv(d: Vec3) -> Vec2 {
    let d = d.normalize();
    Vec2::new(0.5 + d.z.atan2(d.x) / std::f32::consts::TAU, 0.5 + d.y.clamp(-1.0, 1.0).asin() / std::f32::consts::PI)
}

/// The unit direction of (u, v), inverse of `direction_to_uv`.
pub fn uv_to_direction(uv: Vec2) -> Vec3 {
    let phi = (uv.x - 0.5) * std::f32::consts::TAU;
    let theta = (uv.y - 0.5) * std::f32::consts::PI;
    Vec3::new(theta.cos() * phi.cos(), theta.sin(), theta.cos() * phi.sin())
}

impl EnvironmentImage {
    /// Loads `.hdr` or `.exr` (chosen by extension).
    pub fn load(path: &Path) -> Result<Self, EnvironmentError> {
        let error = |message: String| EnvironmentError { path: path.to_path_buf(), message };
        let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        let image = match extension.as_deref() {
            Some("hdr") => {
                let decoded = image::open(path).map_err(|e| error(format!("cannot read it as Radiance HDR: {e}")))?;
                let rgb = decoded.into_rgb32f();
                let (width, height) = rgb.dimensions();
                Self { width, height, pixels: rgb.pixels().map(|p| p.0).collect() }
            }
            Some("exr") => {
                let image = exr::prelude::read_first_rgba_layer_from_file(
                    path,
                    |resolution, _| EnvironmentImage {
                        width: resolution.width() as u32,
                        height: resolution.height() as u32,
                        pixels: vec![[0.0; 3]; resolution.width() * resolution.height()],
                    },
                    |image: &mut EnvironmentImage, position, (r, g, b, _a): (f32, f32, f32, f32)| {
                        let i = position.y() * image.width as usize + position.x();
                        image.pixels[i] = [r, g, b];
                    },
                )
                .map_err(|e| error(format!("cannot read it as OpenEXR: {e}")))?;
                image.layer_data.channel_data.pixels
            }
            _ => return Err(error("an environment must be a .hdr or .exr file".into())),
        };
        if image.width == 0 || image.height == 0 {
            return Err(error("the image has zero size".into()));
        }
        if image.pixels.iter().flatten().any(|c| !c.is_finite()) {
            return Err(error("the image contains NaN or infinite radiance".into()));
        }
        Ok(image)
    }

    /// A constant environment (white-furnace tests).
    pub fn uniform(width: u32, height: u32, radiance: Vec3) -> Self {
        Self { width, height, pixels: vec![radiance.to_array(); (width * height) as usize] }
    }

    /// Builds an image by evaluating `radiance` at every texel centre's direction.
    pub fn from_fn(width: u32, height: u32, radiance: impl Fn(Vec3) -> Vec3) -> Self {
        let mut pixels = Vec::with_capacity((width * height) as usize);
        for y in 0..height {
            for x in 0..width {
                let uv = Vec2::new((x as f32 + 0.5) / width as f32, 1.0 - (y as f32 + 0.5) / height as f32);
                pixels.push(radiance(uv_to_direction(uv)).to_array());
            }
        }
        Self { width, height, pixels }
    }

    /// The built-in `studio`: a neutral grey gradient (0.6 overhead → 0.15 underfoot) with a
    /// large soft overhead box (radiance 6) and two side boxes (4 and 2.5), so metals and
    /// dielectrics both show shape without any file.
    pub fn studio(width: u32) -> Self {
        let soft_box = |d: Vec3, center: Vec3, half_size: f32, radiance: f32| {
            // Angular distance from the box centre, with a soft 25 % edge.
            let angle = d.dot(center.normalize()).clamp(-1.0, 1.0).acos();
            radiance * (1.0 - smoothstep(half_size * 0.75, half_size * 1.25, angle))
        };
        Self::from_fn(width, width / 2, |d| {
            let gradient = 0.15 + 0.45 * smoothstep(-1.0, 1.0, d.y);
            let boxes = soft_box(d, Vec3::new(0.0, 1.0, 0.2), 0.45, 6.0)
                + soft_box(d, Vec3::new(1.0, 0.35, 0.3), 0.3, 4.0)
                + soft_box(d, Vec3::new(-1.0, 0.25, 0.5), 0.3, 2.5);
            Vec3::splat(gradient + boxes)
        })
    }

    /// The built-in `sky`: a blue gradient from the zenith to a hazy horizon, a dim brown
    /// ground, and a sun disc (0.53° across) 35° above the horizon.
    pub fn sky(width: u32) -> Self {
        let sun = sun_direction();
        let cos_sun_radius = (0.265f32).to_radians().cos();
        Self::from_fn(width, width / 2, |d| {
            if d.dot(sun) >= cos_sun_radius {
                return Vec3::new(20000.0, 18000.0, 15000.0);
            }
            if d.y < 0.0 {
                return Vec3::new(0.12, 0.1, 0.08) * (1.0 + d.y * 0.5);
            }
            let horizon = Vec3::new(1.2, 1.3, 1.4);
            let zenith = Vec3::new(0.25, 0.45, 1.0);
            horizon.lerp(zenith, d.y.sqrt())
        })
    }
}

/// Direction towards the built-in sky's sun (35° elevation, azimuth 30° from +Z towards +X).
pub fn sun_direction() -> Vec3 {
    crate::scene::camera::orbit_direction(30.0, 55.0)
}

fn smoothstep(edge0: f32, edge1: f32, x: f32) -> f32 {
    let t = ((x - edge0) / (edge1 - edge0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

impl EnvironmentImage {
    /// Bilinear radiance in direction `d`: texel centres at half-integers, longitude wraps,
    /// latitude clamps (the sampler state the GPU bake uses).
    pub fn sample(&self, d: Vec3) -> [f32; 3] {
        let uv = direction_to_uv(d);
        let x = uv.x * self.width as f32 - 0.5;
        let y = (1.0 - uv.y) * self.height as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let column = |i: f32| (i as i64).rem_euclid(self.width as i64) as u32;
        let row = |j: f32| (j as i64).clamp(0, self.height as i64 - 1) as u32;
        let at = |i: f32, j: f32| Vec3::from(self.pixels[(row(j) * self.width + column(i)) as usize]);
        let top = at(x0, y0).lerp(at(x0 + 1.0, y0), fx);
        let bottom = at(x0, y0 + 1.0).lerp(at(x0 + 1.0, y0 + 1.0), fx);
        top.lerp(bottom, fy).to_array()
    }

    /// The texel containing direction `d` (nearest).
    pub fn texel(&self, d: Vec3) -> [f32; 3] {
        let uv = direction_to_uv(d);
        let x = ((uv.x * self.width as f32) as u32).min(self.width - 1);
        let y = (((1.0 - uv.y) * self.height as f32) as u32).min(self.height - 1);
        self.pixels[(y * self.width + x) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convention_matches_design() {
        // +Y is the top row, −Y the bottom; +X is u = 0.5, +Z is u = 0.75, −X the seam (u = 0/1).
        assert!((direction_to_uv(Vec3::Y).y - 1.0).abs() < 1e-6);
        assert!(direction_to_uv(Vec3::NEG_Y).y.abs() < 1e-6);
        assert!((direction_to_uv(Vec3::X) - Vec2::new(0.5, 0.5)).length() < 1e-6);
        assert!((direction_to_uv(Vec3::Z) - Vec2::new(0.75, 0.5)).length() < 1e-6);
        assert!((direction_to_uv(Vec3::NEG_Z) - Vec2::new(0.25, 0.5)).length() < 1e-6);
        for d in [Vec3::new(0.3, 0.5, -0.8), Vec3::new(-0.2, -0.9, 0.1), Vec3::new(0.7, 0.0, 0.7)] {
            let back = uv_to_direction(direction_to_uv(d));
            assert!((back - d.normalize()).length() < 1e-5, "{d:?} → {back:?}");
        }
    }

    #[test]
    fn built_in_environments_have_their_features() {
        let studio = EnvironmentImage::studio(256);
        assert_eq!((studio.width, studio.height), (256, 128));
        let lum = |c: [f32; 3]| c[0] + c[1] + c[2];
        assert!(lum(studio.texel(Vec3::new(0.0, 1.0, 0.2))) > 15.0, "overhead box");
        assert!(lum(studio.texel(Vec3::NEG_Y)) < 1.0, "dark floor");
        assert!(lum(studio.texel(Vec3::new(0.0, 0.3, -1.0))) < lum(studio.texel(Vec3::new(1.0, 0.35, 0.3))));
        let sky = EnvironmentImage::sky(1024);
        let brightest =
            (0..sky.pixels.len()).max_by(|&a, &b| lum(sky.pixels[a]).total_cmp(&lum(sky.pixels[b]))).unwrap();
        let (x, y) = (brightest as u32 % sky.width, brightest as u32 / sky.width);
        let d =
            uv_to_direction(Vec2::new((x as f32 + 0.5) / sky.width as f32, 1.0 - (y as f32 + 0.5) / sky.height as f32));
        assert!(d.dot(sun_direction()) > 0.999, "the sun sits at sun_direction(): {d:?}");
        assert!(lum(sky.texel(Vec3::Y)) < lum(sky.texel(Vec3::new(1.0, 0.05, 0.0))), "hazy horizon, deeper zenith");
    }

    #[test]
    fn texel_lookup_uses_top_row_for_up() {
        let mut image = EnvironmentImage::uniform(8, 4, Vec3::ZERO);
        image.pixels[0] = [1.0, 2.0, 3.0]; // top-left texel: up, u ≈ 0
        assert_eq!(image.texel(Vec3::new(-1.0, 50.0, -0.01)), [1.0, 2.0, 3.0]);
        assert_eq!(image.texel(Vec3::NEG_Y), [0.0; 3]);
    }
}
