//! The logical device: physical-device choice, the queue, memory, the submission timeline and
//! deferred deletion. Every typed owner in `gpu/` holds an `Arc<Device>`, so the device is
//! destroyed only after the last of them.

use std::mem::ManuallyDrop;
use std::sync::atomic::{AtomicI64, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

use ash::{ext, vk};
use gpu_allocator::vulkan::{Allocator, AllocatorCreateDesc};

use super::deletion::{DeletionQueue, Garbage};
pub use super::device_info::DeviceInfo;
use super::error::{Error, Result, VkContext};
use super::features;
use super::instance::{Instance, ValidationCounters};

/// How to pick and set up the device.
#[derive(Clone, Debug, Default)]
pub struct DeviceDesc {
    /// Enable VK_LAYER_KHRONOS_validation and count its messages.
    pub validation: bool,
    /// Case-insensitive substring of the device name to prefer over the default ranking.
    pub preferred_name: Option<String>,
    /// The window system to present to (the viewer): enables its surface extensions and
    /// VK_KHR_swapchain. `None` for headless rendering.
    pub display: Option<raw_window_handle::RawDisplayHandle>,
}

/// Object kinds with live counters (wgpu-hal's `counters`), checked at device destruction.
#[derive(Clone, Copy, Debug)]
pub(crate) enum ObjectKind {
    Buffer,
    Image,
    ImageView,
    Sampler,
    Pipeline,
    PipelineLayout,
    DescriptorSetLayout,
    DescriptorPool,
    CommandPool,
    QueryPool,
}
const OBJECT_KINDS: usize = 10;

/// The logical device with its one graphics+compute queue, memory allocator, submission timeline and deletion
/// queue, shared as `Arc<Device>`. Dropping the last `Arc` waits for the GPU (for Glint's own submissions only on
/// a caller's device), destroys the remaining garbage and, if Glint created it, the device.
pub struct Device {
    pub(crate) raw: ash::Device,
    physical: vk::PhysicalDevice,
    pub(crate) queue_family: u32,
    queue: Mutex<vk::Queue>,
    allocator: ManuallyDrop<Mutex<Allocator>>,
    /// Signalled with 1, 2, 3, … by successive submissions.
    timeline: vk::Semaphore,
    last_submitted: AtomicU64,
    deletion: Mutex<DeletionQueue>,
    debug_utils: Option<ext::debug_utils::Device>,
    live: [AtomicI64; OBJECT_KINDS],
    /// What the renderer needs to know about the device, queried when it was set up.
    pub info: DeviceInfo,
    /// Glint created the logical device (`new`) and destroys it; false for `from_raw`.
    owned: bool,
    /// Every pipeline Glint creates goes through it (see `pipeline_cache.rs`).
    pub(crate) pipeline_cache: vk::PipelineCache,
    /// `VkPhysicalDeviceProperties::pipelineCacheUUID`: which driver build a cache is for.
    pub(crate) pipeline_cache_uuid: [u8; 16],
    /// `vendorID` and `deviceID`, which a pipeline cache's header also names.
    pub(crate) vendor_device: [u32; 2],
    /// Nanoseconds spent in pipeline creation so far (`pipeline_creation_ms`).
    pub(crate) pipeline_creation_ns: AtomicU64,
    /// Pipelines created so far (`pipelines_created`).
    pub(crate) pipelines_created: AtomicU64,
    // Last: dropped after the logical device is destroyed in Drop.
    pub(crate) instance: Instance,
}

/// A logical device and what Glint needs to know about it (`Device::assemble`).
pub(super) struct DeviceParts {
    pub raw: ash::Device,
    pub physical: vk::PhysicalDevice,
    pub queue_family: u32,
    pub queue: vk::Queue,
    pub name: String,
    pub device_type: vk::PhysicalDeviceType,
    pub sampler_anisotropy: bool,
    /// shaderStorageImageExtendedFormats is on and R8 / R8G8 images are storable
    /// (`DeviceInfo::packed_storage`).
    pub packed_storage: bool,
    pub owned: bool,
}

struct Candidate {
    physical: vk::PhysicalDevice,
    name: String,
    device_type: vk::PhysicalDeviceType,
    queue_family: u32,
}

impl Device {
    /// Creates an instance and a logical device on the highest-ranked (or `desc.preferred_name`) Vulkan 1.3 device.
    /// Its setup errors are `Error::Loader`, `ValidationLayerMissing`, `NoSuitableDevice` and `DeviceNotFound`.
    pub fn new(desc: &DeviceDesc) -> Result<Arc<Self>> {
        let surface_extensions = match desc.display {
            Some(display) => ash_window::enumerate_required_extensions(display)
                .map_err(|result| Error::Vulkan { context: "the window system's Vulkan surface extensions", result })?,
            None => &[],
        };
        let instance = Instance::new(desc.validation, surface_extensions)?;
        let candidate = choose_physical_device(&instance, desc.preferred_name.as_deref())?;
        let physical = candidate.physical;

        let priorities = [1.0f32];
        let queue_infos = [vk::DeviceQueueCreateInfo::default()
            .queue_family_index(candidate.queue_family)
            .queue_priorities(&priorities)];
        let packed_storage = features::supports_packed_storage(&instance, physical);
        let features = vk::PhysicalDeviceFeatures::default()
            .sampler_anisotropy(features::supports_anisotropy(&instance, physical))
            .shader_storage_image_extended_formats(packed_storage);
        // separateDepthStencilLayouts: the depth-only layouts (DEPTH_ATTACHMENT_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL).
        let mut features12 =
            vk::PhysicalDeviceVulkan12Features::default().timeline_semaphore(true).separate_depth_stencil_layouts(true);
        // maintenance4: glslang emits LocalSizeId for SPIR-V 1.6 compute shaders (SETUP.md).
        let mut features13 = vk::PhysicalDeviceVulkan13Features::default()
            .dynamic_rendering(true)
            .synchronization2(true)
            .maintenance4(true);
        let device_extensions = if desc.display.is_some() { vec![ash::khr::swapchain::NAME.as_ptr()] } else { vec![] };
        let create_info = vk::DeviceCreateInfo::default()
            .queue_create_infos(&queue_infos)
            .enabled_extension_names(&device_extensions)
            .enabled_features(&features)
            .push_next(&mut features12)
            .push_next(&mut features13);
        // SAFETY: physical comes from this instance; create_info points at live locals.
        let raw = unsafe { instance.raw.create_device(physical, &create_info, None) }.context("vkCreateDevice")?;
        // SAFETY: family/index 0 were requested above.
        let queue = unsafe { raw.get_device_queue(candidate.queue_family, 0) };
        let parts = DeviceParts {
            raw,
            physical,
            queue_family: candidate.queue_family,
            queue,
            name: candidate.name,
            device_type: candidate.device_type,
            sampler_anisotropy: features.sampler_anisotropy == vk::TRUE,
            packed_storage,
            owned: true,
        };
        // SAFETY: the device was just created from this instance with the features Glint needs.
        unsafe { Self::assemble(instance, parts) }
    }

    /// The allocator, timeline and info around a created (or the caller's) logical device.
    ///
    /// # Safety
    /// `parts.raw` was created from `instance` on `parts.physical` with timelineSemaphore,
    /// dynamicRendering, synchronization2 and maintenance4 enabled, and `parts.queue` belongs to
    /// `parts.queue_family` of it.
    pub(super) unsafe fn assemble(instance: Instance, parts: DeviceParts) -> Result<Arc<Self>> {
        let DeviceParts {
            raw,
            physical,
            queue_family,
            queue,
            name,
            device_type,
            sampler_anisotropy,
            packed_storage,
            owned,
        } = parts;
        let allocator = Allocator::new(&AllocatorCreateDesc {
            instance: instance.raw.clone(),
            device: raw.clone(),
            physical_device: physical,
            debug_settings: Default::default(),
            buffer_device_address: false,
            allocation_sizes: Default::default(),
        })
        .map_err(|source| Error::Allocation { name: "allocator".into(), source })?;

        let mut timeline_info =
            vk::SemaphoreTypeCreateInfo::default().semaphore_type(vk::SemaphoreType::TIMELINE).initial_value(0);
        let semaphore_info = vk::SemaphoreCreateInfo::default().push_next(&mut timeline_info);
        // SAFETY: valid device.
        let timeline = unsafe { raw.create_semaphore(&semaphore_info, None) }.context("vkCreateSemaphore")?;

        // SAFETY: plain property queries on a valid physical device.
        let properties = unsafe { instance.raw.get_physical_device_properties(physical) };
        let families = unsafe { instance.raw.get_physical_device_queue_family_properties(physical) };
        let limits = properties.limits;
        let info = DeviceInfo {
            name,
            device_type,
            timestamp_period_ns: limits.timestamp_period,
            timestamps_supported: families.get(queue_family as usize).is_some_and(|f| f.timestamp_valid_bits > 0),
            max_image_dimension_2d: limits.max_image_dimension2_d,
            color_sample_counts: limits.framebuffer_color_sample_counts & limits.framebuffer_depth_sample_counts,
            min_uniform_offset_alignment: limits.min_uniform_buffer_offset_alignment,
            min_storage_offset_alignment: limits.min_storage_buffer_offset_alignment,
            max_uniform_buffer_range: limits.max_uniform_buffer_range,
            packed_storage,
            max_anisotropy: if sampler_anisotropy { limits.max_sampler_anisotropy as u32 } else { 0 },
        };
        let debug_utils = instance.debug_utils_enabled.then(|| ext::debug_utils::Device::new(&instance.raw, &raw));
        // SAFETY: valid device; an empty cache.
        let pipeline_cache = unsafe { raw.create_pipeline_cache(&vk::PipelineCacheCreateInfo::default(), None) }
            .context("vkCreatePipelineCache")?;
        log::info!("using Vulkan device '{}' ({:?})", info.name, info.device_type);

        let device = Arc::new(Self {
            raw,
            physical,
            queue_family,
            queue: Mutex::new(queue),
            allocator: ManuallyDrop::new(Mutex::new(allocator)),
            timeline,
            last_submitted: AtomicU64::new(0),
            deletion: Mutex::new(DeletionQueue::default()),
            debug_utils,
            live: Default::default(),
            info,
            owned,
            pipeline_cache,
            pipeline_cache_uuid: properties.pipeline_cache_uuid,
            vendor_device: [properties.vendor_id, properties.device_id],
            pipeline_creation_ns: AtomicU64::new(0),
            pipelines_created: AtomicU64::new(0),
            instance,
        });
        device.set_name(device.timeline, "submission timeline");
        device.set_name(queue, "main queue");
        Ok(device)
    }

    /// Whether validation messages are counted: `DeviceDesc::validation`, or for a caller's device
    /// `ExternalDevice::count_validation_messages` with `debug_utils`.
    pub fn validation_enabled(&self) -> bool {
        self.instance.validation_enabled
    }

    /// Validation-layer errors and warnings seen so far (zero when validation is off).
    pub fn validation_counters(&self) -> &Arc<ValidationCounters> {
        self.instance.validation_counters()
    }

    pub(crate) fn allocator(&self) -> MutexGuard<'_, Allocator> {
        self.allocator.lock().expect("allocator mutex is never poisoned: no code panics while holding it")
    }

    /// Gives a Vulkan object a debug-utils name (visible in validation messages and tools).
    pub fn set_name<H: vk::Handle>(&self, handle: H, name: &str) {
        if let Some(debug_utils) = &self.debug_utils {
            let name = std::ffi::CString::new(name.replace('\0', " ")).expect("NULs were replaced");
            let info = vk::DebugUtilsObjectNameInfoEXT::default().object_handle(handle).object_name(&name);
            // SAFETY: handle belongs to this device; naming has no synchronization requirement
            // beyond external sync of the object, which callers hold (they just created it).
            if let Err(e) = unsafe { debug_utils.set_debug_utils_object_name(&info) } {
                log::debug!("naming {name:?} failed: {e}");
            }
        }
    }

    /// Submits command buffers; signals the timeline with a new value, which is returned.
    pub fn submit(
        &self,
        command_buffers: &[vk::CommandBuffer],
        waits: &[vk::SemaphoreSubmitInfo<'_>],
        signals: &[vk::SemaphoreSubmitInfo<'_>],
    ) -> Result<u64> {
        let queue = self.queue.lock().expect("queue mutex is never poisoned");
        let value = self.last_submitted.load(Ordering::Acquire) + 1;
        let cmd_infos: Vec<_> =
            command_buffers.iter().map(|&cb| vk::CommandBufferSubmitInfo::default().command_buffer(cb)).collect();
        let mut all_signals = signals.to_vec();
        all_signals.push(
            vk::SemaphoreSubmitInfo::default()
                .semaphore(self.timeline)
                .value(value)
                .stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS),
        );
        let submit = vk::SubmitInfo2::default()
            .command_buffer_infos(&cmd_infos)
            .wait_semaphore_infos(waits)
            .signal_semaphore_infos(&all_signals);
        // SAFETY: the queue is externally synchronized by the mutex; the command buffers are
        // fully recorded and their resources are kept alive by the deletion queue.
        unsafe { self.raw.queue_submit2(*queue, &[submit], vk::Fence::null()) }.context("vkQueueSubmit2")?;
        self.last_submitted.store(value, Ordering::Release);
        drop(queue);
        self.collect_garbage();
        Ok(value)
    }

    /// The queue, for presentation (the viewer) — locked for the duration of the closure.
    pub fn with_queue<R>(&self, f: impl FnOnce(vk::Queue) -> R) -> R {
        f(*self.queue.lock().expect("queue mutex is never poisoned"))
    }

    /// The timeline value of the latest submission (0 before the first); `wait_for` it to wait for all work.
    pub fn last_submitted(&self) -> u64 {
        self.last_submitted.load(Ordering::Acquire)
    }

    /// The timeline value the GPU has reached: every submission with a value up to it has finished.
    pub fn completed_value(&self) -> Result<u64> {
        // SAFETY: timeline is a valid timeline semaphore of this device.
        unsafe { self.raw.get_semaphore_counter_value(self.timeline) }.context("vkGetSemaphoreCounterValue")
    }

    /// Blocks until the GPU has finished the submission that returned `value`.
    pub fn wait_for(&self, value: u64) -> Result<()> {
        if value == 0 {
            return Ok(());
        }
        let semaphores = [self.timeline];
        let values = [value];
        let info = vk::SemaphoreWaitInfo::default().semaphores(&semaphores).values(&values);
        // SAFETY: valid semaphore; u64::MAX timeout waits for completion or device loss.
        unsafe { self.raw.wait_semaphores(&info, u64::MAX) }.context("vkWaitSemaphores")?;
        self.collect_garbage();
        Ok(())
    }

    fn wait_timeline_idle(&self) -> std::result::Result<(), vk::Result> {
        let semaphores = [self.timeline];
        let values = [self.last_submitted()];
        let info = vk::SemaphoreWaitInfo::default().semaphores(&semaphores).values(&values);
        // SAFETY: valid timeline semaphore of this device.
        unsafe { self.raw.wait_semaphores(&info, u64::MAX) }
    }

    /// Waits for everything submitted so far.
    pub fn wait_for_all(&self) -> Result<()> {
        self.wait_for(self.last_submitted())
    }

    /// Queues a dropped object for destruction once the last submission has completed.
    pub(crate) fn defer_destroy(&self, kind: ObjectKind, garbage: Garbage) {
        self.live[kind as usize].fetch_sub(1, Ordering::Relaxed);
        let tag = self.last_submitted();
        self.deletion.lock().expect("deletion mutex is never poisoned").push(tag, garbage);
    }

    /// Like `defer_destroy`, for parts of an owner that are not counted separately.
    pub(crate) fn defer_destroy_uncounted(&self, garbage: Garbage) {
        let tag = self.last_submitted();
        self.deletion.lock().expect("deletion mutex is never poisoned").push(tag, garbage);
    }

    pub(crate) fn count_created(&self, kind: ObjectKind) {
        self.live[kind as usize].fetch_add(1, Ordering::Relaxed);
    }

    /// Objects with a live owner, all kinds together (wgpu-hal-style leak counters).
    pub fn live_objects(&self) -> i64 {
        self.live.iter().map(|c| c.load(Ordering::Relaxed)).sum()
    }

    /// Destroys garbage whose submissions have completed.
    pub fn collect_garbage(&self) {
        let Ok(completed) = self.completed_value() else {
            return;
        };
        let ready = self.deletion.lock().expect("deletion mutex is never poisoned").take_completed(completed);
        if ready.is_empty() {
            return;
        }
        let mut allocator = self.allocator();
        for garbage in ready {
            // SAFETY: the timeline passed the value the object was tagged with.
            unsafe { garbage.destroy(&self.raw, &mut allocator) };
        }
    }

    /// The ash device and instance, for third-party Vulkan crates that record into our command
    /// buffers (egui-ash-renderer in the viewer). Objects they create are theirs to destroy.
    pub fn ash_device(&self) -> &ash::Device {
        &self.raw
    }

    /// The ash instance the device was created from, for the same uses as `ash_device`; never destroy it.
    pub fn ash_instance(&self) -> &ash::Instance {
        &self.instance.raw
    }

    /// The queue family Glint submits to (command pools for `Renderer::record` come from it).
    pub fn queue_family(&self) -> u32 {
        self.queue_family
    }

    /// The physical device (for surface and format queries).
    pub fn physical_device(&self) -> vk::PhysicalDevice {
        self.physical
    }

    /// Dropped objects still waiting for the GPU.
    pub fn pending_deletions(&self) -> usize {
        self.deletion.lock().expect("deletion mutex is never poisoned").len()
    }
}

impl Drop for Device {
    fn drop(&mut self) {
        // Shutdown is one of the two places device_wait_idle is allowed (STYLE.md §2.3); a
        // caller's device may be busy with the caller's own work, so only Glint's submissions
        // are waited for there.
        // SAFETY: no other thread can use the device through Glint: this is the last Arc.
        unsafe {
            let idle = if self.owned { self.raw.device_wait_idle() } else { self.wait_timeline_idle() };
            if let Err(e) = idle {
                log::error!("waiting for the GPU at shutdown failed: {e}");
            }
            let garbage = self.deletion.get_mut().map(|q| q.take_all()).unwrap_or_default();
            let allocator = self.allocator.get_mut().expect("allocator mutex is never poisoned");
            for g in garbage {
                g.destroy(&self.raw, allocator);
            }
            let leaked = self.live_objects();
            if leaked != 0 {
                log::error!("{leaked} GPU objects are still alive at device destruction");
            }
            ManuallyDrop::drop(&mut self.allocator);
            self.raw.destroy_pipeline_cache(self.pipeline_cache, None);
            self.raw.destroy_semaphore(self.timeline, None);
            if self.owned {
                self.raw.destroy_device(None);
            }
        }
    }
}

/// Rank: discrete > integrated > virtual > CPU; `DeviceDesc::preferred_name` overrides.
fn choose_physical_device(instance: &Instance, preferred: Option<&str>) -> Result<Candidate> {
    // SAFETY: plain enumeration on a valid instance.
    let physicals = unsafe { instance.raw.enumerate_physical_devices() }.unwrap_or_default();
    let mut candidates: Vec<Candidate> = physicals.into_iter().filter_map(|p| usable(instance, p)).collect();
    if candidates.is_empty() {
        return Err(Error::NoSuitableDevice);
    }
    if let Some(wanted) = preferred {
        let needle = wanted.to_lowercase();
        return match candidates.iter().position(|c| c.name.to_lowercase().contains(&needle)) {
            Some(i) => Ok(candidates.swap_remove(i)),
            None => Err(Error::DeviceNotFound {
                wanted: wanted.to_string(),
                available: candidates.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", "),
            }),
        };
    }
    let rank = |t: vk::PhysicalDeviceType| match t {
        vk::PhysicalDeviceType::DISCRETE_GPU => 0,
        vk::PhysicalDeviceType::INTEGRATED_GPU => 1,
        vk::PhysicalDeviceType::VIRTUAL_GPU => 2,
        vk::PhysicalDeviceType::CPU => 3,
        _ => 4,
    };
    candidates.sort_by_key(|c| rank(c.device_type));
    Ok(candidates.swap_remove(0))
}

