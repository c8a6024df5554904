//! The binary's global allocator: the system's, with transparent huge pages asked for on every
//! large block (decoded images, packed texels; `glint::gpu::huge_pages`). glibc maps a block of
//! 1 MiB or more afresh (`limit_mmap_threshold` in main.rs), so that each one's first touch
//! otherwise faults in every 4 KiB page. (glibc's `glibc.malloc.hugetlb=1` tunable does the same
//! for every mapping, but only when set in the environment before the process starts.)

use std::alloc::{GlobalAlloc, Layout, System};

use glint::gpu::huge_pages::advise;

pub struct HugePageHint;

// SAFETY: every method forwards to `System` with the caller's arguments; `advise` only gives
// the kernel a hint about pages inside the block just returned.
unsafe impl GlobalAlloc for HugePageHint {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let block = System.alloc(layout);
        advise(block, layout.size());
        block
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let block = System.alloc_zeroed(layout);
        advise(block, layout.size());
        block
    }

    unsafe fn realloc(&self, block: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let moved = System.realloc(block, layout, new_size);
        advise(moved, new_size);
        moved
    }

    unsafe fn dealloc(&self, block: *mut u8, layout: Layout) {
        System.dealloc(block, layout)
    }
}
