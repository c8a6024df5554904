//! Turns command-line options into what the renderer needs: the device, the scene, the camera,
//! the lights and the frame settings. Shared by `render` and `bench`.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Result;

use super::options::{Background, FrameOptions};
use glint::gpu::{Device, DeviceDesc};
use glint::scene::demo::demo_scene;
use glint::scene::environment::EnvironmentImage;
use glint::{Camera, FrameSettings, GpuScene, Light, Renderer, Scene};

pub struct Session {
    /// The animation --animation picked (0 by default when the scene has any).
    pub animation: Option<usize>,
    pub device: Arc<Device>,
    pub renderer: Renderer,
    pub scene: GpuScene,
    pub scene_name: String,
    /// `glint info`'s report of the scene (or a line about the demo).
    pub scene_info: String,
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub settings: FrameSettings,
    pub size: (u32, u32),
    pub load_ms: f64,
    pub bake_ms: f64,
    pub upload_ms: f64,
    /// Held for its drop: stores the pipelines this session compiled when it ends.
    pub _pipeline_cache: Option<super::pipeline_cache::PipelineCacheFile>,
}

/// What differs between the commands that start a session.
pub struct StartOptions<'a> {
    pub device: DeviceDesc,
    /// `view` draws the skybox unless --no-skybox; `render` only with --skybox.
    pub skybox_by_default: bool,
    /// The ground contact shadow without --ground (`glint view`).
    pub ground_by_default: bool,
    /// Sees the CPU scene before the upload consumes it (the viewer keeps its picking data).
    pub inspect: Option<&'a mut dyn FnMut(&Scene)>,
    /// A scene built in code instead of SCENE (benchmarks' stress scenes).
    pub scene: Option<(Scene, String)>,
}

/// Loads the scene (or builds the demo), creates the device and renderer and uploads.
pub fn start(scene_path: Option<&Path>, options: &FrameOptions) -> Result<Session> {
    let start = StartOptions {
        device: crate::app::device::desc_from_env(),
        skybox_by_default: false,
        ground_by_default: false,
        inspect: None,
        scene: None,
    };
    start_with(scene_path, options, start)
}

