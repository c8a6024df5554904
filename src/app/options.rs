//! Options shared by `render`, `view` and `bench` (DESIGN.md's table), with parsers that
//! reject bad values in one sentence.

use std::path::PathBuf;

use clap::Args;
use glam::Vec3;

pub use super::option_values::{BrdfArg, DebugViewArg, SsaoResolutionArg, TonemapArg};
use glint::scene::Light;

/// `--background`: transparent, or linear R,G,B radiance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Background {
    Transparent,
    Color(Vec3),
}

#[derive(Args, Clone, Debug)]
pub struct FrameOptions {
    /// Output size in pixels
    #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = parse_size)]
    pub size: (u32, u32),

    /// Image-based lighting: an equirect .hdr/.exr panorama, the built-in `studio` or `sky`, or
    /// `none` (punctual lights only; a scene without lights then gets a default key + fill)
    #[arg(long, value_name = "PATH|studio|sky|none", default_value = "studio")]
    pub env: String,

    /// Scale of the image-based lighting
    #[arg(long, allow_hyphen_values = true, value_name = "F", default_value_t = 1.0, value_parser = parse_non_negative)]
    pub env_intensity: f32,

    /// Turn off multiple-scattering energy compensation of the IBL specular term
    #[arg(long)]
    pub no_multiscatter: bool,

    /// Directory of the caches: IBL bakes, pipelines, decoded images [default:
    /// $XDG_CACHE_HOME/glint, else ~/.cache/glint]
    #[arg(long, value_name = "DIR")]
    pub cache_dir: Option<PathBuf>,

    /// Always bake the environment and decode the images; neither read nor write the caches
    #[arg(long, conflicts_with = "cache_dir")]
    pub no_cache: bool,

    /// Rotate the environment about +Y, degrees (positive turns +Z towards +X, like --orbit's θ)
    #[arg(long, allow_hyphen_values = true, value_name = "DEG", default_value_t = 0.0, value_parser = parse_any_f32)]
    pub env_rotation: f32,

    /// Draw the environment as the background (needs --env) [default: off in render]
    #[arg(long, conflicts_with = "no_skybox")]
    pub skybox: bool,

    /// Use --background instead of the environment as the background
    #[arg(long)]
    pub no_skybox: bool,

    /// Blur the skybox to this roughness (0..1; implies --skybox)
    #[arg(long, allow_hyphen_values = true, value_name = "ROUGHNESS", value_parser = parse_unit)]
    pub skybox_blur: Option<f32>,

    /// Use the scene's glTF camera N (0-based) [default: camera 0 if the scene has one]
    #[arg(long, value_name = "N", conflicts_with_all = ["orbit", "eye"])]
    pub camera: Option<usize>,

    /// Orbit camera around the target: azimuth θ from +Z towards +X and polar angle φ from +Y
    /// in degrees, distance in metres
    #[arg(long, allow_hyphen_values = true, value_name = "THETA,PHI,RADIUS", value_parser = parse_orbit, conflicts_with = "eye")]
    pub orbit: Option<(f32, f32, f32)>,

    /// Camera position in world space (metres)
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z", value_parser = parse_vec3)]
    pub eye: Option<Vec3>,

    /// Look-at point [default: centre of the scene's bounding box]
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z", value_parser = parse_vec3)]
    pub target: Option<Vec3>,

    /// Vertical field of view in degrees
    #[arg(long, allow_hyphen_values = true, value_name = "DEG", default_value_t = 45.0, value_parser = parse_fov)]
    pub fov: f32,

    /// Linear exposure multiplier applied before tone mapping
    #[arg(long, allow_hyphen_values = true, value_name = "F", default_value_t = 1.0, value_parser = parse_positive)]
    pub exposure: f32,

    /// Tone mapper
    #[arg(long, value_enum, default_value_t = TonemapArg::Neutral)]
    pub tonemap: TonemapArg,

    /// BRDF variant
    #[arg(long, value_enum, default_value_t = BrdfArg::Khronos)]
    pub brdf: BrdfArg,

    /// Samples per pixel; a count the device lacks falls back to the nearest supported one
    /// with a warning
    #[arg(long, value_name = "1|2|4|8", default_value_t = 4, value_parser = parse_msaa)]
    pub msaa: u32,

