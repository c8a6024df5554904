//! The Vulkan instance, the optional Khronos validation layer and its message counter.

use std::ffi::{c_char, c_void, CStr};
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Arc;

use ash::{ext, vk};

use super::error::{Error, Result, VkContext};

const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";

/// Errors and warnings reported by the validation layer (or any debug-utils message of those
/// severities about validation or performance). Tests assert both stay zero.
#[derive(Debug, Default)]
pub struct ValidationCounters {
    errors: AtomicU32,
    warnings: AtomicU32,
}

impl ValidationCounters {
    pub fn errors(&self) -> u32 {
        self.errors.load(Ordering::Relaxed)
    }
    pub fn warnings(&self) -> u32 {
        self.warnings.load(Ordering::Relaxed)
    }
    pub fn total(&self) -> u32 {
        self.errors() + self.warnings()
    }
}

/// Validation errors and warnings reported in this process by any instance, including during
/// instance and device destruction (which per-instance counters cannot be read after).
static MESSAGES_REPORTED: AtomicU32 = AtomicU32::new(0);

pub fn messages_reported() -> u32 {
    MESSAGES_REPORTED.load(Ordering::Relaxed)
}

pub struct Instance {
    /// Keeps the Vulkan loader library loaded for as long as the instance exists.
    pub(crate) entry: ash::Entry,
    pub(crate) raw: ash::Instance,
    debug: Option<(ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
    pub(crate) debug_utils_enabled: bool,
    pub(crate) validation_enabled: bool,
    counters: Arc<ValidationCounters>,
    /// Glint created the instance and destroys it; false for a caller's (`Device::from_raw`).
    owned: bool,
}

impl Instance {
    /// `surface_extensions`: what presenting to a window needs (`ash_window`'s list for the
    /// display); empty for headless use.
    pub fn new(validation: bool, surface_extensions: &[*const c_char]) -> Result<Self> {
        // SAFETY: loading the system Vulkan loader; the Entry outlives every object made from it
        // because Instance keeps it.
        let entry = unsafe { ash::Entry::load() }.map_err(|e| Error::Loader(e.to_string()))?;

        // SAFETY: plain enumeration calls on a valid entry.
        let layers =
            unsafe { entry.enumerate_instance_layer_properties() }.context("vkEnumerateInstanceLayerProperties")?;
        let has_layer = |name: &CStr| layers.iter().any(|l| l.layer_name_as_c_str() == Ok(name));
        if validation && !has_layer(VALIDATION_LAYER) {
            return Err(Error::ValidationLayerMissing);
        }
        // SAFETY: as above.
        let extensions = unsafe { entry.enumerate_instance_extension_properties(None) }
            .context("vkEnumerateInstanceExtensionProperties")?;
        let debug_utils_enabled =
            validation || extensions.iter().any(|e| e.extension_name_as_c_str() == Ok(ext::debug_utils::NAME));

        let app_info = vk::ApplicationInfo::default()
            .application_name(c"glint")
            .engine_name(c"glint")
            .api_version(vk::API_VERSION_1_3);
        let layer_names: Vec<*const c_char> = if validation { vec![VALIDATION_LAYER.as_ptr()] } else { vec![] };
        let mut extension_names: Vec<*const c_char> =
            if debug_utils_enabled { vec![ext::debug_utils::NAME.as_ptr()] } else { vec![] };
        extension_names.extend_from_slice(surface_extensions);

        let counters = Arc::new(ValidationCounters::default());
        let mut messenger_info = messenger_info(&counters);

        let mut create_info = vk::InstanceCreateInfo::default()
            .application_info(&app_info)
            .enabled_layer_names(&layer_names)
            .enabled_extension_names(&extension_names);
        if validation {
            // Also catches messages emitted during vkCreateInstance / vkDestroyInstance.
            create_info = create_info.push_next(&mut messenger_info);
        }
        // SAFETY: every pointer in create_info refers to locals that live across the call.
        let raw = match unsafe { entry.create_instance(&create_info, None) } {
            Ok(raw) => raw,
            // The loader's answer when no driver (ICD) is installed at all.
            Err(vk::Result::ERROR_INCOMPATIBLE_DRIVER) => return Err(Error::NoSuitableDevice),
            Err(result) => return Err(Error::from_vk("vkCreateInstance", result)),
        };

        let debug = if validation {
            let loader = ext::debug_utils::Instance::new(&entry, &raw);
            // SAFETY: the callback's user data points into `counters`, which this Instance owns
            // and drops only after destroying the messenger.
            let messenger = unsafe { loader.create_debug_utils_messenger(&messenger_info, None) }
                .context("vkCreateDebugUtilsMessengerEXT")?;
            Some((loader, messenger))
        } else {
            None
        };
        Ok(Self { entry, raw, debug, debug_utils_enabled, validation_enabled: validation, counters, owned: true })
    }