pub fn start_with(scene_path: Option<&Path>, options: &FrameOptions, start: StartOptions<'_>) -> Result<Session> {
    let load_start = Instant::now();
    let environment_image = load_environment(&options.env)?;
    // A file that cannot be read is reported before any Vulkan call (and whatever the Vulkan
    // loader prints), as it was when the scene loaded before the device came up.
    if let Some(path) = scene_path.filter(|path| std::fs::metadata(path).is_err()) {
        load_scene(Some(path), None)?;
    }
    // Set when the scene fails to load, so that no bake is started for a run that will only
    // report that (a malformed file fails before the device is up, so no bake starts; a
    // failure later in the load, such as a --camera the file lacks, waits for the bake).
    let scene_failed = std::sync::atomic::AtomicBool::new(false);
    // The scene and what its frame shows (everything that needs the CPU scene is decided
    // before the upload consumes it).
    let load = |generated: Option<(Scene, String)>| {
        let loaded = match generated {
            Some((scene, name)) => Ok((scene, name.clone(), format!("{name} (generated)\n"))),
            None => load_scene(scene_path, cache_dir(options).as_deref()),
        };
        let loaded = loaded.and_then(|loaded| {
            let view = view_of(&loaded.0, options, environment_image.is_some())?;
            Ok((loaded, view, ms_since(load_start)))
        });
        scene_failed.store(loaded.is_err(), std::sync::atomic::Ordering::Relaxed);
        crate::app::stats::log_rss("load");
        loaded
    };
    let (loaded, gpu) = if start.device.display.is_none() {
        // The device, the renderer and the IBL set come up on a second thread while this one
        // loads the scene: each leaves a core idle for part of its time (the device's creation is
        // serial, as are the scene's parsing and tangents).
        let (validation, preferred_name) = (start.device.validation, start.device.preferred_name.clone());
        std::thread::scope(|scope| {
            let gpu = scope.spawn(|| {
                let desc = DeviceDesc { validation, preferred_name, display: None };
                start_gpu(&desc, options, environment_image.as_ref(), &scene_failed)
            });
            let loaded = load(start.scene);
            (loaded, gpu.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)))
        })
    } else {
        // A window system's display handle is not for other threads: with a window the device
        // comes up on this thread and the scene loads on the second.
        std::thread::scope(|scope| {
            let loading = scope.spawn(|| load(start.scene));
            let gpu = start_gpu(&start.device, options, environment_image.as_ref(), &scene_failed);
            (loading.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)), gpu)
        })
    };
    let ((scene, scene_name, scene_info), (camera, lights, background), load_ms) = loaded?;
    let Gpu { device, renderer, bake_ms, pipeline_cache } = gpu?;
    let mut renderer = renderer;
    if let Some(inspect) = start.inspect {
        inspect(&scene);
    }
    let animation = select_animation(&scene, options)?;
    let mut scene = scene;
    scene.select_variant(select_variant(&scene, options)?);
    let settings = settings_for(options, background, &renderer, (start.skybox_by_default, start.ground_by_default));
    if settings.skybox.is_some() && environment_image.is_none() && !start.skybox_by_default {
        log::warn!("--skybox needs an environment (--env); using the background instead");
    }
    // The first frame's pipelines are compiled while a second thread uploads the scene (each
    // leaves a core idle for part of its time), before the frame's targets exist; then the
    // compiler's freed scratch memory (~27 MiB for DamagedHelmet on lavapipe) goes back to the
    // OS: glibc would keep it, and it would count in the peak of every later allocation.
    let (width, height) = options.size;
    let view = glint::FrameView { camera: &camera, lights: &lights, settings: &settings };
    let plan = renderer.plan_pipelines(&scene, &view, ash::vk::Extent2D { width, height })?;
    let uploader = renderer.uploader();
    let (uploaded, prepared) = std::thread::scope(|scope| {
        let upload = scope.spawn(move || {
            let upload_start = Instant::now();
            uploader.upload_consuming(scene).map(|gpu_scene| (gpu_scene, ms_since(upload_start)))
        });
        let prepared = renderer.prepare_planned(&plan);
        (upload.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)), prepared)
    });
    let (mut gpu_scene, upload_ms) = uploaded?;
    prepared?;
    if let (Some(index), Some(time)) = (animation, options.time) {
        gpu_scene.pose(Some((index, time)));
    }
    crate::app::stats::log_rss("upload");
    for warning in &gpu_scene.warnings {
        log::warn!("{scene_name}: {warning}");
    }
    crate::release_freed_memory();
    Ok(Session {
        animation,
        device,
        renderer,
        scene: gpu_scene,
        scene_name,
        scene_info,
        camera,
        lights,
        settings,
        size: options.size,
        load_ms,
        bake_ms,
        upload_ms,
        _pipeline_cache: pipeline_cache,
    })
}

/// What `start_gpu` brings up.
struct Gpu {
    device: Arc<Device>,
    renderer: Renderer,
    bake_ms: f64,
    pipeline_cache: Option<super::pipeline_cache::PipelineCacheFile>,
}

/// Creates the device and the renderer, and gives the renderer its IBL set (read from the bake
/// cache, or baked and stored there) unless the scene has failed to load by then.
fn start_gpu(
    desc: &DeviceDesc,
    options: &FrameOptions,
    environment: Option<&EnvironmentImage>,
    scene_failed: &std::sync::atomic::AtomicBool,
) -> Result<Gpu> {
    let device = Device::new(desc)?;
    crate::app::stats::log_rss("device");
    let pipeline_cache = super::pipeline_cache::PipelineCacheFile::open(&device, cache_dir(options).as_deref());
    let mut renderer = Renderer::new(&device)?;
    let bake_start = Instant::now();
    if let Some(image) = environment.filter(|_| !scene_failed.load(std::sync::atomic::Ordering::Relaxed)) {
        let (environment, cached) = glint::Environment::load_or_bake(&device, image, cache_dir(options).as_deref())?;
        log::info!("IBL set {}", if cached { "read from the cache" } else { "baked" });
        renderer.set_environment(Some(std::sync::Arc::new(environment)));
    }
    let bake_ms = ms_since(bake_start);
    crate::app::stats::log_rss("bake");
    Ok(Gpu { device, renderer, bake_ms, pipeline_cache })
}

