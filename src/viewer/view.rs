//! One window's state: its device, swapchain, renderer, scene, camera and UI, and the frame
//! loop step — acquire, render (with the UI on top), present, recreate when told to.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result};
use ash::vk;
use glam::Vec2;
use raw_window_handle::{HasDisplayHandle, HasWindowHandle};
use winit::dpi::PhysicalSize;
use winit::event::WindowEvent;
use winit::event_loop::ActiveEventLoop;
use winit::window::{Window, WindowAttributes};

use super::command::{render_command, ViewDescription};
use super::controls::{Command, Controls};
use super::loader::{clips, Inspected, Loaded, LoadedScene, Loader, Request};
use super::overlay::Overlay;
use super::ui::{self, AnimationState, SceneSummary, UiAction, ViewState};
use super::ViewArgs;
use crate::app::options::FrameOptions;
use crate::app::output::{OutputFile, OutputFormat};
use crate::app::setup::{self, framing_camera, StartOptions};
use glint::gpu::swapchain::{Surface, Swapchain};
use glint::gpu::{Device, DeviceDesc};
use glint::{FrameHooks, OffscreenTarget, Renderer};

/// How often the title's frame time is refreshed.
const TITLE_INTERVAL_S: f32 = 0.5;

pub struct View {
    // Field order is drop order: everything holding GPU objects goes before the device, the
    // swapchain (and its surface) before the window.
    overlay: Overlay,
    loader: Loader,
    swapchain: Swapchain,
    renderer: Renderer,
    pub scene: LoadedScene,
    /// The environment kept while image-based lighting is switched off in the UI.
    environment: Option<Arc<glint::Environment>>,
    pub state: ViewState,
    pub controls: Controls,
    options: FrameOptions,
    /// `--frames`/`--screenshot`: animations hold still for deterministic images.
    scripted: bool,
    size: PhysicalSize<u32>,
    occluded: bool,
    needs_recreate: bool,
    pub recreations: u32,
    last_frame: Option<Instant>,
    title_at: Instant,
    pub frames_presented: u64,
    pub first_frame_ms: f64,
    /// Wall time between presented frames and GPU time per frame (ms), all of them.
    pub frame_wall_ms: Vec<f64>,
    pub frame_gpu_ms: Vec<f64>,
    device: Arc<Device>,
    pub window: Arc<Window>,
}

fn extent(size: PhysicalSize<u32>) -> vk::Extent2D {
    vk::Extent2D { width: size.width, height: size.height }
}

