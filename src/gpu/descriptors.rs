//! Descriptor-set layouts, pools and writes.

use std::sync::Arc;

use ash::vk;

use super::buffer::Buffer;
use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Result, VkContext};
use super::image::{Image, ImageView};
use super::sampler::Sampler;

pub struct DescriptorSetLayout {
    pub(crate) raw: vk::DescriptorSetLayout,
    device: Arc<Device>,
}

impl DescriptorSetLayout {
    /// `bindings`: (binding number, descriptor type, shader stages), one descriptor each.
    pub fn new(
        device: &Arc<Device>,
        bindings: &[(u32, vk::DescriptorType, vk::ShaderStageFlags)],
        name: &str,
    ) -> Result<Self> {
        let bindings: Vec<_> = bindings
            .iter()
            .map(|&(binding, ty, stages)| {
                vk::DescriptorSetLayoutBinding::default()
                    .binding(binding)
                    .descriptor_type(ty)
                    .descriptor_count(1)
                    .stage_flags(stages)
            })
            .collect();
        let info = vk::DescriptorSetLayoutCreateInfo::default().bindings(&bindings);
        // SAFETY: valid device and create info.
        let raw =
            unsafe { device.raw.create_descriptor_set_layout(&info, None) }.context("vkCreateDescriptorSetLayout")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::DescriptorSetLayout);
        Ok(Self { raw, device: device.clone() })
    }

    pub fn raw(&self) -> vk::DescriptorSetLayout {
        self.raw
    }
}

impl Drop for DescriptorSetLayout {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::DescriptorSetLayout, Garbage::DescriptorSetLayout(self.raw));
    }
}

/// A pool sets are allocated from; `reset` frees them all at once (per-frame transient sets).
pub struct DescriptorPool {
    pub(crate) raw: vk::DescriptorPool,
    device: Arc<Device>,
}

impl DescriptorPool {
    pub fn new(device: &Arc<Device>, max_sets: u32, sizes: &[(vk::DescriptorType, u32)], name: &str) -> Result<Self> {
        let sizes: Vec<_> =
            sizes.iter().map(|&(ty, count)| vk::DescriptorPoolSize { ty, descriptor_count: count }).collect();
        let info = vk::DescriptorPoolCreateInfo::default().max_sets(max_sets).pool_sizes(&sizes);
        // SAFETY: valid device and create info.
        let raw = unsafe { device.raw.create_descriptor_pool(&info, None) }.context("vkCreateDescriptorPool")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::DescriptorPool);
        Ok(Self { raw, device: device.clone() })
    }

    pub fn allocate(&self, layout: &DescriptorSetLayout, name: &str) -> Result<vk::DescriptorSet> {
        let layouts = [layout.raw];
        let info = vk::DescriptorSetAllocateInfo::default().descriptor_pool(self.raw).set_layouts(&layouts);
        // SAFETY: pool and layout belong to this device; the pool is externally synchronized by
        // its single owner (&self of a non-Sync use pattern: one FrameSlot or one GpuScene).
        let set = unsafe { self.device.raw.allocate_descriptor_sets(&info) }.context("vkAllocateDescriptorSets")?[0];
        self.device.set_name(set, name);
        Ok(set)
    }

    /// Frees every set allocated from the pool.
    ///
    /// # Safety
    /// No pending GPU work may use the pool's sets.
    pub unsafe fn reset(&self) -> Result<()> {
        // SAFETY: guaranteed by the caller.
        unsafe { self.device.raw.reset_descriptor_pool(self.raw, vk::DescriptorPoolResetFlags::empty()) }
            .context("vkResetDescriptorPool")
    }
}

impl Drop for DescriptorPool {
    fn drop(&mut self) {
        self.device.defer_destroy(ObjectKind::DescriptorPool, Garbage::DescriptorPool(self.raw));
    }
}

/// Long-lived sets of one layout, from pools of `chunk` sets each: a pool is added when the
/// last one is full, so a live scene can add materials without knowing their number up front.
/// Sets are freed with their pools.
pub struct GrowingDescriptorPool {
    pools: Vec<DescriptorPool>,
    left_in_last: u32,
    chunk: u32,
    /// Descriptors of each type in one set.
    per_set: Vec<(vk::DescriptorType, u32)>,
    name: String,
    device: Arc<Device>,
}

impl GrowingDescriptorPool {
    pub fn new(device: &Arc<Device>, chunk: u32, per_set: &[(vk::DescriptorType, u32)], name: &str) -> Self {
        Self {
            pools: Vec::new(),
            left_in_last: 0,
            chunk: chunk.max(1),
            per_set: per_set.to_vec(),
            name: name.to_owned(),
            device: device.clone(),
        }
    }

    /// Makes room for `count` more sets in one pool (a batch of materials: one pool, not many).
    pub fn reserve(&mut self, count: u32) -> Result<()> {
        if count > self.left_in_last {
            self.add_pool(count.max(self.chunk))?;
        }
        Ok(())
    }

