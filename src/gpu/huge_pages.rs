//! Transparent huge pages for large blocks of host memory that are about to be written for the
//! first time.
//!
//! A fresh mapping faults in, and zero-fills, one 4 KiB page at a time on first touch: for a
//! 2048² RGBA8 image 4,096 faults per copy of it (the decoded image, and on a CPU device the
//! image's own memory, which is the host's; its staging chunks are smaller and reused). With the
//! kernel's THP mode `madvise` (Debian's and Ubuntu's default) a range marked `MADV_HUGEPAGE`
//! faults in 2 MiB at a time. Only the block's whole 2 MiB pages are marked, so that nothing
//! beyond the block becomes resident.

/// Blocks from this size on are marked.
pub const LARGE_BLOCK: usize = 4 << 20;

/// Asks for transparent huge pages on the whole 2 MiB pages inside `[block, block + size)`, if
/// the block is `LARGE_BLOCK` or larger (a hint: the contents are unchanged, and where the
/// kernel declines, or its huge pages are another size, nothing changes). The caller passes a
/// block it owns: other mappings inside the range would be marked too.
pub fn advise(block: *mut u8, size: usize) {
    #[cfg(target_os = "linux")]
    if !block.is_null() && size >= LARGE_BLOCK {
        const HUGE: usize = 2 << 20;
        let Some(start) = (block as usize).checked_next_multiple_of(HUGE) else { return };
        let Some(end) = (block as usize).checked_add(size).map(|end| end & !(HUGE - 1)) else { return };
        if end > start {
            // SAFETY: [start, end) lies inside the caller's block; MADV_HUGEPAGE changes no
            // contents and no mapping, only how the kernel backs the range. errno is put back,
            // so that an allocation leaves it as it found it.
            unsafe {
                let errno = *libc::__errno_location();
                libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
                *libc::__errno_location() = errno;
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (block, size);
}

/// `advise` for a new allocation's mapped memory on a CPU device (lavapipe), whose device
/// memory is host memory; nothing for other devices, whose mappings are not plain host pages.
pub(crate) fn advise_device_memory(device: &super::Device, allocation: &gpu_allocator::vulkan::Allocation) {
    if device.info.device_type != ash::vk::PhysicalDeviceType::CPU {
        return;
    }
    if let Some(mapped) = allocation.mapped_ptr() {
        advise(mapped.as_ptr().cast(), allocation.size() as usize);
    }
}