    /// Ignore the scene's own punctual lights
    #[arg(long)]
    pub no_lights: bool,

    /// Draw every object, also those outside the view (frustum culling is on by default)
    #[arg(long)]
    pub no_culling: bool,

    /// One draw call per object (runs of objects sharing mesh and material are otherwise drawn
    /// instanced)
    #[arg(long)]
    pub no_instancing: bool,

    /// Lights cast no shadows (every punctual light casts them by default)
    #[arg(long)]
    pub no_shadows: bool,

    /// A soft contact shadow on a ground plane under the scene (transparent elsewhere); on by
    /// default in `glint view`
    #[arg(long)]
    pub ground: bool,

    /// No ground contact shadow (also in `glint view`)
    #[arg(long, conflicts_with = "ground")]
    pub no_ground: bool,

    /// Darkness of the ground's contact shadow, 0–1
    #[arg(long, value_name = "F", default_value_t = 0.8, value_parser = parse_unit)]
    pub ground_strength: f32,

    /// No screen-space ambient occlusion of the environment light (the occlusion texture stays)
    #[arg(long)]
    pub no_ssao: bool,

    /// Distance within which geometry occludes, scene units [default: scene radius / 10]
    #[arg(long, value_name = "R", value_parser = parse_positive)]
    pub ssao_radius: Option<f32>,

    /// Resolution the ambient occlusion is computed at: `auto` is half from 1280×720 pixels
    /// up, full below (the visibility is per pixel either way)
    #[arg(long, value_enum, default_value_t = SsaoResolutionArg::Auto)]
    pub ssao_resolution: SsaoResolutionArg,

    /// Edge of each shadow map in texels (64–8192)
    #[arg(long, value_name = "N", default_value_t = glint::shader_interface::DEFAULT_SHADOW_SIZE,
          value_parser = clap::value_parser!(u32).range(64..=8192))]
    pub shadow_size: u32,

    /// The scene's own punctual light number N (from 0, in the order `glint info` lists them)
    /// casts no shadow (repeatable)
    #[arg(long, value_name = "N")]
    pub no_shadow_light: Vec<usize>,

    /// Add a light (repeatable): `dir:X,Y,Z:LUX` is a white directional light travelling along
    /// X,Y,Z; `point:X,Y,Z:CANDELA` a white point light at X,Y,Z; a final `:noshadow` makes it
    /// cast none
    #[arg(long, allow_hyphen_values = true, value_name = "dir:X,Y,Z:LUX", value_parser = parse_light)]
    pub light: Vec<Light>,

    /// Background when no skybox is drawn: `transparent` (PNG alpha = coverage) or linear
    /// R,G,B radiance [default: transparent; the demo scene uses a neutral grey]
    #[arg(long, allow_hyphen_values = true, value_name = "transparent|R,G,B", value_parser = parse_background)]
    pub background: Option<Background>,

    /// Show one shading term instead of the final image
    #[arg(long, value_enum, default_value_t = DebugViewArg::None)]
    pub debug_view: DebugViewArg,

    /// Pose the scene's animation at this time, seconds (clamped to its keys)
    #[arg(long, allow_hyphen_values = true, value_name = "SECONDS", value_parser = parse_non_negative)]
    pub time: Option<f32>,

    /// Which animation --time poses (or the viewer plays): index or name [default: 0]
    #[arg(long, value_name = "N|NAME")]
    pub animation: Option<String>,

    /// KHR_materials_variants: draw the materials of this variant (index or name)
    #[arg(long, value_name = "N|NAME")]
    pub variant: Option<String>,

    /// Print one JSON line of timings to stdout
    #[arg(long)]
    pub stats: bool,
}

/// A scene file argument (`.gltf`/`.glb`); absent means the built-in demo.
#[derive(Args, Clone, Debug)]
pub struct SceneArg {
    /// A .gltf or .glb file [default: the built-in demo scene, a metalness × roughness sphere
    /// grid under three punctual lights]
    #[arg(value_name = "SCENE")]
    pub scene: Option<PathBuf>,
}

fn parse_f32(s: &str, what: &str) -> Result<f32, String> {
    let v: f32 = s.trim().parse().map_err(|_| format!("{what} must be a number, got '{s}'"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what} must be finite, got '{s}'"))
    }
}

