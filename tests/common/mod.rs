//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod fixtures;
pub mod shadow_scene;
pub mod sphere_oracle;

use std::sync::Arc;

use glint::gpu::{Device, DeviceDesc};

/// A device with the Khronos validation layer on. Without one the test fails, naming what to
/// install: the README's test command runs tools/setup.sh, which installs lavapipe.
pub fn gpu() -> Arc<Device> {
    std::env::set_var("XDG_RUNTIME_DIR", runtime_dir());
    let desc = DeviceDesc { validation: true, preferred_name: std::env::var("GLINT_DEVICE").ok(), display: None };
    Device::new(&desc).unwrap_or_else(|e| panic!("no usable Vulkan device ({e}); tools/setup.sh installs lavapipe"))
}

/// Fails the test if the validation layer reported anything on this device.
pub fn assert_validation_clean(device: &Device) {
    let counters = device.validation_counters();
    assert_eq!(
        (counters.errors(), counters.warnings()),
        (0, 0),
        "the validation layer reported errors/warnings (printed above)"
    );
}

/// A private XDG_RUNTIME_DIR so the Vulkan loader does not complain.
pub fn runtime_dir() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("glint-xdg-{}", unsafe_uid()));
    let _ = std::fs::create_dir_all(&dir);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let _ = std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700));
    }
    dir
}

fn unsafe_uid() -> String {
    std::env::var("USER").unwrap_or_else(|_| "user".into())
}

/// Output directory for test artefacts under target/.
pub fn artefact_dir(test: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    std::fs::create_dir_all(&dir).expect("create artefact dir under target/");
    dir
}

/// A small deterministic PRNG (xorshift64*) so tests need no extra crate.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }
    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The repository's own `assets/`: the sample models, environments and render-fidelity data
/// every test reads (assets/README.md lists their sources and licences). A clone always has it,
/// so no test skips for want of data.
pub fn assets() -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
    assert!(dir.join("models").is_dir(), "{} has no models/: the checkout is incomplete", dir.display());
    dir
}

/// The `glint` binary with the validation layer on (any message exits 3), a private runtime
/// directory, and an IBL cache under target/ named `cache`.
pub fn glint_command(cache: &str) -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_glint"));
    command
        .env("GLINT_VALIDATION", "1")
        .env("XDG_RUNTIME_DIR", runtime_dir())
        .env("XDG_CACHE_HOME", artefact_dir(cache))
        .env_remove("RUST_BACKTRACE");
    command
}

/// A PNG's RGB8 pixels: (width, height, rows top to bottom).
pub fn rgb(path: &std::path::Path) -> (u32, u32, Vec<u8>) {
    let image = image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgb8();
    (image.width(), image.height(), image.into_raw())
}
