//! The viewer's state that the UI edits, and the egui side panel that edits it.

use std::collections::VecDeque;
use std::time::Instant;

use egui::{Color32, ComboBox, Slider, Stroke};
use glam::Vec3;

use glint::scene::light::LightKind;
use glint::{BrdfVariant, DebugView, FrameSettings, Light, Tonemap};

/// Frames kept for the frame-time graph.
const GRAPH_FRAMES: usize = 120;

/// One line of feedback: a finished load, a saved screenshot, or an error.
#[derive(Clone, Debug)]
pub struct Status {
    pub text: String,
    pub error: bool,
}

pub struct ViewState {
    pub settings: FrameSettings,
    /// Whether the IBL set is bound (it stays loaded while off).
    pub ibl_on: bool,
    pub skybox_on: bool,
    pub skybox_blur: f32,
    pub environment_name: String,
    pub scene_lights_on: bool,
    /// Per light of the scene's own: whether it casts shadows (missing entries do).
    pub scene_light_shadows: Vec<bool>,
    /// Lights from --light or the default rig: (light, enabled).
    pub added_lights: Vec<(Light, bool)>,
    pub show_ui: bool,
    pub status: Option<Status>,
    /// The KHR_materials_variants variant drawn (`None`: the file's own materials).
    pub variant: Option<usize>,
    /// Wall time between presented frames, and GPU time per frame (ms).
    pub frame_ms: VecDeque<f32>,
    pub gpu_ms: VecDeque<f32>,
    pub supported_msaa: Vec<u32>,
    pub animation: AnimationState,
}

/// Playback of the scene's animations.
#[derive(Clone, Debug, Default)]
pub struct AnimationState {
    /// (name, duration in seconds) of each animation.
    pub clips: Vec<(String, f32)>,
    pub current: Option<usize>,
    pub time: f32,
    pub playing: bool,
    pub speed: f32,
    /// Draw the skins' bones over the view.
    pub skeleton: bool,
}

impl AnimationState {
    pub fn new(clips: Vec<(String, f32)>, current: Option<usize>, time: f32, playing: bool) -> Self {
        let current = current.filter(|&i| i < clips.len());
        Self { playing: playing && current.is_some(), clips, current, time, speed: 1.0, skeleton: false }
    }

    /// Advances by `dt` seconds of wall time, looping over the clip.
    pub fn advance(&mut self, dt: f32) {
        let Some(duration) = self.current.and_then(|i| self.clips.get(i)).map(|c| c.1) else { return };
        if self.playing && duration > 0.0 {
            self.time = (self.time + dt * self.speed).rem_euclid(duration);
        }
    }

    /// What `GpuScene::pose` takes.
    pub fn pose(&self) -> Option<(usize, f32)> {
        self.current.map(|i| (i, self.time))
    }
}

/// What the panel asks the view to do.
#[derive(Clone, Debug, PartialEq)]
pub enum UiAction {
    Screenshot,
    Frame,
    Camera(usize),
    Environment(String),
    PrintCommand,
    /// Draw the scene with a KHR_materials_variants variant (`None`: the file's materials).
    Variant(Option<usize>),
}

/// What the panel shows about the scene.
pub struct SceneSummary<'a> {
    pub name: &'a str,
    pub info: &'a str,
    pub cameras: usize,
    pub scene_lights: usize,
    /// The load in progress and when it started.
    pub loading: Option<(String, Instant)>,
    /// Bones to draw (skeleton overlay), in physical pixels.
    pub bones: &'a [(glam::Vec2, glam::Vec2)],
    /// Whether the scene has skins (offers the skeleton toggle).
    pub has_skins: bool,
    /// The scene's material variant names and the one drawn.
    pub variants: &'a [String],
    pub variant: Option<usize>,
    /// The materials that use KHR material extensions, one line each with their values.
    pub materials: &'a [String],
}

impl ViewState {
    pub fn new(settings: FrameSettings, environment_name: String, added_lights: Vec<Light>) -> Self {
        Self {
            ibl_on: environment_name != "none",
            skybox_on: settings.skybox.is_some(),
            skybox_blur: settings.skybox.unwrap_or(0.0),
            settings,
            environment_name,
            scene_lights_on: true,
            scene_light_shadows: Vec::new(),
            added_lights: added_lights.into_iter().map(|l| (l, true)).collect(),
            show_ui: true,
            status: None,
            variant: None,
            frame_ms: VecDeque::new(),
            gpu_ms: VecDeque::new(),
            supported_msaa: vec![1, 4],
            animation: AnimationState::default(),
        }
    }

    /// A dropped file starts with its own materials, every one of its lights casting.
    pub fn scene_replaced(&mut self) {
        self.variant = None;
        self.scene_light_shadows.clear();
    }