/// What a scene's frame shows, from the options: the camera, the lights (the scene's unless
/// --no-lights, then every --light; the default key and fill when there are none and no
/// environment) and the background.
pub fn view_of(
    scene: &Scene,
    options: &FrameOptions,
    has_environment: bool,
) -> Result<(Camera, Vec<Light>, Option<glam::Vec3>)> {
    let camera = camera_for(scene, options)?;
    let mut lights = if options.no_lights { Vec::new() } else { scene.lights.clone() };
    for &i in &options.no_shadow_light {
        match lights.get_mut(i) {
            Some(light) => light.casts_shadows = false,
            None => {
                log::warn!("--no-shadow-light {i}: the scene has {} lights of its own; ignored", scene.lights.len())
            }
        }
    }
    lights.extend(options.light.iter().copied());
    if lights.is_empty() && !options.no_lights && !has_environment {
        log::info!("the scene has no lights; adding the default key and fill lights");
        lights = default_lights(&camera);
    }
    let background = match options.background {
        Some(Background::Transparent) => None,
        Some(Background::Color(c)) => Some(c),
        None => scene.background,
    };
    Ok((camera, lights, background))
}

/// The frame settings the options ask for (an unsupported --msaa falls back, with a warning);
/// `(skybox, ground)`: whether the command draws them without being asked (`glint view`).
pub fn settings_for(
    options: &FrameOptions,
    background: Option<glam::Vec3>,
    renderer: &Renderer,
    (skybox_by_default, ground_by_default): (bool, bool),
) -> FrameSettings {
    let msaa = renderer.supported_sample_count(options.msaa);
    if msaa != options.msaa {
        log::warn!("--msaa {} is not supported by '{}'; using {msaa}", options.msaa, renderer.device().info.name);
    }
    FrameSettings {
        brdf: options.brdf.into(),
        tonemap: options.tonemap.into(),
        exposure: options.exposure,
        background,
        msaa,
        environment_intensity: options.env_intensity,
        multiscatter: !options.no_multiscatter,
        environment_rotation_deg: options.env_rotation,
        debug_view: options.debug_view.into(),
        frustum_culling: !options.no_culling,
        instancing: !options.no_instancing,
        shadows: !options.no_shadows,
        shadow_size: options.shadow_size,
        ssao: !options.no_ssao,
        ssao_radius: options.ssao_radius,
        ssao_resolution: options.ssao_resolution.into(),
        ground: ((options.ground || ground_by_default) && !options.no_ground)
            .then_some(options.ground_strength.clamp(0.0, 1.0)),
        skybox: if options.no_skybox {
            None
        } else if options.skybox || options.skybox_blur.is_some() || skybox_by_default {
            Some(options.skybox_blur.unwrap_or(0.0))
        } else {
            None
        },
    }
}

/// `--animation N|NAME` (default 0), or `None` when the scene has no animations.
pub fn select_animation(scene: &Scene, options: &FrameOptions) -> Result<Option<usize>> {
    let names = || scene.animations.iter().map(|a| format!("'{}'", a.name)).collect::<Vec<_>>().join(", ");
    let Some(wanted) = &options.animation else {
        if options.time.is_some() && scene.animations.is_empty() {
            log::warn!("--time: the scene has no animations; showing its rest pose");
        }
        return Ok((!scene.animations.is_empty()).then_some(0));
    };
    let found = match wanted.parse::<usize>() {
        Ok(i) => (i < scene.animations.len()).then_some(i),
        Err(_) => scene.animations.iter().position(|a| &a.name == wanted),
    };
    match found {
        Some(i) => Ok(Some(i)),
        None if scene.animations.is_empty() => anyhow::bail!("--animation {wanted}: the scene has no animations"),
        None => anyhow::bail!("--animation {wanted}: the scene's animations are {}", names()),
    }
}

