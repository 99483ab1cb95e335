// Wall-clock intervals for the timings commands and renderers report. Depends on the standard
// library only.
#pragma once

#include <chrono>

namespace glassbench {

// Seconds elapsed on the steady clock since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace glassbench
