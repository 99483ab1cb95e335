// The byte budget: every buffer whose size comes from an input or an option (a decoded image, a
// cube map, a rendered frame, an export) is checked against it before it is allocated, so a
// hostile header or a huge --width fails at once with exit 4 instead of zero-filling gigabytes or
// dying out of memory. The rule is in docs/cli.md ("Memory"). Depends on the standard library only.
#pragma once

#include <cstdint>
#include <string>

namespace glassbench {

// GLASSBENCH_MEMORY_BUDGET (bytes; a K, M or G suffix multiplies by 2^10, 2^20, 2^30) if set,
// otherwise the smaller of 4 GiB and half the physical memory.
std::uint64_t memory_budget();

// Throws InputError "<what>: needs N bytes, more than the memory budget of B bytes ..." if
// count * unit_bytes exceeds memory_budget() (overflow counts as exceeding).
void check_memory_budget(std::uint64_t count, std::uint64_t unit_bytes, const std::string& what);

}  // namespace glassbench