    /// Wraps a caller's instance, which Glint never destroys. With `debug_utils` (the caller
    /// enabled VK_EXT_debug_utils) Glint names its objects, and with `count_messages` it
    /// registers its own messenger to count validation errors and warnings, removed on drop.
    ///
    /// # Safety
    /// `raw` was created from `entry` and outlives this value; `debug_utils` is true only if
    /// VK_EXT_debug_utils is enabled on it.
    pub unsafe fn from_raw(
        entry: ash::Entry,
        raw: ash::Instance,
        debug_utils: bool,
        count_messages: bool,
    ) -> Result<Self> {
        let counters = Arc::new(ValidationCounters::default());
        let debug = if debug_utils && count_messages {
            let info = messenger_info(&counters);
            let loader = ext::debug_utils::Instance::new(&entry, &raw);
            // SAFETY: as in `new`: the user data points into `counters`, dropped after the
            // messenger is destroyed.
            let messenger = unsafe { loader.create_debug_utils_messenger(&info, None) }
                .context("vkCreateDebugUtilsMessengerEXT")?;
            Some((loader, messenger))
        } else {
            None
        };
        let validation_enabled = debug.is_some();
        Ok(Self { entry, raw, debug, debug_utils_enabled: debug_utils, validation_enabled, counters, owned: false })
    }

    pub fn validation_counters(&self) -> &Arc<ValidationCounters> {
        &self.counters
    }
}

/// Warnings and errors of every type, counted into `counters` by `debug_callback`.
fn messenger_info(counters: &Arc<ValidationCounters>) -> vk::DebugUtilsMessengerCreateInfoEXT<'static> {
    vk::DebugUtilsMessengerCreateInfoEXT::default()
        .message_severity(vk::DebugUtilsMessageSeverityFlagsEXT::WARNING | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR)
        .message_type(
            vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
        )
        .pfn_user_callback(Some(debug_callback))
        .user_data(Arc::as_ptr(counters) as *mut c_void)
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the Device (which owns this Instance as its last field) has destroyed every
        // child object before this runs; a caller's instance is left to the caller.
        unsafe {
            if let Some((loader, messenger)) = self.debug.take() {
                loader.destroy_debug_utils_messenger(messenger, None);
            }
            if self.owned {
                self.raw.destroy_instance(None);
            }
        }
    }
}

unsafe extern "system" fn debug_callback(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    kind: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user_data: *mut c_void,
) -> vk::Bool32 {
    // SAFETY: the layer passes a valid callback-data struct for the duration of the call, and
    // user_data is the ValidationCounters pointer registered above.
    let (message, counters) = unsafe {
        let message = if data.is_null() || (*data).p_message.is_null() {
            "(no message)".into()
        } else {
            CStr::from_ptr((*data).p_message).to_string_lossy()
        };
        (message, &*(user_data as *const ValidationCounters))
    };
    let counted =
        kind.intersects(vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE);
    if counted {
        MESSAGES_REPORTED.fetch_add(1, Ordering::Relaxed);
    }
    if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::ERROR) {
        if counted {
            counters.errors.fetch_add(1, Ordering::Relaxed);
        }
    } else if counted {
        counters.warnings.fetch_add(1, Ordering::Relaxed);
    }
    // Printed unconditionally (not through `log`) so that a failing test always shows why.
    eprintln!("vulkan {severity:?} {kind:?}: {message}");
    vk::FALSE
}
