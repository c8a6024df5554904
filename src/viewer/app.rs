//! winit's callbacks: create the view when the event loop is ready, route window events, and
//! decide when to draw. Idle windows wait for events (no CPU); drawing is continuous only while
//! something moves: a camera transition, a load in progress, or a scripted run.

use std::time::{Duration, Instant};

use anyhow::Result;
use winit::application::ApplicationHandler;
use winit::event::{StartCause, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow};
use winit::window::WindowId;

use super::script::Script;
use super::view::View;
use super::ViewArgs;
use crate::app::output::OutputFile;

/// How often a window that is waiting on a load redraws its progress indicator.
const PROGRESS_INTERVAL: Duration = Duration::from_millis(100);

pub struct App {
    args: ViewArgs,
    launched: Instant,
    view: Option<View>,
    script: Script,
    error: Option<anyhow::Error>,
}

impl App {
    pub fn new(args: ViewArgs, screenshot: Option<OutputFile>, launched: Instant) -> Self {
        let script = Script::new(&args, screenshot);
        Self { args, launched, view: None, script, error: None }
    }

    /// Tears the window down (waiting for the GPU) and reports how the run ended.
    pub fn finish(mut self) -> Result<()> {
        self.view = None;
        match self.error.take() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, error: anyhow::Error) {
        if self.error.is_none() {
            self.error = Some(error);
        }
        event_loop.exit();
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let Some(view) = self.view.as_mut() else { return Ok(()) };
        self.script.before_frame(view)?;
        let presented = view.draw()?;
        if presented && view.frames_presented == 1 {
            let ms = self.launched.elapsed().as_secs_f64() * 1e3;
            view.first_frame_ms = ms;
            log::info!("first frame presented {ms:.0} ms after launch");
        }
        if self.script.after_frame(view, presented)? {
            event_loop.exit();
        }
        Ok(())
    }
}

impl ApplicationHandler for App {
    fn new_events(&mut self, _event_loop: &ActiveEventLoop, cause: StartCause) {
        if let (StartCause::ResumeTimeReached { .. }, Some(view)) = (cause, self.view.as_ref()) {
            view.window.request_redraw();
        }
    }

    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.view.is_some() {
            return;
        }
        match View::new(event_loop, &self.args) {
            Ok(view) => {
                view.window.request_redraw();
                self.view = Some(view);
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let result = match event {
            WindowEvent::CloseRequested => {
                event_loop.exit();
                Ok(())
            }
            WindowEvent::RedrawRequested => self.redraw(event_loop),
            event => match self.view.as_mut() {
                Some(view) => view.handle_event(&event).map(|quit| {
                    if quit {
                        event_loop.exit();
                    }
                }),
                None => Ok(()),
            },
        };
        if let Err(e) = result {
            self.fail(event_loop, e);
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let Some(view) = self.view.as_mut() else { return };
        view.poll_loader();
        if self.script.is_running() {
            event_loop.set_control_flow(ControlFlow::Poll);
            view.window.request_redraw();
        } else if view.minimized() {
            event_loop.set_control_flow(ControlFlow::Wait);
        } else if view.is_animating() {
            event_loop.set_control_flow(ControlFlow::Poll);
            view.window.request_redraw();
        } else if view.is_loading() {
            // Redraw the progress indicator now and then (new_events), leaving the CPU to the
            // loader in between.
            event_loop.set_control_flow(ControlFlow::WaitUntil(Instant::now() + PROGRESS_INTERVAL));
        } else {
            event_loop.set_control_flow(ControlFlow::Wait);
        }
    }
}