    pub fn allocate(&mut self, layout: &DescriptorSetLayout, name: &str) -> Result<vk::DescriptorSet> {
        if self.left_in_last == 0 {
            self.add_pool(self.chunk)?;
        }
        let set = self.pools.last().expect("a pool was added above").allocate(layout, name)?;
        self.left_in_last -= 1;
        Ok(set)
    }

    fn add_pool(&mut self, sets: u32) -> Result<()> {
        let sizes: Vec<_> = self.per_set.iter().map(|&(ty, n)| (ty, n * sets)).collect();
        let name = format!("{} {}", self.name, self.pools.len());
        self.pools.push(DescriptorPool::new(&self.device, sets, &sizes, &name)?);
        self.left_in_last = sets;
        Ok(())
    }
}

/// One write into a descriptor set.
pub enum DescriptorWrite<'a> {
    UniformBuffer {
        binding: u32,
        buffer: &'a Buffer,
        offset: u64,
        range: u64,
    },
    /// A UNIFORM_BUFFER_DYNAMIC binding: `offset` is the base the bind's dynamic offset adds to.
    DynamicUniformBuffer {
        binding: u32,
        buffer: &'a Buffer,
        offset: u64,
        range: u64,
    },
    StorageBuffer {
        binding: u32,
        buffer: &'a Buffer,
        offset: u64,
        range: u64,
    },
    SampledImage {
        binding: u32,
        image: &'a Image,
        sampler: &'a Sampler,
    },
    /// A depth image sampled while it is a read-only depth attachment (`DEPTH_READ_ONLY_OPTIMAL`).
    SampledReadOnlyDepth {
        binding: u32,
        image: &'a Image,
        sampler: &'a Sampler,
    },
    SampledView {
        binding: u32,
        view: &'a ImageView,
        sampler: &'a Sampler,
    },
    StorageView {
        binding: u32,
        view: &'a ImageView,
    },
}

pub fn write_descriptors(device: &Device, set: vk::DescriptorSet, writes: &[DescriptorWrite<'_>]) {
    let buffer_infos: Vec<_> = writes
        .iter()
        .map(|w| match w {
            DescriptorWrite::UniformBuffer { buffer, offset, range, .. }
            | DescriptorWrite::DynamicUniformBuffer { buffer, offset, range, .. }
            | DescriptorWrite::StorageBuffer { buffer, offset, range, .. } => {
                vk::DescriptorBufferInfo { buffer: buffer.raw, offset: *offset, range: *range }
            }
            _ => vk::DescriptorBufferInfo::default(),
        })
        .collect();
    let image_infos: Vec<_> = writes
        .iter()
        .map(|w| match w {
            DescriptorWrite::SampledImage { image, sampler, .. } => vk::DescriptorImageInfo {
                sampler: sampler.raw,
                image_view: image.view,
                image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
            },
            DescriptorWrite::SampledReadOnlyDepth { image, sampler, .. } => vk::DescriptorImageInfo {
                sampler: sampler.raw,
                image_view: image.view,
                image_layout: vk::ImageLayout::DEPTH_READ_ONLY_OPTIMAL,
            },
            DescriptorWrite::SampledView { view, sampler, .. } => vk::DescriptorImageInfo {
                sampler: sampler.raw,
                image_view: view.raw,
                image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
            },
            DescriptorWrite::StorageView { view, .. } => vk::DescriptorImageInfo {
                sampler: vk::Sampler::null(),
                image_view: view.raw,
                image_layout: vk::ImageLayout::GENERAL,
            },
            _ => vk::DescriptorImageInfo::default(),
        })
        .collect();
    let vk_writes: Vec<_> = writes
        .iter()
        .enumerate()
        .map(|(i, w)| {
            let base = vk::WriteDescriptorSet::default().dst_set(set);
            let (binding, ty) = match w {
                DescriptorWrite::UniformBuffer { binding, .. } => (*binding, vk::DescriptorType::UNIFORM_BUFFER),
                DescriptorWrite::DynamicUniformBuffer { binding, .. } => {
                    (*binding, vk::DescriptorType::UNIFORM_BUFFER_DYNAMIC)
                }
                DescriptorWrite::StorageBuffer { binding, .. } => (*binding, vk::DescriptorType::STORAGE_BUFFER),
                DescriptorWrite::SampledImage { binding, .. }
                | DescriptorWrite::SampledReadOnlyDepth { binding, .. }
                | DescriptorWrite::SampledView { binding, .. } => {
                    (*binding, vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                }
                DescriptorWrite::StorageView { binding, .. } => (*binding, vk::DescriptorType::STORAGE_IMAGE),
            };
            let base = base.dst_binding(binding).descriptor_type(ty);
            match w {
                DescriptorWrite::UniformBuffer { .. }
                | DescriptorWrite::DynamicUniformBuffer { .. }
                | DescriptorWrite::StorageBuffer { .. } => base.buffer_info(std::slice::from_ref(&buffer_infos[i])),
                _ => base.image_info(std::slice::from_ref(&image_infos[i])),
            }
        })
        .collect();
    // SAFETY: the set is not in use by pending GPU work (callers write fresh per-frame sets or
    // sets created at upload time), and all referenced objects are alive.
    unsafe { device.raw.update_descriptor_sets(&vk_writes, &[]) };
}
