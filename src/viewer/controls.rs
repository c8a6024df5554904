//! Mouse and keyboard → camera and commands. The maths is `glint::scene::orbit` (unit-tested
//! there); this file only maps winit events onto it.
//!
//! Left drag orbits, right/middle drag (or shift + left) pans, the wheel zooms towards the
//! cursor, a double-click focuses the surface under the cursor, `F` frames the scene, `1`–`9`
//! pick glTF cameras, `H` hides the UI, `P` saves a screenshot, `Esc` quits.

use std::time::{Duration, Instant};

use glam::Vec2;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::keyboard::{Key, NamedKey};

use glint::scene::orbit::{Orbit, Transition};
use glint::Camera;

const DOUBLE_CLICK: Duration = Duration::from_millis(400);
const DOUBLE_CLICK_PIXELS: f32 = 4.0;
/// Wheel pixels (touchpads) per zoom step.
const PIXELS_PER_STEP: f32 = 50.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    Quit,
    Screenshot,
    ToggleUi,
    Frame,
    /// glTF camera index (0-based).
    Camera(usize),
    /// Focus on the surface under this pixel.
    Focus(Vec2),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Drag {
    Orbit,
    Pan,
}

pub struct Controls {
    pub orbit: Orbit,
    /// The starting camera, used as is until the first camera input so the first view equals
    /// `glint render` bit for bit (glTF cameras with their own up vector and projection too).
    pristine: Option<Camera>,
    transition: Option<Transition>,
    drag: Option<Drag>,
    cursor: Vec2,
    shift: bool,
    last_click: Option<(Instant, Vec2)>,
}

impl Controls {
    pub fn new(camera: Camera) -> Self {
        Self {
            orbit: Orbit::from_camera(&camera),
            pristine: Some(camera),
            transition: None,
            drag: None,
            cursor: Vec2::ZERO,
            shift: false,
            last_click: None,
        }
    }

    pub fn camera(&self) -> Camera {
        self.pristine.unwrap_or_else(|| self.orbit.camera())
    }

    /// Whether the camera is still the starting one (no input yet).
    pub fn is_pristine(&self) -> bool {
        self.pristine.is_some()
    }

    /// Replaces the camera outright (a new scene).
    pub fn reset(&mut self, camera: Camera) {
        *self = Self { cursor: self.cursor, shift: self.shift, ..Self::new(camera) };
    }

    /// Eases to `goal` over `TRANSITION_SECONDS`.
    pub fn animate_to(&mut self, goal: Orbit) {
        self.pristine = None;
        self.transition = Some(Transition::new(self.orbit, goal));
    }

    pub fn is_animating(&self) -> bool {
        self.transition.is_some()
    }

    /// Advances a transition by `dt` seconds.
    pub fn advance(&mut self, dt: f32) {
        if let Some(transition) = self.transition.as_mut() {
            let (orbit, done) = transition.advance(dt);
            self.orbit = orbit;
            if done {
                self.transition = None;
            }
        }
    }

    fn touch(&mut self) {
        self.pristine = None;
        self.transition = None;
    }

    /// Handles one event; `ui_pointer`/`ui_keyboard` say egui wants that input. Returns a
    /// command and whether the view changed (needs a redraw).
    pub fn handle(
        &mut self,
        event: &WindowEvent,
        viewport: Vec2,
        ui_pointer: bool,
        ui_keyboard: bool,
    ) -> (Option<Command>, bool) {
        match event {
            WindowEvent::ModifiersChanged(modifiers) => {
                self.shift = modifiers.state().shift_key();
                (None, false)
            }
            WindowEvent::CursorMoved { position, .. } => {
                let cursor = Vec2::new(position.x as f32, position.y as f32);
                let delta = cursor - self.cursor;
                self.cursor = cursor;
                match self.drag {
                    Some(Drag::Orbit) => {
                        self.touch();
                        self.orbit.rotate(delta, viewport.y);
                        (None, true)
                    }
                    Some(Drag::Pan) => {
                        self.touch();
                        self.orbit.pan(delta, viewport.y);
                        (None, true)
                    }
                    None => (None, false),
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                if *state == ElementState::Released {
                    self.drag = None;
                    return (None, false);
                }
                if ui_pointer {
                    return (None, false);
                }
                self.drag = match button {
                    MouseButton::Left if self.shift => Some(Drag::Pan),
                    MouseButton::Left => Some(Drag::Orbit),
                    MouseButton::Right | MouseButton::Middle => Some(Drag::Pan),
                    _ => None,
                };
                if *button == MouseButton::Left {
                    let now = Instant::now();
                    let double = self.last_click.is_some_and(|(at, where_)| {
                        now - at < DOUBLE_CLICK && where_.distance(self.cursor) < DOUBLE_CLICK_PIXELS
                    });
                    self.last_click = if double { None } else { Some((now, self.cursor)) };
                    if double {
                        return (Some(Command::Focus(self.cursor)), true);
                    }
                }
                (None, false)
            }
            WindowEvent::MouseWheel { delta, .. } if !ui_pointer => {
                let steps = match delta {
                    MouseScrollDelta::LineDelta(_, y) => *y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / PIXELS_PER_STEP,
                };
                self.touch();
                self.orbit.zoom(steps, self.cursor, viewport);
                (None, true)
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed && !ui_keyboard => {
                let command = match &event.logical_key {
                    Key::Named(NamedKey::Escape) => Some(Command::Quit),
                    Key::Character(c) => match c.to_ascii_lowercase().as_str() {
                        "f" => Some(Command::Frame),
                        "h" => Some(Command::ToggleUi),
                        "p" => Some(Command::Screenshot),
                        digit => {
                            digit.parse::<usize>().ok().filter(|d| (1..=9).contains(d)).map(|d| Command::Camera(d - 1))
                        }
                    },
                    _ => None,
                };
                (command, command.is_some())
            }
            _ => (None, false),
        }
    }
}
