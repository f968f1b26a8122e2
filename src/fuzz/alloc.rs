//! A global allocator for fuzzing binaries that refuses any single allocation above a limit, so
//! that a parser trusting a declared length fails loudly (allocation failure aborts with the
//! size) instead of paging the machine to death.

use std::alloc::{GlobalAlloc, Layout, System};

pub struct LimitAlloc {
    pub max_bytes: usize,
}

impl LimitAlloc {
    pub const fn new(max_bytes: usize) -> Self {
        LimitAlloc { max_bytes }
    }
}

// SAFETY: forwards to System; only refuses (returns null for) oversized requests.
unsafe impl GlobalAlloc for LimitAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if layout.size() > self.max_bytes {
            return std::ptr::null_mut();
        }
        System.alloc(layout)
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if layout.size() > self.max_bytes {
            return std::ptr::null_mut();
        }
        System.alloc_zeroed(layout)
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > self.max_bytes {
            return std::ptr::null_mut();
        }
        System.realloc(ptr, layout, new_size)
    }
}
