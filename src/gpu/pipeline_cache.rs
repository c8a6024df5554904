//! The device's `VkPipelineCache`, which every pipeline Glint creates goes through, and its
//! contents as bytes to keep between runs: a driver that compiles shaders at pipeline creation
//! (llvmpipe compiles each through LLVM) then skips the work it has done before.

use std::sync::atomic::Ordering;
use std::time::Duration;

use ash::vk;

use super::device::Device;
use super::error::{Error, VkContext};

impl Device {
    /// Milliseconds this device has spent creating pipelines (every `Pipeline::graphics` and
    /// `Pipeline::compute`), for start-up breakdowns: llvmpipe compiles each through LLVM here.
    pub fn pipeline_creation_ms(&self) -> f64 {
        self.pipeline_creation_ns.load(Ordering::Relaxed) as f64 / 1e6
    }

    /// How many pipelines this device has created (`pipeline_creation_ms` is their time).
    pub fn pipelines_created(&self) -> u64 {
        self.pipelines_created.load(Ordering::Relaxed)
    }

    /// Counts one pipeline and its creation time (and logs it at debug level).
    pub(crate) fn record_pipeline_creation(&self, name: &str, elapsed: Duration) {
        self.pipeline_creation_ns.fetch_add(elapsed.as_nanos() as u64, Ordering::Relaxed);
        self.pipelines_created.fetch_add(1, Ordering::Relaxed);
        log::debug!("pipeline '{name}' created in {:.1} ms", elapsed.as_secs_f64() * 1e3);
    }

    /// The driver's `pipelineCacheUUID`, as hex: a stored cache is only worth loading on a
    /// device whose UUID matches (the driver checks it too and ignores a foreign cache).
    pub fn pipeline_cache_key(&self) -> String {
        self.pipeline_cache_uuid.iter().map(|b| format!("{b:02x}")).collect()
    }

    /// What the pipeline cache holds, to be given to `load_pipeline_cache` in a later run.
    pub fn pipeline_cache_data(&self) -> Result<Vec<u8>, Error> {
        // SAFETY: the cache belongs to this device; it is internally synchronized.
        unsafe { self.raw.get_pipeline_cache_data(self.pipeline_cache) }.context("vkGetPipelineCacheData")
    }

    /// Merges bytes from `pipeline_cache_data` (of an earlier run) into the cache. Bytes whose
    /// header (Vulkan 1.3 §10.7.4: header size 32, version ONE, then vendor, device and this
    /// device's `pipelineCacheUUID`) does not fit are refused, since a driver may only be given
    /// data it returned itself.
    pub fn load_pipeline_cache(&self, data: &[u8]) -> Result<(), Error> {
        let word = |i: usize| data.get(4 * i..4 * i + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
        let fits = word(0) == Some(32)
            && word(1) == Some(vk::PipelineCacheHeaderVersion::ONE.as_raw() as u32)
            && word(2) == Some(self.vendor_device[0])
            && word(3) == Some(self.vendor_device[1])
            && data.get(16..32) == Some(&self.pipeline_cache_uuid[..]);
        if !fits {
            return Err(Error::Unsupported("the pipeline cache's header is not this driver's".into()));
        }
        let info = vk::PipelineCacheCreateInfo::default().initial_data(data);
        // SAFETY: valid device; `data` outlives the call; the source cache is destroyed after
        // the merge. vkMergePipelineCaches needs the destination externally synchronized: this
        // runs at start-up, before any pipeline is created (they may be created on several
        // threads later).
        unsafe {
            let loaded = self.raw.create_pipeline_cache(&info, None).context("vkCreatePipelineCache")?;
            let merged =
                self.raw.merge_pipeline_caches(self.pipeline_cache, &[loaded]).context("vkMergePipelineCaches");
            self.raw.destroy_pipeline_cache(loaded, None);
            merged
        }
    }
}
