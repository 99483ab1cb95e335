// Large buffers backed by transparent huge pages where the kernel offers them
// (madvise mode). Measured on this platform: first-touching 64 MB costs ~600 ms with 4 KB pages
// (a page fault every 4 KB) and ~20-80 ms with 2 MB pages; fresh pages, not arithmetic, dominated
// every map and filter of the compare module. Shared by the compare module's planes and maps
// (MapValues in metrics.h) and the cube map's texels.
#pragma once

#include <cstddef>
#include <cstdlib>

namespace glassbench::detail {

// Uninitialised memory, released with std::free; throws std::bad_alloc. Blocks of 1 MB or more are
// 2 MB-aligned and advised whole (HugePageAllocator, the cube map's texels).
void* allocate_bytes(std::size_t bytes);

// Allocator for internal planes: blocks of 1 MB or more are 2 MB-aligned and advised whole.
template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocate_bytes(n * sizeof(T))); }
    void deallocate(T* p, std::size_t) noexcept { std::free(p); }
    friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
    friend bool operator!=(const HugePageAllocator&, const HugePageAllocator&) { return false; }
};

}  // namespace glassbench::detail
