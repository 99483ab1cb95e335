// Determinism checks for anything that produces float buffers (cube maps today; the reference and
// raster images once they land): the output must be bitwise identical across repeated runs and,
// where a module promises it, across TBB thread counts. Depends on GoogleTest and TBB.
#pragma once

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

namespace glassbench::test {

using Produce = std::function<std::vector<float>()>;

// Index of the first element whose bits differ, or -1 if the buffers are bitwise identical
// (a size mismatch counts as a difference at the shorter size).
inline long first_bitwise_difference(const std::vector<float>& a, const std::vector<float>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) return static_cast<long>(i);
    return a.size() == b.size() ? -1 : static_cast<long>(n);
}

// Runs `produce` `runs` times under each TBB thread limit in `threads` (0 = TBB's default) and
// expects every output bitwise identical to the first. Reference: expect_bitwise_deterministic(f,
// {1, 2}); raster (one GL context, llvmpipe's own threads): expect_bitwise_deterministic(f, {0}).
inline void expect_bitwise_deterministic(const Produce& produce, const std::vector<int>& threads = {1, 2},
                                         int runs = 2) {
    std::vector<float> first;
    bool have_first = false;
    for (int t : threads)
        for (int run = 0; run < runs; ++run) {
            std::vector<float> out;
            if (t > 0) {
                const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(t));
                out = produce();
            } else {
                out = produce();
            }
            if (!have_first) { first = std::move(out); have_first = true; continue; }
            const long at = first_bitwise_difference(first, out);
            EXPECT_EQ(at, -1) << "run " << run << " with " << (t > 0 ? std::to_string(t) : std::string("default"))
                              << " thread(s) differs from the first run at element " << at << " (of " << first.size()
                              << "): " << (at >= 0 && at < long(first.size()) && at < long(out.size())
                                               ? std::to_string(first[at]) + " vs " + std::to_string(out[at]) : "size");
        }
    EXPECT_FALSE(first.empty()) << "produce() returned nothing to compare";
}

}  // namespace glassbench::test