    /// The settings of the next frame.
    pub fn frame_settings(&self) -> FrameSettings {
        FrameSettings { skybox: self.skybox_on.then_some(self.skybox_blur), ..self.settings.clone() }
    }

    /// The lights of the next frame.
    pub fn lights(&self, scene_lights: &[Light]) -> Vec<Light> {
        let shadows = |i: usize| self.scene_light_shadows.get(i).copied().unwrap_or(true);
        let scene = scene_lights
            .iter()
            .enumerate()
            .filter(|_| self.scene_lights_on)
            .map(|(i, l)| Light { casts_shadows: l.casts_shadows && shadows(i), ..*l });
        scene.chain(self.added_lights.iter().filter(|(_, on)| *on).map(|(l, _)| *l)).collect()
    }

    pub fn record_frame(&mut self, wall_ms: f64, gpu_ms: &[f64]) {
        push_capped(&mut self.frame_ms, wall_ms as f32);
        for g in gpu_ms {
            push_capped(&mut self.gpu_ms, *g as f32);
        }
    }

    pub fn set_status(&mut self, text: String, error: bool) {
        if error {
            log::error!("{text}");
        } else {
            log::info!("{text}");
        }
        self.status = Some(Status { text, error });
    }
}

fn push_capped(values: &mut VecDeque<f32>, value: f32) {
    if values.len() == GRAPH_FRAMES {
        values.pop_front();
    }
    values.push_back(value);
}

/// Draws the panel; returns what the user asked for.
pub fn panel(ui: &mut egui::Ui, state: &mut ViewState, scene: &SceneSummary<'_>) -> Vec<UiAction> {
    let mut actions = Vec::new();
    egui::Panel::right("glint panel").resizable(true).default_size(300.0).show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| {
            status_line(ui, state, scene);
            ui.collapsing("Scene", |ui| scene_section(ui, scene, &mut actions));
            if !scene.materials.is_empty() {
                ui.collapsing("Materials", |ui| {
                    for line in scene.materials {
                        ui.label(line);
                    }
                });
            }
            ui.collapsing("Environment", |ui| environment_section(ui, state, &mut actions));
            if !state.animation.clips.is_empty() || scene.has_skins {
                egui::CollapsingHeader::new("Animation").default_open(true).show(ui, |ui| {
                    animation_section(ui, &mut state.animation);
                    if scene.has_skins {
                        ui.checkbox(&mut state.animation.skeleton, "Skeleton overlay");
                    }
                });
            }
            ui.collapsing("Lights", |ui| lights_section(ui, state, scene));
            ui.collapsing("Shadows", |ui| shadows_section(ui, state));
            egui::CollapsingHeader::new("Image").default_open(true).show(ui, |ui| image_section(ui, state));
            egui::CollapsingHeader::new("Frame time").default_open(true).show(ui, |ui| frame_graph(ui, state));
            ui.horizontal(|ui| {
                if ui.button("Screenshot (P)").clicked() {
                    actions.push(UiAction::Screenshot);
                }
                if ui.button("Print render command").clicked() {
                    actions.push(UiAction::PrintCommand);
                }
            });
            ui.small("Drag: orbit · right/middle or shift-drag: pan · wheel: zoom · double-click: focus · F: frame · 1–9: cameras · H: hide panel");
        });
    });
    if !scene.bones.is_empty() {
        // Clipped to what the panel leaves of the window: the 3D view.
        let painter = ui
            .ctx()
            .layer_painter(egui::LayerId::new(egui::Order::Background, egui::Id::new("skeleton")))
            .with_clip_rect(ui.available_rect_before_wrap());
        let ppp = ui.ctx().pixels_per_point();
        for (a, b) in scene.bones {
            let (a, b) = (egui::pos2(a.x / ppp, a.y / ppp), egui::pos2(b.x / ppp, b.y / ppp));
            painter.line_segment([a, b], Stroke::new(2.0, Color32::from_rgb(80, 220, 255)));
            painter.circle_filled(b, 3.0, Color32::from_rgb(255, 220, 80));
        }
    }
    actions
}

fn status_line(ui: &mut egui::Ui, state: &ViewState, scene: &SceneSummary<'_>) {
    if let Some((what, since)) = &scene.loading {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.label(format!("{what} ({:.1} s)", since.elapsed().as_secs_f32()));
        });
    }
    if let Some(status) = &state.status {
        let color = if status.error { Color32::from_rgb(255, 110, 100) } else { Color32::LIGHT_GREEN };
        ui.colored_label(color, &status.text);
    }
}

