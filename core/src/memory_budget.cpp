#include "glassbench/core/memory_budget.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include <unistd.h>

#include "glassbench/core/error.h"

namespace glassbench {

namespace {

std::uint64_t parse_budget(const char* text) {
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text, &end, 10);
    int shift = 0;
    if (*end == 'K' || *end == 'k') shift = 10;
    else if (*end == 'M' || *end == 'm') shift = 20;
    else if (*end == 'G' || *end == 'g') shift = 30;
    if (end == text || (shift ? end[1] != '\0' : *end != '\0') || value == 0 || value > (~0ull >> shift))
        throw InputError(std::string("GLASSBENCH_MEMORY_BUDGET: expected a positive number of bytes (K, M, G suffix), got '") +
                         text + "'");
    return static_cast<std::uint64_t>(value) << shift;
}

}  // namespace

std::uint64_t memory_budget() {
    if (const char* text = std::getenv("GLASSBENCH_MEMORY_BUDGET")) return parse_budget(text);
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    const std::uint64_t half = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * page / 2 : ~0ull;
    return std::min<std::uint64_t>(4ull << 30, half);
}

void check_memory_budget(std::uint64_t count, std::uint64_t unit_bytes, const std::string& what) {
    const std::uint64_t budget = memory_budget();
    const bool overflow = unit_bytes != 0 && count > std::numeric_limits<std::uint64_t>::max() / unit_bytes;
    if (!overflow && count * unit_bytes <= budget) return;
    const std::string needed = overflow ? "more than 2^64" : std::to_string(count * unit_bytes);
    throw InputError(what + ": needs " + needed + " bytes, more than the memory budget of " + std::to_string(budget) +
                     " bytes (set GLASSBENCH_MEMORY_BUDGET to change it)");
}

}  // namespace glassbench
