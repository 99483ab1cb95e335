#include "glassbench/core/large_buffer.h"

#include <new>

#include <sys/mman.h>

namespace glassbench::detail {

void* allocate_bytes(std::size_t bytes) {
    constexpr std::size_t huge = 2u << 20;
    void* p = nullptr;
    if (bytes >= huge / 2) {
        p = std::aligned_alloc(huge, (bytes + huge - 1) / huge * huge);
        if (p) madvise(p, (bytes + huge - 1) / huge * huge, MADV_HUGEPAGE);
    } else {
        p = std::malloc(bytes > 0 ? bytes : 1);
    }
    if (!p) throw std::bad_alloc();
    return p;
}

}  // namespace glassbench::detail
