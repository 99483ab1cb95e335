// Benchmarks of the shared scene module: environment conversion and the CPU cube-map sampler
// (which the reference calls once per escaping ray).
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "glassbench/scene/environment.h"

namespace {

void BM_ProceduralToCube(benchmark::State& state) {
    const int size = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(glassbench::procedural_to_cube(glassbench::ProceduralEnv::sky, size));
    state.SetItemsProcessed(state.iterations() * 6 * size * size);
}
BENCHMARK(BM_ProceduralToCube)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond);

void BM_CubeSample(benchmark::State& state) {
    const glassbench::CubeMap cube = glassbench::procedural_to_cube(glassbench::ProceduralEnv::sky, 512, 1);
    glm::vec3 d(0.3f, 0.2f, 1.0f), sum(0.0f);
    for (auto _ : state) {
        // A cheap deterministic walk over directions so successive lookups hit different texels.
        d = glm::vec3(d.y * 1.0001f + 0.0007f, d.z - 0.0003f, d.x + 0.0011f);
        sum += cube.sample(d);
    }
    benchmark::DoNotOptimize(sum);
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CubeSample);

}  // namespace

BENCHMARK_MAIN();