fn parse_list<const N: usize>(s: &str, what: &str) -> Result<[f32; N], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != N {
        return Err(format!("expected {N} comma-separated numbers for {what}, got '{s}'"));
    }
    let mut out = [0.0; N];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = parse_f32(p, what)?;
    }
    Ok(out)
}

pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) =
        s.split_once(['x', 'X']).ok_or_else(|| format!("expected WIDTHxHEIGHT such as 1280x720, got '{s}'"))?;
    let parse =
        |v: &str| v.trim().parse::<u32>().map_err(|_| format!("expected WIDTHxHEIGHT such as 1280x720, got '{s}'"));
    let (w, h) = (parse(w)?, parse(h)?);
    if w == 0 || h == 0 {
        return Err(format!("width and height must be at least 1 pixel, got '{s}'"));
    }
    const MAX: u32 = 16384;
    if w > MAX || h > MAX {
        return Err(format!("width and height must be at most {MAX} pixels, got '{s}'"));
    }
    Ok((w, h))
}

fn parse_vec3(s: &str) -> Result<Vec3, String> {
    parse_list::<3>(s, "X,Y,Z").map(Vec3::from_array)
}

fn parse_orbit(s: &str) -> Result<(f32, f32, f32), String> {
    let [theta, phi, radius] = parse_list::<3>(s, "THETA,PHI,RADIUS")?;
    if radius <= 0.0 {
        return Err(format!("the orbit radius must be positive, got '{s}'"));
    }
    Ok((theta, phi, radius))
}

fn parse_fov(s: &str) -> Result<f32, String> {
    let v = parse_f32(s, "the field of view")?;
    if v > 0.0 && v < 180.0 {
        Ok(v)
    } else {
        Err(format!("the field of view must be between 0 and 180 degrees, got '{s}'"))
    }
}

fn parse_positive(s: &str) -> Result<f32, String> {
    let v = parse_f32(s, "the value")?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("the value must be positive, got '{s}'"))
    }
}

fn parse_any_f32(s: &str) -> Result<f32, String> {
    parse_f32(s, "the value")
}

fn parse_unit(s: &str) -> Result<f32, String> {
    let v = parse_f32(s, "the value")?;
    if (0.0..=1.0).contains(&v) {
        Ok(v)
    } else {
        Err(format!("the value must be between 0 and 1, got '{s}'"))
    }
}

fn parse_non_negative(s: &str) -> Result<f32, String> {
    let v = parse_f32(s, "the value")?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("the value must not be negative, got '{s}'"))
    }
}

fn parse_msaa(s: &str) -> Result<u32, String> {
    match s.trim() {
        "1" => Ok(1),
        "2" => Ok(2),
        "4" => Ok(4),
        "8" => Ok(8),
        _ => Err(format!("samples per pixel must be 1, 2, 4 or 8, got '{s}'")),
    }
}

fn parse_light(s: &str) -> Result<Light, String> {
    let usage = || format!("expected dir:X,Y,Z:LUX or point:X,Y,Z:CANDELA (then :noshadow to cast none), got '{s}'");
    let mut parts: Vec<&str> = s.split(':').collect();
    let casts_shadows = parts.last() != Some(&"noshadow");
    if !casts_shadows {
        parts.pop();
    }
    let [kind, vector, intensity] = parts[..] else {
        return Err(usage());
    };
    let v = parse_vec3(vector).map_err(|_| usage())?;
    let intensity = parse_f32(intensity, "the light intensity").map_err(|_| usage())?;
    if intensity < 0.0 {
        return Err(format!("light intensity must not be negative, got '{s}'"));
    }
    match kind {
        "dir" | "directional" => {
            if v.length_squared() == 0.0 {
                return Err(format!("a directional light needs a non-zero direction, got '{s}'"));
            }
            Ok(Light { casts_shadows, ..Light::directional(v, Vec3::ONE, intensity) })
        }
        "point" => Ok(Light { casts_shadows, ..Light::point(v, Vec3::ONE, intensity, None) }),
        _ => Err(usage()),
    }
}