/// `--variant N|NAME`, checked against the scene's KHR_materials_variants.
pub fn select_variant(scene: &Scene, options: &FrameOptions) -> Result<Option<usize>> {
    let Some(wanted) = &options.variant else { return Ok(None) };
    let names = &scene.variants.names;
    match scene.variants.find(wanted) {
        Some(i) => Ok(Some(i)),
        None if names.is_empty() => anyhow::bail!("--variant {wanted}: the scene has no material variants"),
        None => anyhow::bail!(
            "--variant {wanted}: the scene's variants are {}",
            names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// The IBL cache directory the options ask for (`None` with --no-cache).
pub fn cache_dir(options: &FrameOptions) -> Option<std::path::PathBuf> {
    if options.no_cache {
        None
    } else {
        options.cache_dir.clone().or_else(default_cache_dir)
    }
}

/// The cache directory without --cache-dir.
pub fn cache_dir_default() -> Option<std::path::PathBuf> {
    default_cache_dir()
}

/// $XDG_CACHE_HOME/glint, else $HOME/.cache/glint.
fn default_cache_dir() -> Option<std::path::PathBuf> {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .filter(|v| !v.is_empty())
        .map(std::path::PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|home| std::path::PathBuf::from(home).join(".cache")))?;
    Some(base.join("glint"))
}

/// `--env`: `none`, a built-in panorama, or an .hdr/.exr file.
pub fn load_environment(env: &str) -> Result<Option<EnvironmentImage>> {
    Ok(match env.to_ascii_lowercase().as_str() {
        "none" => None,
        "studio" => Some(EnvironmentImage::studio(1024)),
        "sky" => Some(EnvironmentImage::sky(1024)),
        _ => Some(EnvironmentImage::load(Path::new(env))?),
    })
}

/// The scene, its name and its `glint info` report; its decoded images come from the image cache
/// in `cache_dir` where it holds them.
pub fn load_scene(path: Option<&Path>, cache_dir: Option<&Path>) -> Result<(Scene, String, String)> {
    let Some(path) = path else {
        let info = "the built-in demo: a 7×7 metalness × roughness sphere grid under three lights\n".into();
        return Ok((demo_scene(), "demo".into(), info));
    };
    let image_cache = cache_dir.map(glint::scene::image_cache::ImageCache::new);
    // The decoders yield where they compete for a core: with the IBL bake, which keeps ~1.4 of
    // two cores busy and which the first frame waits for longer than for the scene.
    let images = glint::scene::gltf::ImageOptions { cache: image_cache.as_ref(), low_priority: true };
    let import = glint::scene::gltf::load_with(path, images)?;
    for warning in &import.report.warnings {
        log::warn!("{}: {warning}", path.display());
    }
    let info = super::report::describe(path, &import);
    let name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    Ok((import.scene, name, info))
}

/// The camera from --camera, --eye/--orbit/--target/--fov, the scene's first camera, or the
/// auto-framing of the scene bounds — in that order of precedence.
pub fn camera_for(scene: &Scene, options: &FrameOptions) -> Result<Camera> {
    let bounds = scene.bounds();
    let center = if bounds.is_empty() { glam::Vec3::ZERO } else { bounds.center() };
    let target = options.target.unwrap_or(center);
    let fov = options.fov.to_radians();
    let aspect = options.size.0 as f32 / options.size.1 as f32;
    if let Some(index) = options.camera {
        return scene
            .cameras
            .get(index)
            .copied()
            .ok_or_else(|| anyhow::anyhow!("--camera {index}: the scene has {} camera(s)", scene.cameras.len()));
    }
    Ok(if let Some(eye) = options.eye {
        Camera::look_at(eye, target, fov)
    } else if let Some((theta, phi, radius)) = options.orbit {
        Camera::orbit(target, theta, phi, radius, fov)
    } else if let (Some(first), None) = (scene.cameras.first(), options.target) {
        *first
    } else if bounds.is_empty() {
        Camera::orbit(target, 0.0, 90.0, 3.0, fov)
    } else {
        let camera = framing_camera(&bounds, fov, aspect);
        if options.target.is_some() {
            Camera::look_at(camera.eye, target, fov)
        } else {
            camera
        }
    })
}

/// The automatic framing: a front view (θ = 0, φ = 90°), except for flat horizontal models,
/// which it would see edge-on: those are framed from 45° above.
pub fn framing_camera(bounds: &glint::scene::bounds::Aabb, fov: f32, aspect: f32) -> Camera {
    if bounds.is_empty() {
        return Camera::orbit(glam::Vec3::ZERO, 0.0, 90.0, 3.0, fov);
    }
    let size = bounds.size();
    let phi = if size.y < 0.05 * size.x.max(size.z) { 45.0 } else { 90.0 };
    Camera::framing(bounds, 0.0, phi, fov, aspect)
}

/// Without image-based lighting (`--env none`) a scene without lights would render black, so one
/// gets a neutral two-light rig tied to the camera: a key from the upper left and a dimmer fill
/// from the right, both white directional lights.
pub fn default_lights(camera: &Camera) -> Vec<Light> {
    let forward = (camera.target - camera.eye).normalize_or(glam::Vec3::NEG_Z);
    let right = forward.cross(camera.up).normalize_or(glam::Vec3::X);
    let up = right.cross(forward);
    vec![
        Light::directional(forward - 0.6 * right - 0.8 * up, glam::Vec3::ONE, 2.5),
        Light::directional(forward + 0.8 * right + 0.2 * up, glam::Vec3::ONE, 0.8),
    ]
}

pub fn ms_since(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}