impl View {
    pub fn new(event_loop: &ActiveEventLoop, args: &ViewArgs) -> Result<Self> {
        let options = args.frame.clone();
        let (width, height) = options.size;
        let attributes = WindowAttributes::default()
            .with_title("glint")
            .with_inner_size(PhysicalSize::new(width, height))
            .with_resizable(true);
        let window = Arc::new(event_loop.create_window(attributes).context("cannot create the window")?);
        let display = window.display_handle().context("the window has no display handle")?.as_raw();
        let window_handle = window.window_handle().context("the window has no window handle")?.as_raw();

        let mut inspected = None;
        let mut inspect = |scene: &glint::Scene| inspected = Some(LoadedScene::inspect(scene));
        let start = StartOptions {
            device: DeviceDesc { display: Some(display), ..crate::app::device::desc_from_env() },
            skybox_by_default: true,
            ground_by_default: true,
            inspect: Some(&mut inspect),
            scene: None,
        };
        let session = setup::start_with(args.scene.scene.as_deref(), &options, start)?;
        let Inspected { picker, bounds, cameras, lights: cpu_lights, variants, materials } =
            inspected.expect("start_with inspects the scene");
        let device = session.device.clone();
        // SAFETY: the window outlives the surface: `window` is the last field of View and the
        // surface is dropped with the swapchain before it.
        let surface = unsafe { Surface::new(&device, display, window_handle) }?;
        let size = window.inner_size();
        let swapchain = Swapchain::new(surface, extent(size), !args.no_vsync)?;
        let overlay = Overlay::new(&device, &window, swapchain.format)?;
        let renderer = session.renderer;
        let loader = Loader::new(device.clone(), renderer.uploader(), setup::cache_dir(&options));

        let scene_lights = if options.no_lights { Vec::new() } else { cpu_lights };
        let added = session.lights[scene_lights.len().min(session.lights.len())..].to_vec();
        let mut state = ViewState::new(session.settings, options.env.clone(), added);
        // Scripted runs hold the pose at --time (deterministic screenshots); otherwise play.
        let scripted = (args.frames.is_some() || args.screenshot.is_some()) && !args.play;
        state.animation =
            AnimationState::new(clips(&session.scene), session.animation, options.time.unwrap_or(0.0), !scripted);
        state.animation.skeleton = args.skeleton;
        state.show_ui = !args.hide_ui;
        // start_with has drawn the scene with --variant already (and refused a bad one).
        state.variant = options.variant.as_deref().and_then(|wanted| variants.find(wanted));
        state.scene_light_shadows = (0..scene_lights.len()).map(|i| !options.no_shadow_light.contains(&i)).collect();
        state.supported_msaa = [1, 2, 4, 8].into_iter().filter(|&m| renderer.supported_sample_count(m) == m).collect();
        let scene = LoadedScene {
            name: session.scene_name,
            path: args.scene.scene.clone(),
            gpu: session.scene,
            info: session.scene_info,
            picker,
            bounds,
            cameras,
            lights: scene_lights,
            variants,
            materials,
        };
        let environment = renderer.environment();
        let view = Self {
            overlay,
            loader,
            swapchain,
            renderer,
            scene,
            environment,
            state,
            controls: Controls::new(session.camera),
            options,
            scripted,
            size,
            occluded: false,
            needs_recreate: false,
            recreations: 0,
            last_frame: None,
            title_at: Instant::now(),
            frames_presented: 0,
            first_frame_ms: 0.0,
            frame_wall_ms: Vec::new(),
            frame_gpu_ms: Vec::new(),
            device,
            window,
        };
        view.update_title(None);
        Ok(view)
    }

    pub fn minimized(&self) -> bool {
        self.size.width == 0 || self.size.height == 0 || self.occluded
    }

    pub fn is_animating(&self) -> bool {
        self.controls.is_animating() || self.state.animation.playing
    }

    pub fn is_loading(&self) -> bool {
        self.loader.busy.is_some()
    }

    fn viewport(&self) -> Vec2 {
        Vec2::new(self.swapchain.extent.width as f32, self.swapchain.extent.height as f32)
    }

    /// Handles a window event; true when the user asked to quit.
    pub fn handle_event(&mut self, event: &WindowEvent) -> Result<bool> {
        let ui_shown = self.state.show_ui;
        if ui_shown && self.overlay.on_window_event(&self.window, event) {
            self.window.request_redraw();
        }
        match event {
            WindowEvent::Resized(size) => self.resized(*size),
            WindowEvent::Occluded(occluded) => {
                self.occluded = *occluded;
                self.window.request_redraw();
            }
            WindowEvent::DroppedFile(path) => self.open(path),
            _ => {}
        }
        let (ui_pointer, ui_keyboard) =
            (ui_shown && self.overlay.wants_pointer(), ui_shown && self.overlay.wants_keyboard());
        let (command, changed) = self.controls.handle(event, self.viewport(), ui_pointer, ui_keyboard);
        if changed || (ui_shown && is_input(event)) {
            self.window.request_redraw();
        }
        match command {
            Some(Command::Quit) => return Ok(true),
            Some(Command::Screenshot) => self.save_screenshot()?,
            Some(Command::ToggleUi) => self.state.show_ui = !self.state.show_ui,
            Some(Command::Frame) => self.frame_scene(),
            Some(Command::Camera(i)) => self.use_scene_camera(i),
            Some(Command::Focus(cursor)) => self.focus(cursor),
            None => {}
        }
        Ok(false)
    }

