//! `Buffer` + `BufferDesc`: a VkBuffer with its gpu-allocator memory.

use std::sync::Arc;

use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;

use super::deletion::Garbage;
use super::device::{Device, ObjectKind};
use super::error::{Error, Result, VkContext};

/// What a `Buffer` is created with: its size, usage and the kind of memory it lives in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BufferDesc {
    /// Size in bytes (a zero size still creates a one-byte VkBuffer).
    pub size: u64,
    /// The Vulkan usage flags the buffer is created with.
    pub usage: vk::BufferUsageFlags,
    /// Where gpu-allocator places the memory: device-local, CPU-to-GPU or GPU-to-CPU (host-visible).
    pub location: MemoryLocation,
    /// A VkDeviceMemory of its own instead of a range of one of gpu-allocator's blocks, so that
    /// freeing the buffer frees the memory: for large, short-lived staging buffers.
    pub dedicated: bool,
}

impl BufferDesc {
    /// Device-local memory, filled by a transfer.
    pub fn gpu_only(size: u64, usage: vk::BufferUsageFlags) -> Self {
        Self {
            size,
            usage: usage | vk::BufferUsageFlags::TRANSFER_DST,
            location: MemoryLocation::GpuOnly,
            dedicated: false,
        }
    }
    /// Host-visible memory written by the CPU every frame or as a staging source.
    pub fn host_to_gpu(size: u64, usage: vk::BufferUsageFlags) -> Self {
        Self { size, usage, location: MemoryLocation::CpuToGpu, dedicated: false }
    }
    /// The source of one upload. From 4 MiB up it has memory of its own: gpu-allocator keeps
    /// its last block of a memory type when that empties, and on a device whose memory is the
    /// host's (lavapipe) a texture's staging range stayed resident after its copy (DamagedHelmet
    /// peak RSS 340 -> 315 MiB).
    pub fn staging(size: u64) -> Self {
        Self { dedicated: size >= 4 << 20, ..Self::host_to_gpu(size, vk::BufferUsageFlags::TRANSFER_SRC) }
    }
    /// Host-visible memory the GPU writes and the CPU reads back.
    pub fn readback(size: u64) -> Self {
        Self { size, usage: vk::BufferUsageFlags::TRANSFER_DST, location: MemoryLocation::GpuToCpu, dedicated: false }
    }
}

/// A VkBuffer bound to its own gpu-allocator memory. Dropping it hands both to the device's deletion
/// queue, which destroys them once the GPU has finished every submission made before the drop.
pub struct Buffer {
    pub(crate) raw: vk::Buffer,
    allocation: Option<Allocation>,
    /// The description the buffer was created with.
    pub desc: BufferDesc,
    device: Arc<Device>,
}

impl Buffer {
    /// Creates the buffer and binds memory to it; `name` labels it in debug tools and in `Error::Allocation`.
    pub fn new(device: &Arc<Device>, desc: BufferDesc, name: &str) -> Result<Self> {
        let info = vk::BufferCreateInfo::default()
            .size(desc.size.max(1))
            .usage(desc.usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE);
        // SAFETY: valid device and create info.
        let raw = unsafe { device.raw.create_buffer(&info, None) }.context("vkCreateBuffer")?;
        // SAFETY: raw was just created on this device.
        let requirements = unsafe { device.raw.get_buffer_memory_requirements(raw) };
        let allocation = device
            .allocator()
            .allocate(&AllocationCreateDesc {
                name,
                requirements,
                location: desc.location,
                linear: true,
                allocation_scheme: if desc.dedicated {
                    AllocationScheme::DedicatedBuffer(raw)
                } else {
                    AllocationScheme::GpuAllocatorManaged
                },
            })
            .map_err(|source| {
                // SAFETY: raw is unused and unbound.
                unsafe { device.raw.destroy_buffer(raw, None) };
                Error::Allocation { name: name.to_string(), source }
            })?;
        super::huge_pages::advise_device_memory(device, &allocation);
        // SAFETY: the allocation satisfies the requirements queried above.
        unsafe { device.raw.bind_buffer_memory(raw, allocation.memory(), allocation.offset()) }
            .context("vkBindBufferMemory")?;
        device.set_name(raw, name);
        device.count_created(ObjectKind::Buffer);
        Ok(Self { raw, allocation: Some(allocation), desc, device: device.clone() })
    }

    /// The VkBuffer handle, owned by this `Buffer`: never destroy it yourself.
    pub fn raw(&self) -> vk::Buffer {
        self.raw
    }

    /// The mapped bytes of a host-visible buffer.
    pub fn mapped(&self) -> Option<&[u8]> {
        self.allocation.as_ref()?.mapped_slice()
    }

    /// The mapped bytes of a host-visible buffer, for writing (`None` when its memory is not host-visible); they
    /// span the whole allocation, which may be larger than `desc.size`.
    pub fn mapped_mut(&mut self) -> Option<&mut [u8]> {
        self.allocation.as_mut()?.mapped_slice_mut()
    }

    /// Copies `bytes` into a host-visible buffer at `offset`.
    pub fn write(&mut self, offset: usize, bytes: &[u8]) {
        let mapped = self.mapped_mut().expect("Buffer::write is only called on host-visible buffers");
        mapped[offset..offset + bytes.len()].copy_from_slice(bytes);
    }
}

impl Drop for Buffer {
    fn drop(&mut self) {
        if let Some(allocation) = self.allocation.take() {
            self.device.defer_destroy(ObjectKind::Buffer, Garbage::Buffer(self.raw, allocation));
        }
    }
}
