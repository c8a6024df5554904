//! The program's side of the device: the environment variables that choose it, and the
//! install hints printed with the errors that need one (the library's errors carry neither).

use glint::gpu::{DeviceDesc, Error};

/// `GLINT_VALIDATION=1` turns the validation layer on, `GLINT_DEVICE=<substring>` picks a device.
pub fn desc_from_env() -> DeviceDesc {
    DeviceDesc {
        validation: std::env::var("GLINT_VALIDATION").is_ok_and(|v| v == "1" || v.eq_ignore_ascii_case("true")),
        preferred_name: std::env::var("GLINT_DEVICE").ok().filter(|s| !s.is_empty()),
        display: None,
    }
}

/// What to do about `error` on Debian/Ubuntu, if anything can be installed or set.
pub fn hint(error: &Error) -> Option<&'static str> {
    match error {
        Error::Loader(_) => Some("install it with `apt-get install libvulkan1 mesa-vulkan-drivers`"),
        Error::NoSuitableDevice => {
            Some("install Mesa lavapipe for a CPU device with `apt-get install mesa-vulkan-drivers`")
        }
        Error::ValidationLayerMissing => {
            Some("GLINT_VALIDATION=1 needs it: install it with `apt-get install vulkan-validationlayers`")
        }
        Error::DeviceNotFound { .. } => Some("GLINT_DEVICE names the device to use; unset it for the default"),
        _ => None,
    }
}
