// Benchmarks of the compare module on a 1024x1024 pair: each metric alone, the statistics, and a
// whole comparison (every map, regions and statistics) for LDR and HDR inputs. Issue 5 asks for
// all metrics including FLIP in <= 0.5 s on 2 cores.
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <string>

#include <benchmark/benchmark.h>

#include "glassbench/compare/comparison.h"
#include "glassbench/compare/flip.h"
#include "glassbench/compare/ssim.h"
#include "glassbench/core/image.h"

namespace {

using namespace glassbench;

constexpr int size = 1024;

// A sphere-like pair: a smooth, detailed pattern inside a disc (with a coverage channel) on a
// background; the test is shifted by a fraction of a pixel inside the disc, as an approximation
// that gets refraction slightly wrong would be. The HDR pair's brightness grows by 22 stops from
// left to right, so that max/median luminance is about 2^11 and HDR-FLIP evaluates 11 exposures,
// as on the courtyard environment.
Image pair_image(float shift, float scale, float stops = 0) {
    Image img(size, size, {"R", "G", "B", "coverage"});
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float d = std::hypot(x - size / 2.0f, y - size / 2.0f);
            const bool inside = d < size * 0.35f;
            const float u = x + (inside ? shift : 0.0f);
            const float v = 0.5f + 0.4f * std::sin(u * 0.05f) * std::cos(y * 0.031f);
            const float s = scale * std::exp2(stops * x / size);
            img.at(x, y, 0) = s * v;
            img.at(x, y, 1) = s * v * 0.8f;
            img.at(x, y, 2) = s * (1.0f - v) * 0.6f;
            img.at(x, y, 3) = std::clamp(size * 0.35f - d + 0.5f, 0.0f, 1.0f);
        }
    return img;
}

struct Pair {
    Image ref, test;
    ColourPlanes ref_c, test_c;
};

// With GLASSBENCH_BENCH_PAIRS=DIR the pairs are files instead (scripts/bench_cli.sh renders them):
// DIR/ref_1024.png and DIR/test_1024.png, DIR/ref_1024.exr and DIR/test_1024.exr, 1024 x 1024.
Pair file_pair(const std::string& dir, const char* extension) {
    return {read_image(dir + "/ref_1024" + extension), read_image(dir + "/test_1024" + extension), {}, {}};
}

Pair make_pair(bool hdr) {
    if (const char* dir = std::getenv("GLASSBENCH_BENCH_PAIRS")) return file_pair(dir, hdr ? ".exr" : ".png");
    return hdr ? Pair{pair_image(0, 8, 22), pair_image(1.5f, 8, 22), {}, {}} : Pair{pair_image(0, 1), pair_image(1.5f, 1), {}, {}};
}

const Pair& pair(bool hdr) {
    static const Pair ldr = make_pair(false);
    static const Pair high = make_pair(true);
    Pair& p = const_cast<Pair&>(hdr ? high : ldr);
    if (p.ref_c.size() == 0) {
        p.ref_c = colour_planes(p.ref, "ref");
        p.test_c = colour_planes(p.test, "test");
    }
    return p;
}

// Process CPU time (every thread) per iteration, in ms: on a shared, oversubscribed machine the
// wall time mostly measures the neighbours, while CPU time / 2 bounds the time on 2 idle cores.
class CpuClock {
public:
    explicit CpuClock(benchmark::State& state) : m_state(state), m_start(std::clock()) {}
    ~CpuClock() {
        const double ms = 1000.0 * static_cast<double>(std::clock() - m_start) / CLOCKS_PER_SEC;
        m_state.counters["cpu_ms"] = ms / static_cast<double>(std::max<benchmark::IterationCount>(m_state.iterations(), 1));
    }

private:
    benchmark::State& m_state;
    std::clock_t m_start;
};

void BM_Differences(benchmark::State& state) {
    const Pair& p = pair(false);
    const CpuClock cpu(state);
    for (auto _ : state) {
        ErrorMaps maps;
        add_difference_maps(p.ref_c, p.test_c, {}, maps);
        benchmark::DoNotOptimize(maps);
    }
}
BENCHMARK(BM_Differences)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FlipLdr(benchmark::State& state) {
    const Pair& p = pair(false);
    const CpuClock cpu(state);
    for (auto _ : state) benchmark::DoNotOptimize(flip_ldr(p.ref_c, p.test_c, {}));
}
BENCHMARK(BM_FlipLdr)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FlipHdr(benchmark::State& state) {
    const Pair& p = pair(true);
    const FlipExposures e = flip_exposure_range(p.ref_c, {});
    const CpuClock cpu(state);
    for (auto _ : state) benchmark::DoNotOptimize(flip_hdr(p.ref_c, p.test_c, e, {}));
    state.counters["exposures"] = e.count;
}
BENCHMARK(BM_FlipHdr)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Ssim(benchmark::State& state) {
    const Pair& p = pair(false);
    const auto a = p.ref_c.luminance(), b = p.test_c.luminance();
    const CpuClock cpu(state);
    for (auto _ : state) benchmark::DoNotOptimize(ssim_map(a, b, size, size, {}));
}
BENCHMARK(BM_Ssim)->Unit(benchmark::kMillisecond)->UseRealTime();

// The issue's budget: every per-pixel metric (15 difference maps, FLIP, SSIM) of one pair; LDR-FLIP
// for the LDR pair (Arg 0), HDR-FLIP with its exposure range for the HDR pair (Arg 1).
void BM_AllMetrics(benchmark::State& state) {
    const bool hdr = state.range(0) != 0;
    const Pair& p = pair(hdr);
    const CpuClock cpu(state);
    for (auto _ : state) {
        ErrorMaps maps;
        add_difference_maps(p.ref_c, p.test_c, {}, maps);
        if (hdr) benchmark::DoNotOptimize(flip_hdr(p.ref_c, p.test_c, flip_exposure_range(p.ref_c, {}), {}));
        else benchmark::DoNotOptimize(flip_ldr(p.ref_c, p.test_c, {}));
        benchmark::DoNotOptimize(ssim_map(p.ref_c.luminance(), p.test_c.luminance(), size, size, {}));
        benchmark::DoNotOptimize(maps);
    }
}
BENCHMARK(BM_AllMetrics)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StatisticsOneMap(benchmark::State& state) {
    const Pair& p = pair(false);
    const auto y = p.ref_c.luminance();
    StatsOptions o;
    o.weighted = state.range(0) != 0;
    const CpuClock cpu(state);
    for (auto _ : state) benchmark::DoNotOptimize(compute_map_stats(y, size, {}, o));
}
BENCHMARK(BM_StatisticsOneMap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything `glassbench compare` computes after reading: 17 maps, 4 regions, statistics.
void BM_CompareAll(benchmark::State& state) {
    const Pair& p = pair(state.range(0) != 0);
    const CpuClock cpu(state);
    for (auto _ : state)
        benchmark::DoNotOptimize(compare_images(p.ref, p.test, describe_input("r", p.ref), describe_input("t", p.test), {}));
}
BENCHMARK(BM_CompareAll)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
