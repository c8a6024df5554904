//! The `glint render` command line that reproduces the 3D view (what `P` saves). Floats are
//! printed with Rust's shortest round-trip formatting, so the command parses back to the same
//! f32 values and renders the same pixels.

use std::path::Path;

use glint::scene::light::LightKind;
use glint::scene::orbit::Orbit;
use glint::{BrdfVariant, DebugView, Light, Tonemap};

use super::ui::ViewState;
use crate::app::options::FrameOptions;

pub struct ViewDescription<'a> {
    pub scene: Option<&'a Path>,
    pub output: &'a Path,
    pub size: (u32, u32),
    pub options: &'a FrameOptions,
    /// `None` while the starting camera is untouched (its own options reproduce it).
    pub orbit: Option<&'a Orbit>,
    pub state: &'a ViewState,
}

pub fn render_command(view: &ViewDescription<'_>) -> String {
    let mut args: Vec<String> = vec!["glint".into(), "render".into()];
    if let Some(scene) = view.scene {
        args.push(quote(&scene.display().to_string()));
    }
    args.extend(["-o".into(), quote(&view.output.display().to_string())]);
    args.push(format!("--size {}x{}", view.size.0, view.size.1));
    let state = view.state;
    if let Some(variant) = state.variant {
        args.push(format!("--variant {variant}"));
    }
    let s = &state.settings;
    let env = if state.ibl_on { state.environment_name.as_str() } else { "none" };
    args.push(format!("--env {}", quote(env)));
    if let Some(dir) = &view.options.cache_dir {
        args.push(format!("--cache-dir {}", quote(&dir.display().to_string())));
    }
    push_if(&mut args, s.environment_intensity != 1.0, format!("--env-intensity {}", s.environment_intensity));
    push_if(&mut args, s.environment_rotation_deg != 0.0, format!("--env-rotation {}", s.environment_rotation_deg));
    push_if(&mut args, !s.multiscatter, "--no-multiscatter".into());
    if state.skybox_on && state.ibl_on {
        args.push(if state.skybox_blur > 0.0 {
            format!("--skybox-blur {}", state.skybox_blur)
        } else {
            "--skybox".into()
        });
    }
    match view.orbit {
        Some(o) => {
            args.push(format!("--orbit {},{},{}", o.theta_deg, o.phi_deg, o.radius));
            args.push(format!("--target {},{},{}", o.target.x, o.target.y, o.target.z));
            args.push(format!("--fov {}", o.fov_y.to_degrees()));
        }
        None => {
            let o = view.options;
            if let Some(camera) = o.camera {
                args.push(format!("--camera {camera}"));
            }
            if let Some((t, p, r)) = o.orbit {
                args.push(format!("--orbit {t},{p},{r}"));
            }
            if let Some(e) = o.eye {
                args.push(format!("--eye {},{},{}", e.x, e.y, e.z));
            }
            if let Some(t) = o.target {
                args.push(format!("--target {},{},{}", t.x, t.y, t.z));
            }
            push_if(&mut args, o.fov != 45.0, format!("--fov {}", o.fov));
        }
    }
    push_if(&mut args, s.exposure != 1.0, format!("--exposure {}", s.exposure));
    push_if(
        &mut args,
        s.tonemap != Tonemap::Neutral,
        format!("--tonemap {}", format!("{:?}", s.tonemap).to_lowercase()),
    );
    push_if(&mut args, s.brdf != BrdfVariant::Khronos, format!("--brdf {}", format!("{:?}", s.brdf).to_lowercase()));
    args.push(format!("--msaa {}", s.msaa));
    if s.debug_view != DebugView::None {
        args.push(format!("--debug-view {}", kebab(&format!("{:?}", s.debug_view))));
    }
    if let Some((index, time)) = state.animation.pose() {
        args.push(format!("--animation {index} --time {time}"));
    }
    push_if(&mut args, !state.scene_lights_on, "--no-lights".into());
    if state.scene_lights_on {
        for (i, _) in state.scene_light_shadows.iter().enumerate().filter(|(_, casts)| !**casts) {
            args.push(format!("--no-shadow-light {i}"));
        }
    }
    push_if(&mut args, !s.shadows, "--no-shadows".into());
    push_if(&mut args, !s.ssao, "--no-ssao".into());
    if let Some(radius) = s.ssao_radius {
        args.push(format!("--ssao-radius {radius}"));
    }
    match s.ssao_resolution {
        glint::SsaoResolution::Auto => {}
        glint::SsaoResolution::Full => args.push("--ssao-resolution full".into()),
        glint::SsaoResolution::Half => args.push("--ssao-resolution half".into()),
    }
    push_if(
        &mut args,
        s.shadow_size != glint::shader_interface::DEFAULT_SHADOW_SIZE,
        format!("--shadow-size {}", s.shadow_size),
    );
    if let Some(strength) = s.ground {
        args.push("--ground".into());
        push_if(&mut args, strength != 0.8, format!("--ground-strength {strength}"));
    }
    for (light, on) in &state.added_lights {
        if let (true, Some(arg)) = (*on, light_arg(light)) {
            args.push(arg);
        }
    }
    if let Some(background) = view.options.background {
        args.push(match background {
            crate::app::options::Background::Transparent => "--background transparent".into(),
            crate::app::options::Background::Color(c) => format!("--background {},{},{}", c.x, c.y, c.z),
        });
    }
    args.join(" ")
}

fn push_if(args: &mut Vec<String>, condition: bool, arg: String) {
    if condition {
        args.push(arg);
    }
}

/// `--light` covers white directional and point lights (what the viewer adds and edits).
fn light_arg(light: &Light) -> Option<String> {
    let v = match light.kind {
        LightKind::Directional => light.direction,
        LightKind::Point => light.position,
        LightKind::Spot { .. } => return None,
    };
    let kind = if light.kind == LightKind::Directional { "dir" } else { "point" };
    let shadow = if light.casts_shadows { "" } else { ":noshadow" };
    Some(format!("--light {kind}:{},{},{}:{}{shadow}", v.x, v.y, v.z, light.intensity))
}

fn kebab(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('-');
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}

/// Single-quotes an argument for a POSIX shell when it needs it.
fn quote(arg: &str) -> String {
    if !arg.is_empty() && arg.chars().all(|c| c.is_ascii_alphanumeric() || "-_./,:=+".contains(c)) {
        arg.to_string()
    } else {
        format!("'{}'", arg.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_quoting() {
        assert_eq!(kebab("BaseColor"), "base-color");
        assert_eq!(quote("a b.glb"), "'a b.glb'");
        assert_eq!(quote("x/y.glb"), "x/y.glb");
        assert_eq!(quote("it's"), r"'it'\''s'");
    }
}