fn scene_section(ui: &mut egui::Ui, scene: &SceneSummary<'_>, actions: &mut Vec<UiAction>) {
    ui.strong(scene.name);
    ui.monospace(scene.info);
    ui.horizontal_wrapped(|ui| {
        if ui.button("Frame (F)").clicked() {
            actions.push(UiAction::Frame);
        }
        for i in 0..scene.cameras.min(9) {
            if ui.button(format!("Camera {}", i + 1)).clicked() {
                actions.push(UiAction::Camera(i));
            }
        }
    });
    if !scene.variants.is_empty() {
        ui.horizontal_wrapped(|ui| {
            ui.label("Variant:");
            if ui.selectable_label(scene.variant.is_none(), "(file)").clicked() {
                actions.push(UiAction::Variant(None));
            }
            for (i, name) in scene.variants.iter().enumerate() {
                if ui.selectable_label(scene.variant == Some(i), name).clicked() {
                    actions.push(UiAction::Variant(Some(i)));
                }
            }
        });
    }
    ui.small("Drop a .gltf/.glb file on the window to open it.");
}

fn environment_section(ui: &mut egui::Ui, state: &mut ViewState, actions: &mut Vec<UiAction>) {
    ui.label(format!("Environment: {}", state.environment_name));
    ui.horizontal(|ui| {
        for builtin in ["studio", "sky"] {
            if ui.button(builtin).clicked() {
                actions.push(UiAction::Environment(builtin.to_string()));
            }
        }
    });
    ui.small("Drop an .hdr/.exr panorama on the window to use it.");
    ui.checkbox(&mut state.ibl_on, "Image-based lighting");
    ui.add(Slider::new(&mut state.settings.environment_intensity, 0.0..=8.0).text("intensity"));
    ui.add(Slider::new(&mut state.settings.environment_rotation_deg, -180.0..=180.0).text("rotation °"));
    ui.checkbox(&mut state.skybox_on, "Skybox");
    ui.add_enabled(state.skybox_on, Slider::new(&mut state.skybox_blur, 0.0..=1.0).text("skybox blur"));
    ui.checkbox(&mut state.settings.multiscatter, "Multiple-scattering compensation");
}

fn lights_section(ui: &mut egui::Ui, state: &mut ViewState, scene: &SceneSummary<'_>) {
    ui.checkbox(&mut state.scene_lights_on, format!("Scene lights ({})", scene.scene_lights));
    state.scene_light_shadows.resize(scene.scene_lights.max(state.scene_light_shadows.len()), true);
    ui.add_enabled_ui(state.scene_lights_on, |ui| {
        for i in 0..scene.scene_lights {
            ui.checkbox(&mut state.scene_light_shadows[i], format!("Scene light {} casts shadows", i + 1));
        }
    });
    let mut remove = None;
    for (i, (light, on)) in state.added_lights.iter_mut().enumerate() {
        ui.separator();
        ui.horizontal(|ui| {
            let kind = match light.kind {
                LightKind::Directional => "directional (lux)",
                LightKind::Point => "point (cd)",
                LightKind::Spot { .. } => "spot (cd)",
            };
            ui.checkbox(on, format!("Light {} — {kind}", i + 1));
            ui.checkbox(&mut light.casts_shadows, "shadow");
            if ui.small_button("✖").clicked() {
                remove = Some(i);
            }
        });
        ui.add(Slider::new(&mut light.intensity, 0.0..=100.0).logarithmic(true).text("intensity"));
        let vector = if light.kind == LightKind::Directional { &mut light.direction } else { &mut light.position };
        ui.horizontal(|ui| {
            ui.label(if light.kind == LightKind::Directional { "direction" } else { "position" });
            for c in 0..3 {
                ui.add(egui::DragValue::new(&mut vector[c]).speed(0.02).max_decimals(3));
            }
        });
        if light.kind == LightKind::Directional {
            light.direction = light.direction.normalize_or(Vec3::NEG_Y);
        }
    }
    if let Some(i) = remove {
        state.added_lights.remove(i);
    }
    if ui.button("Add a directional light").clicked() {
        state.added_lights.push((Light::directional(Vec3::new(-0.5, -1.0, -0.5), Vec3::ONE, 3.0), true));
    }
}

fn animation_section(ui: &mut egui::Ui, a: &mut AnimationState) {
    let name = a.current.and_then(|i| a.clips.get(i)).map_or("none".to_string(), |c| c.0.clone());
    let mut chosen = a.current;
    ComboBox::from_label("Clip").selected_text(name).show_ui(ui, |ui| {
        for (i, (clip, duration)) in a.clips.iter().enumerate() {
            ui.selectable_value(&mut chosen, Some(i), format!("{clip} ({duration:.2} s)"));
        }
    });
    if chosen != a.current {
        a.current = chosen;
        a.time = 0.0;
    }
    let duration = a.current.and_then(|i| a.clips.get(i)).map_or(0.0, |c| c.1);
    ui.horizontal(|ui| {
        if ui.button(if a.playing { "Pause" } else { "Play" }).clicked() {
            a.playing = !a.playing;
        }
        ui.add(Slider::new(&mut a.time, 0.0..=duration.max(1e-3)).text("s"));
    });
    ui.add(Slider::new(&mut a.speed, 0.1..=4.0).logarithmic(true).text("speed"));
}