    /// A new window size: the swapchain and the HDR targets follow on the next frame.
    pub fn resized(&mut self, size: PhysicalSize<u32>) {
        self.size = size;
        self.needs_recreate = true;
        self.window.request_redraw();
    }

    /// Loads a dropped (or `--drop`ped) file in the background.
    pub fn open(&mut self, path: &Path) {
        match Request::for_path(path) {
            Some(request) => self.loader.request(request),
            None => self.state.set_status(
                format!("'{}': not a glTF (.gltf, .glb) or environment (.hdr, .exr) file", path.display()),
                true,
            ),
        }
        self.window.request_redraw();
    }

    /// Applies finished loads. A failed load only sets the status; the old scene stays.
    pub fn poll_loader(&mut self) {
        while let Some((result, ms)) = self.loader.poll() {
            self.apply_load(result, ms);
            self.window.request_redraw();
        }
    }

    fn apply_load(&mut self, result: Result<Loaded, String>, ms: f64) {
        match result {
            Ok(Loaded::Scene(scene)) => {
                self.state.scene_replaced();
                let aspect = self.viewport().x / self.viewport().y.max(1.0);
                let camera = scene
                    .cameras
                    .first()
                    .copied()
                    .unwrap_or_else(|| framing_camera(&scene.bounds, self.options.fov.to_radians(), aspect));
                self.controls.reset(camera);
                for warning in &scene.gpu.warnings {
                    log::warn!("{}: {warning}", scene.name);
                }
                self.state.set_status(format!("loaded {} in {ms:.0} ms", scene.name), false);
                let first = (!scene.gpu.animations.is_empty()).then_some(0);
                self.state.animation = AnimationState::new(clips(&scene.gpu), first, 0.0, !self.scripted);
                // The old scene's GPU objects are freed once the frames using them are done.
                self.scene = *scene;
                self.update_title(None);
            }
            Ok(Loaded::Environment(loaded)) => {
                let how = if loaded.cached { "from the cache" } else { "baked" };
                self.state.set_status(format!("environment {} ({how}) in {ms:.0} ms", loaded.name), false);
                self.state.environment_name = loaded.name;
                self.state.ibl_on = true;
                self.environment = Some(loaded.environment);
            }
            Err(message) => self.state.set_status(message, true),
        }
    }

    fn frame_scene(&mut self) {
        let aspect = self.viewport().x / self.viewport().y.max(1.0);
        let goal = self.controls.orbit.framing(&self.scene.bounds, aspect);
        self.controls.animate_to(goal);
    }

    fn use_scene_camera(&mut self, index: usize) {
        match self.scene.cameras.get(index) {
            Some(camera) => self.controls.reset(*camera),
            None => self.state.set_status(format!("the scene has {} camera(s)", self.scene.cameras.len()), true),
        }
    }

    fn focus(&mut self, cursor: Vec2) {
        let (origin, direction) = self.controls.orbit.ray(cursor, self.viewport());
        match self.scene.picker.cast(origin, direction) {
            Some(t) => {
                let goal = self.controls.orbit.focused_on(origin + direction * t);
                self.controls.animate_to(goal);
            }
            None => self.state.set_status("nothing under the cursor to focus on".into(), false),
        }
    }

    fn recreate(&mut self) -> Result<()> {
        if self.minimized() {
            return Ok(());
        }
        let format = self.swapchain.format;
        if self.swapchain.recreate(extent(self.size))? {
            self.needs_recreate = false;
            self.recreations += 1;
            crate::release_freed_memory();
            if self.swapchain.format != format {
                self.overlay.set_format(self.swapchain.format)?;
            }
        }
        Ok(())
    }

