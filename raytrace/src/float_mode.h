// Internal: flush-to-zero and denormals-are-zero for the scope of a render task, as Embree asks of
// the threads that trace (its verbose mode warns otherwise); the previous mode is restored.
// Depends on the SSE control register (x86-64).
#pragma once

#include <xmmintrin.h>

namespace glassbench::detail {

class FlushDenormalsScope {
public:
    FlushDenormalsScope() : m_saved(_mm_getcsr()) { _mm_setcsr(m_saved | kFlushToZero | kDenormalsAreZero); }
    ~FlushDenormalsScope() { _mm_setcsr(m_saved); }
    FlushDenormalsScope(const FlushDenormalsScope&) = delete;
    FlushDenormalsScope& operator=(const FlushDenormalsScope&) = delete;

private:
    static constexpr unsigned kFlushToZero = 0x8000;       // MXCSR bit 15
    static constexpr unsigned kDenormalsAreZero = 0x0040;  // MXCSR bit 6
    unsigned m_saved;
};

}  // namespace glassbench::detail