fn parse_background(s: &str) -> Result<Background, String> {
    if s.eq_ignore_ascii_case("transparent") {
        return Ok(Background::Transparent);
    }
    let [r, g, b] = parse_list::<3>(s, "R,G,B").map_err(|_| format!("expected 'transparent' or R,G,B, got '{s}'"))?;
    if r < 0.0 || g < 0.0 || b < 0.0 {
        return Err(format!("background radiance must not be negative, got '{s}'"));
    }
    Ok(Background::Color(Vec3::new(r, g, b)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        assert_eq!(parse_size("256x128"), Ok((256, 128)));
        assert!(parse_size("0x0").unwrap_err().contains("at least 1"));
        assert!(parse_size("12").is_err());
        assert!(parse_size("99999x2").is_err());
    }

    #[test]
    fn lights() {
        let l = parse_light("dir:0,-1,0:3.14").unwrap();
        assert_eq!(l.direction, Vec3::NEG_Y);
        assert!(parse_light("dir:0,0,0:1").is_err());
        assert!(parse_light("spot:1,2").is_err());
        assert!(parse_light("point:1,2,3:-5").is_err());
    }

    #[test]
    fn backgrounds_and_msaa() {
        assert_eq!(parse_background("transparent"), Ok(Background::Transparent));
        assert_eq!(parse_background("0.1,0.2,0.3"), Ok(Background::Color(Vec3::new(0.1, 0.2, 0.3))));
        assert!(parse_background("red").is_err());
        assert!(parse_msaa("3").is_err());
        assert_eq!(parse_msaa("8"), Ok(8));
    }

    /// Parses `glint SUB ARGS…` and returns its frame options.
    fn frame_options(sub: &str, args: &[&str]) -> Result<FrameOptions, String> {
        use clap::Parser;
        let mut argv = vec!["glint", sub];
        argv.extend_from_slice(args);
        if sub == "render" {
            argv.extend_from_slice(&["-o", "out.png"]);
        }
        let cli = crate::Cli::try_parse_from(argv).map_err(|e| e.to_string())?;
        Ok(match cli.command {
            crate::Command::Render(a) => a.frame,
            crate::Command::Bench(a) => a.frame,
            crate::Command::View(a) => a.frame,
            other => panic!("not a rendering subcommand: {other:?}"),
        })
    }

    #[test]
    fn negative_numbers_are_values_in_every_subcommand() {
        for sub in ["render", "view", "bench"] {
            let parse = |args: &[&str]| frame_options(sub, args).unwrap_or_else(|e| panic!("{sub} {args:?}: {e}"));
            assert_eq!(parse(&["--eye", "-1.2,3,4"]).eye, Some(Vec3::new(-1.2, 3.0, 4.0)));
            assert_eq!(parse(&["--target", "-0.5,-1,-2"]).target, Some(Vec3::new(-0.5, -1.0, -2.0)));
            assert_eq!(parse(&["--orbit", "-30,-60,2"]).orbit, Some((-30.0, -60.0, 2.0)));
            assert_eq!(parse(&["--env-rotation", "-90"]).env_rotation, -90.0);
            let lights = parse(&["--light", "dir:-1,-2,-3:4", "--light", "point:-1,2,-3:10"]).light;
            assert_eq!(lights[0].direction, Vec3::new(-1.0, -2.0, -3.0).normalize());
            assert_eq!(lights[1].position, Vec3::new(-1.0, 2.0, -3.0));
            assert_eq!(parse(&["--exposure", "2.5"]).exposure, 2.5);
            assert_eq!(parse(&["--time", "0.3"]).time, Some(0.3));
            // The same values spelled with `=` parse identically.
            assert_eq!(parse(&["--eye=-1.2,3,4"]).eye, parse(&["--eye", "-1.2,3,4"]).eye);
            // Out-of-range negatives reach the option's own parser, which names the problem
            // (not clap's "unexpected argument").
            for (option, value, message) in [
                ("--exposure", "-1", "must be positive"),
                ("--background", "-0.1,0.2,0.3", "must not be negative"),
                ("--time", "-0.3", "must not be negative"),
                ("--env-intensity", "-2", "must not be negative"),
                ("--orbit", "-30,60,-2", "radius must be positive"),
            ] {
                let error = frame_options(sub, &[option, value]).expect_err(option);
                assert!(error.contains(message), "{sub} {option} {value}: {error}");
            }
        }
    }
}