fn usable(instance: &Instance, physical: vk::PhysicalDevice) -> Option<Candidate> {
    // SAFETY: plain queries on an enumerated physical device.
    let properties = unsafe { instance.raw.get_physical_device_properties(physical) };
    let name = properties.device_name_as_c_str().unwrap_or(c"unknown").to_string_lossy().into_owned();
    if properties.api_version < vk::API_VERSION_1_3 {
        log::info!("skipping '{name}': Vulkan {} < 1.3", vk::api_version_minor(properties.api_version));
        return None;
    }
    let mut f12 = vk::PhysicalDeviceVulkan12Features::default();
    let mut f13 = vk::PhysicalDeviceVulkan13Features::default();
    let mut features = vk::PhysicalDeviceFeatures2::default().push_next(&mut f12).push_next(&mut f13);
    // SAFETY: the chain points at live locals.
    unsafe { instance.raw.get_physical_device_features2(physical, &mut features) };
    let required = [
        f12.timeline_semaphore,
        f12.separate_depth_stencil_layouts,
        f13.dynamic_rendering,
        f13.synchronization2,
        f13.maintenance4,
    ];
    if required.contains(&0) {
        log::info!("skipping '{name}': missing a required Vulkan 1.2/1.3 feature");
        return None;
    }
    // SAFETY: plain query.
    let families = unsafe { instance.raw.get_physical_device_queue_family_properties(physical) };
    let queue_family =
        families.iter().position(|f| f.queue_flags.contains(vk::QueueFlags::GRAPHICS | vk::QueueFlags::COMPUTE))?
            as u32;
    Some(Candidate { physical, name, device_type: properties.device_type, queue_family })
}
