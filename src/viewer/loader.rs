//! Loading off the render thread: a worker imports glTF files (and uploads them through a
//! `SceneUploader`) and loads and bakes environments, while the window keeps drawing the old
//! scene. A failure comes back as one sentence for the UI; the old scene stays.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Instant;

use anyhow::{Context, Result};

use crate::app::report::describe;
use crate::app::setup::load_environment;
use glint::gpu::Device;
use glint::render::SceneUploader;
use glint::scene::bounds::Aabb;
use glint::scene::pick::Picker;
use glint::{Camera, Environment, GpuScene, Light, Scene};

/// What a dropped file is, by extension.
#[derive(Clone, Debug, PartialEq)]
pub enum Request {
    Scene(PathBuf),
    /// A file path or a built-in name (`studio`, `sky`).
    Environment(String),
}

impl Request {
    pub fn for_path(path: &Path) -> Option<Self> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "gltf" | "glb" => Some(Self::Scene(path.to_path_buf())),
            "hdr" | "exr" => Some(Self::Environment(path.display().to_string())),
            _ => None,
        }
    }

    pub fn describe(&self) -> String {
        match self {
            Self::Scene(path) => format!("loading {}", path.display()),
            Self::Environment(name) => format!("loading and baking {name}"),
        }
    }
}

/// A scene on the GPU plus what the viewer needs of its CPU side.
pub struct LoadedScene {
    pub name: String,
    pub path: Option<PathBuf>,
    pub gpu: GpuScene,
    pub info: String,
    pub picker: Picker,
    pub bounds: Aabb,
    pub cameras: Vec<Camera>,
    pub lights: Vec<Light>,
    /// KHR_materials_variants: which material each mesh draws under each variant.
    pub variants: glint::scene::variants::MaterialVariants,
    /// One line per material that uses KHR material extensions: its name and their values.
    pub materials: Vec<String>,
}

/// What the viewer keeps of a CPU scene before its upload.
pub struct Inspected {
    pub picker: Picker,
    pub bounds: Aabb,
    pub cameras: Vec<Camera>,
    pub lights: Vec<Light>,
    pub variants: glint::scene::variants::MaterialVariants,
    pub materials: Vec<String>,
}

impl LoadedScene {
    /// The CPU-side data of `scene` (before its upload).
    pub fn inspect(scene: &Scene) -> Inspected {
        Inspected {
            picker: Picker::new(scene),
            bounds: scene.bounds(),
            cameras: scene.cameras.clone(),
            lights: scene.lights.clone(),
            variants: scene.variants.clone(),
            materials: crate::app::report::material_extension_lines(&scene.materials),
        }
    }

    /// Draws every instance with its material under `variant` through the live scene.
    pub fn select_variant(&mut self, variant: Option<usize>) -> glint::gpu::Result<()> {
        for handle in self.gpu.instance_handles() {
            let Some(mesh) = self.gpu.instance_mesh(handle) else { continue };
            if let Some(material) =
                self.variants.material(mesh.index(), variant).and_then(|m| self.gpu.material_handle(m))
            {
                self.gpu.set_instance_material(handle, material)?;
            }
        }
        Ok(())
    }
}

pub struct LoadedEnvironment {
    pub name: String,
    pub environment: Arc<Environment>,
    pub cached: bool,
}

pub enum Loaded {
    Scene(Box<LoadedScene>),
    Environment(LoadedEnvironment),
}

pub struct Loader {
    requests: Option<Sender<Request>>,
    results: Receiver<(Result<Loaded, String>, f64)>,
    worker: Option<JoinHandle<()>>,
    /// The request in progress and when it started (for the progress indicator).
    pub busy: Option<(Request, Instant)>,
}

impl Loader {
    pub fn new(device: Arc<Device>, uploader: SceneUploader, cache_dir: Option<PathBuf>) -> Self {
        let (requests, inbox) = channel::<Request>();
        let (outbox, results) = channel();
        let worker = std::thread::Builder::new()
            .name("glint loader".into())
            .spawn(move || {
                for request in inbox {
                    let start = Instant::now();
                    let result = load(&device, &uploader, cache_dir.as_deref(), &request).map_err(|e| format!("{e:#}"));
                    if outbox.send((result, start.elapsed().as_secs_f64() * 1e3)).is_err() {
                        break;
                    }
                }
            })
            .expect("spawning the loader thread");
        Self { requests: Some(requests), results, worker: Some(worker), busy: None }
    }

    /// Queues a load (one at a time; a request while busy waits its turn).
    pub fn request(&mut self, request: Request) {
        if self.busy.is_none() {
            self.busy = Some((request.clone(), Instant::now()));
        }
        if let Some(requests) = &self.requests {
            let _ = requests.send(request);
        }
    }

    /// A finished load, if any: (result, milliseconds).
    pub fn poll(&mut self) -> Option<(Result<Loaded, String>, f64)> {
        let finished = self.results.try_recv().ok()?;
        self.busy = None;
        Some(finished)
    }
}

impl Drop for Loader {
    fn drop(&mut self) {
        // Closing the channel ends the worker after its current load; its GPU objects must be
        // gone before the device is.
        self.requests = None;
        if let Some(worker) = self.worker.take() {
            let _ = worker.join();
        }
    }
}

fn load(device: &Arc<Device>, uploader: &SceneUploader, cache_dir: Option<&Path>, request: &Request) -> Result<Loaded> {
    match request {
        Request::Scene(path) => {
            let image_cache = cache_dir.map(glint::scene::image_cache::ImageCache::new);
            // The decoders keep their priority: an animated scene is redrawn without pause while
            // the next one loads, and decoders at the lowest priority would get ~2 % of a core.
            let images = glint::scene::gltf::ImageOptions { cache: image_cache.as_ref(), low_priority: false };
            let import = glint::scene::gltf::load_with(path, images)?;
            for warning in &import.report.warnings {
                log::warn!("{}: {warning}", path.display());
            }
            let info = describe(path, &import);
            let Inspected { picker, bounds, cameras, lights, variants, materials } =
                LoadedScene::inspect(&import.scene);
            let gpu = uploader
                .upload_consuming(import.scene)
                .with_context(|| format!("'{}': uploading it failed", path.display()))?;
            let name =
                path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
            Ok(Loaded::Scene(Box::new(LoadedScene {
                name,
                path: Some(path.clone()),
                gpu,
                info,
                picker,
                bounds,
                cameras,
                lights,
                variants,
                materials,
            })))
        }
        Request::Environment(name) => {
            let image = load_environment(name)?.context("'none' is not an environment to load")?;
            let (environment, cached) = Environment::load_or_bake(device, &image, cache_dir)
                .with_context(|| format!("'{name}': baking it failed"))?;
            Ok(Loaded::Environment(LoadedEnvironment {
                name: name.clone(),
                environment: Arc::new(environment),
                cached,
            }))
        }
    }
}

/// (name, duration) of each of the scene's animations.
pub fn clips(scene: &glint::GpuScene) -> Vec<(String, f32)> {
    scene.animations.iter().map(|a| (a.name.clone(), a.duration())).collect()
}
