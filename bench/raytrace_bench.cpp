// Benchmarks of the reference renderer (raytrace/) on all cores: path segments per second and the
// time of the default scene (512x512, 16 spp, all orders), segments per second through a closed
// 100k-triangle glass mesh, and a bare Embree single-sphere
// rtcIntersect1 loop over the same camera rays, for the ratio of full transport to bare traversal.
#include <atomic>
#include <cmath>
#include <limits>

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/triangle_mesh.h"
#include "embree_user_geometry.h"

namespace {

using namespace glassbench;

const Scene& default_scene() {
    static const Scene scene = load_scene(GLASSBENCH_SOURCE_DIR "/assets/scenes/default.json");
    return scene;
}

const Environment& default_environment() {
    static const Environment env = Environment::load(default_scene());
    return env;
}

void render_and_count(benchmark::State& state, const Scene& scene, const RenderAssets& assets) {
    const ReferenceRenderer renderer(scene, assets);
    long long rays = 0;
    for (auto _ : state) {
        const ReferenceImage out = renderer.render();
        rays += out.stats.rays;
        benchmark::DoNotOptimize(out.image.pixels.data());
    }
    state.counters["segments/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
    state.counters["segments/sample"] =
        double(rays) / (double(state.iterations()) * scene.camera.width * scene.camera.height * scene.reference.spp);
}

// The default scene exactly as `glassbench reference` renders it: 512x512, 16 spp, split tree.
void BM_DefaultScene512Spp16(benchmark::State& state) { render_and_count(state, default_scene(), default_environment()); }
BENCHMARK(BM_DefaultScene512Spp16)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The same scene at 128x128, 4 spp, repeated: path segments per second.
void BM_DefaultSceneSegments(benchmark::State& state) {
    Scene scene = default_scene();
    scene.camera.width = scene.camera.height = 128;
    scene.reference.spp = 4;
    render_and_count(state, scene, default_environment());
}
BENCHMARK(BM_DefaultSceneSegments)->Unit(benchmark::kMillisecond)->UseRealTime();

// A closed glass mesh of 99,856 triangles (the torus generator at 316 x 158) filling the default
// camera's view, 128x128, 4 spp: path segments per second through Embree's triangle traversal,
// every one of them cast (issue #18's floor: >= 20 M/s on 2 cores).
void BM_Torus100kSegments(benchmark::State& state) {
    Scene scene = default_scene();
    scene.camera.width = scene.camera.height = 128;
    scene.reference.spp = 4;
    ObjectSettings& o = scene.objects.front();
    o.shape = ShapeKind::mesh;
    o.mesh.file = "torus (generated)";
    o.mesh.transform.rotate_deg = glm::dvec3(70.0, 0.0, 0.0);
    scene.objects_listed = true;
    const std::vector<TriangleMesh> meshes{place_mesh(torus_mesh(0.7, 0.3, 316, 158), o.mesh)};
    state.counters["triangles"] = double(meshes[0].triangles.size());
    render_and_count(state, scene, RenderAssets(default_environment(), nullptr, &meshes));
}
BENCHMARK(BM_Torus100kSegments)->Unit(benchmark::kMillisecond)->UseRealTime();

struct BareSphere {
    float cx, cy, cz, r;
};

void bare_bounds(const RTCBoundsFunctionArguments* a) {
    const auto* s = static_cast<const BareSphere*>(a->geometryUserPtr);
    *a->bounds_o = RTCBounds{s->cx - s->r, s->cy - s->r, s->cz - s->r, 0.0f, s->cx + s->r, s->cy + s->r, s->cz + s->r, 0.0f};
}

// The textbook float quadratic (unit direction): the floor any analytic user geometry pays.
void bare_intersect(const RTCIntersectFunctionNArguments* a) {
    if (!a->valid[0]) return;
    const auto* s = static_cast<const BareSphere*>(a->geometryUserPtr);
    auto* rh = reinterpret_cast<RTCRayHit*>(a->rayhit);
    const float fx = rh->ray.org_x - s->cx, fy = rh->ray.org_y - s->cy, fz = rh->ray.org_z - s->cz;
    const float b = fx * rh->ray.dir_x + fy * rh->ray.dir_y + fz * rh->ray.dir_z;
    const float disc = b * b - (fx * fx + fy * fy + fz * fz - s->r * s->r);
    if (disc < 0.0f) return;
    const float t = -b - std::sqrt(disc);
    if (t < rh->ray.tnear || t > rh->ray.tfar) return;
    rh->ray.tfar = t;
    rh->hit.Ng_x = fx + t * rh->ray.dir_x, rh->hit.Ng_y = fy + t * rh->ray.dir_y, rh->hit.Ng_z = fz + t * rh->ray.dir_z;
    rh->hit.primID = a->primID;
    rh->hit.geomID = a->geomID;
}

// Primary rays of the default camera at 512x512 through a bare Embree scene, all cores.
void BM_BareEmbreeSphereIntersect1(benchmark::State& state) {
    const Camera camera(default_scene().camera);
    const auto& sp = default_scene().sphere();
    BareSphere sphere{float(sp.center.x), float(sp.center.y), float(sp.center.z), float(sp.radius)};
    RTCDevice device = rtcNewDevice(nullptr);
    RTCScene scene = rtcNewScene(device);
    glassbench::detail::attach_user_primitive(device, scene, &sphere, bare_bounds, bare_intersect);  // set-up, not timed
    rtcCommitScene(scene);
    const int w = camera.width(), h = camera.height();
    std::atomic<long long> hits{0};
    for (auto _ : state) {
        tbb::parallel_for(0, h, [&](int y) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            long long local = 0;
            for (int x = 0; x < w; ++x) {
                const Ray ray = camera.ray(x + 0.5, y + 0.5);
                RTCRayHit rh{};
                rh.ray.org_x = float(ray.origin.x), rh.ray.org_y = float(ray.origin.y), rh.ray.org_z = float(ray.origin.z);
                rh.ray.dir_x = float(ray.direction.x), rh.ray.dir_y = float(ray.direction.y), rh.ray.dir_z = float(ray.direction.z);
                rh.ray.tfar = std::numeric_limits<float>::infinity();
                rh.ray.mask = ~0u;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene, &ctx, &rh);
                local += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
            }
            hits += local;
        });
    }
    benchmark::DoNotOptimize(hits.load());
    state.counters["rays/s"] = benchmark::Counter(double(state.iterations()) * w * h, benchmark::Counter::kIsRate);
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
}
BENCHMARK(BM_BareEmbreeSphereIntersect1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