    /// Draws and presents one frame; false when nothing was presented (minimised, or the
    /// swapchain had to be recreated first).
    pub fn draw(&mut self) -> Result<bool> {
        if self.minimized() {
            return Ok(false);
        }
        if self.needs_recreate {
            self.recreate()?;
            if self.needs_recreate {
                return Ok(false);
            }
        }
        let now = Instant::now();
        let dt = self.last_frame.map_or(0.0, |t| (now - t).as_secs_f32());
        self.controls.advance(dt);

        let ui_frame = if self.state.show_ui {
            let mut actions = Vec::new();
            let bones = if self.state.animation.skeleton { self.bones() } else { Vec::new() };
            let summary = SceneSummary {
                bones: &bones,
                has_skins: !self.scene.gpu.rig.skins.is_empty(),
                variants: &self.scene.variants.names,
                variant: self.state.variant,
                materials: &self.scene.materials,
                name: &self.scene.name,
                info: &self.scene.info,
                cameras: self.scene.cameras.len(),
                scene_lights: self.scene.lights.len(),
                loading: self.loader.busy.as_ref().map(|(r, since)| (r.describe(), *since)),
            };
            let state = &mut self.state;
            let frame = self.overlay.run(&self.window, |ui| actions = ui::panel(ui, state, &summary))?;
            for action in actions {
                self.apply_ui_action(action)?;
            }
            Some(frame)
        } else {
            None
        };
        self.renderer.set_environment(self.environment_for_frame());
        self.state.animation.advance(dt);
        self.scene.gpu.pose(self.state.animation.pose());

        let Some(image) = self.swapchain.acquire()? else {
            self.needs_recreate = true;
            self.window.request_redraw();
            return Ok(false);
        };
        let target = glint::RenderTarget::presentable(self.swapchain.image(&image));
        let camera = self.controls.camera();
        let lights = self.state.lights(&self.scene.lights);
        let settings = self.state.frame_settings();
        let overlay = &mut self.overlay;
        let mut record_ui = |cmd: vk::CommandBuffer, target: &glint::RenderTarget| match &ui_frame {
            Some(frame) => overlay.record(cmd, target, frame),
            None => Ok(()),
        };
        let hooks = FrameHooks { wait: Some(image.ready), signal: Some(image.rendered), overlay: Some(&mut record_ui) };
        let submitted = self.renderer.render_with(&self.scene.gpu, &camera, &lights, &settings, &target, hooks)?;
        self.needs_recreate |= self.swapchain.present(image, submitted)?;
        if let Some(frame) = ui_frame {
            self.overlay.end_frame(frame, submitted)?;
        }

        let gpu = self.renderer.take_gpu_times();
        let wall = self.last_frame.map_or(0.0, |t| (now - t).as_secs_f64() * 1e3);
        self.last_frame = Some(now);
        if self.frames_presented > 0 {
            self.frame_wall_ms.push(wall);
        }
        self.frame_gpu_ms.extend(&gpu);
        self.state.record_frame(wall, &gpu);
        self.frames_presented += 1;
        if self.title_at.elapsed().as_secs_f32() > TITLE_INTERVAL_S {
            self.update_title(Some(wall));
        }
        Ok(true)
    }

    /// The skins' bones (joint to parent joint) projected to window pixels, current pose.
    fn bones(&self) -> Vec<(Vec2, Vec2)> {
        let rig = &self.scene.gpu.rig;
        let animation = self.state.animation.pose().and_then(|(i, t)| self.scene.gpu.animations.get(i).map(|a| (a, t)));
        let world = rig.world_transforms(animation);
        let camera = self.controls.camera();
        let viewport = self.viewport();
        let clip_from_world = camera.projection(viewport.x / viewport.y.max(1.0)) * camera.view();
        let project = |p: glam::Vec3| {
            let c = clip_from_world * p.extend(1.0);
            (c.w > 0.0).then(|| Vec2::new((c.x / c.w + 1.0) * 0.5 * viewport.x, (1.0 - c.y / c.w) * 0.5 * viewport.y))
        };
        let mut bones = Vec::new();
        for skin in &rig.skins {
            for &joint in &skin.joints {
                let Some(parent) = rig.nodes.get(joint).and_then(|n| n.parent).filter(|p| skin.joints.contains(p))
                else {
                    continue;
                };
                let (a, b) = (world[parent].w_axis.truncate(), world[joint].w_axis.truncate());
                if let (Some(a), Some(b)) = (project(a), project(b)) {
                    bones.push((a, b));
                }
            }
        }
        bones
    }