fn shadows_section(ui: &mut egui::Ui, state: &mut ViewState) {
    let s = &mut state.settings;
    ui.checkbox(&mut s.shadows, "Lights cast shadows");
    ComboBox::from_label("Shadow map").selected_text(format!("{0}×{0}", s.shadow_size)).show_ui(ui, |ui| {
        for size in [512, 1024, 2048, 4096] {
            ui.selectable_value(&mut s.shadow_size, size, format!("{size}×{size}"));
        }
    });
    let mut ground = s.ground.is_some();
    ui.checkbox(&mut ground, "Ground contact shadow");
    let mut strength = s.ground.unwrap_or(0.8);
    if ground {
        ui.add(Slider::new(&mut strength, 0.0..=1.0).text("strength"));
    }
    s.ground = ground.then_some(strength);
    ui.small("Debug view \"Shadows\" tints the cascades: red, green, blue, yellow from near to far.");
    ui.separator();
    ui.checkbox(&mut s.ssao, "Ambient occlusion (environment light)");
    let mut custom = s.ssao_radius.is_some();
    ui.add_enabled_ui(s.ssao, |ui| {
        ui.checkbox(&mut custom, "Own occlusion radius");
        let mut radius = s.ssao_radius.unwrap_or(0.1);
        if custom {
            ui.add(Slider::new(&mut radius, 0.001..=10.0).logarithmic(true).text("radius"));
        }
        s.ssao_radius = custom.then_some(radius);
    });
}

fn image_section(ui: &mut egui::Ui, state: &mut ViewState) {
    let s = &mut state.settings;
    ComboBox::from_label("Tone mapper").selected_text(format!("{:?}", s.tonemap)).show_ui(ui, |ui| {
        for t in [Tonemap::Neutral, Tonemap::Aces, Tonemap::Agx, Tonemap::Linear] {
            ui.selectable_value(&mut s.tonemap, t, format!("{t:?}"));
        }
    });
    ui.add(Slider::new(&mut s.exposure, 0.05..=20.0).logarithmic(true).text("exposure"));
    ComboBox::from_label("BRDF").selected_text(format!("{:?}", s.brdf)).show_ui(ui, |ui| {
        for b in [BrdfVariant::Khronos, BrdfVariant::Seed] {
            ui.selectable_value(&mut s.brdf, b, format!("{b:?}"));
        }
    });
    ComboBox::from_label("MSAA").selected_text(format!("{}×", s.msaa)).show_ui(ui, |ui| {
        for &m in &state.supported_msaa {
            ui.selectable_value(&mut s.msaa, m, format!("{m}×"));
        }
    });
    ComboBox::from_label("Debug view").selected_text(format!("{:?}", s.debug_view)).show_ui(ui, |ui| {
        for d in DebugView::ALL {
            ui.selectable_value(&mut s.debug_view, d, format!("{d:?}"));
        }
    });
}

fn frame_graph(ui: &mut egui::Ui, state: &ViewState) {
    let latest = |v: &VecDeque<f32>| v.back().copied().unwrap_or(0.0);
    ui.label(format!("frame {:.1} ms · GPU {:.1} ms", latest(&state.frame_ms), latest(&state.gpu_ms)));
    let (rect, _) = ui.allocate_exact_size(egui::vec2(ui.available_width(), 60.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::from_gray(25));
    let max = state.frame_ms.iter().chain(&state.gpu_ms).copied().fold(1.0f32, f32::max);
    for (values, color) in [(&state.frame_ms, Color32::LIGHT_BLUE), (&state.gpu_ms, Color32::YELLOW)] {
        let points: Vec<egui::Pos2> = values
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let x = rect.left() + rect.width() * i as f32 / (GRAPH_FRAMES - 1) as f32;
                egui::pos2(x, rect.bottom() - rect.height() * v / max)
            })
            .collect();
        if points.len() > 1 {
            painter.add(egui::Shape::line(points, Stroke::new(1.0, color)));
        }
    }
    // The scale's label on a backdrop of the graph's own colour: the lines (the first frame's
    // spike above all, at the left edge) would otherwise run through it.
    let label = painter.layout_no_wrap(format!("{max:.0} ms"), egui::FontId::monospace(10.0), Color32::GRAY);
    let at = rect.left_top() + egui::vec2(2.0, 1.0);
    painter.rect_filled(egui::Rect::from_min_size(at, label.size()).expand(1.0), 1.0, Color32::from_gray(25));
    painter.galley(at, label, Color32::GRAY);
}