    /// The environment the renderer binds this frame (none while IBL is off in the UI).
    fn environment_for_frame(&self) -> Option<Arc<glint::Environment>> {
        self.environment.clone().filter(|_| self.state.ibl_on)
    }

    fn apply_ui_action(&mut self, action: UiAction) -> Result<()> {
        match action {
            UiAction::Screenshot => self.save_screenshot()?,
            UiAction::Frame => self.frame_scene(),
            UiAction::Camera(i) => self.use_scene_camera(i),
            UiAction::Environment(name) => self.loader.request(Request::Environment(name)),
            UiAction::PrintCommand => println!("{}", self.command_line(Path::new("glint-view.png"))),
            UiAction::Variant(variant) => {
                self.scene.select_variant(variant)?;
                self.state.variant = variant;
            }
        }
        Ok(())
    }

    fn update_title(&self, frame_ms: Option<f64>) {
        let mut title = format!("glint — {}", self.scene.name);
        if let Some(ms) = frame_ms {
            title += &format!(" — {ms:.1} ms");
        }
        self.window.set_title(&title);
    }

    /// The `glint render` command line of the current view.
    pub fn command_line(&self, output: &Path) -> String {
        let extent = self.swapchain.extent;
        render_command(&ViewDescription {
            scene: self.scene.path.as_deref(),
            output,
            size: (extent.width, extent.height),
            options: &self.options,
            orbit: (!self.controls.is_pristine()).then_some(&self.controls.orbit),
            state: &self.state,
        })
    }

    /// `P`: a PNG of the 3D view without the UI, in the current directory.
    fn save_screenshot(&mut self) -> Result<()> {
        let stamp = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_millis());
        let path = PathBuf::from(format!("glint-{stamp}.png"));
        let result = OutputFile::create(&path).and_then(|output| self.write_screenshot(output));
        match result {
            Ok(()) => {
                self.state.set_status(format!("saved {}", path.display()), false);
                println!("{}", self.command_line(&path));
            }
            Err(e) => self.state.set_status(format!("{e:#}"), true),
        }
        Ok(())
    }

    /// Renders the 3D view at the window's size into an offscreen target — the same renderer,
    /// camera and settings as the window, without the UI — and writes it as `glint render`
    /// would.
    pub fn write_screenshot(&mut self, output: OutputFile) -> Result<()> {
        let extent = self.swapchain.extent;
        let target = OffscreenTarget::new(&self.device, extent.width, extent.height)?;
        let camera = self.controls.camera();
        let lights = self.state.lights(&self.scene.lights);
        self.renderer.set_environment(self.environment_for_frame());
        self.renderer.render(&self.scene.gpu, &camera, &lights, &self.state.frame_settings(), &target.target())?;
        match output.format {
            OutputFormat::Png => {
                self.renderer.finish()?;
                let rgba = target.read_back(&self.device)?;
                output.write_png(extent.width, extent.height, &rgba)
            }
            OutputFormat::Exr => {
                let hdr = self.renderer.read_back_hdr()?;
                output.write_exr(extent.width, extent.height, &hdr)
            }
        }
    }
}

fn is_input(event: &WindowEvent) -> bool {
    matches!(
        event,
        WindowEvent::CursorMoved { .. }
            | WindowEvent::MouseInput { .. }
            | WindowEvent::MouseWheel { .. }
            | WindowEvent::KeyboardInput { .. }
            | WindowEvent::ModifiersChanged(_)
    )
}
