#include "glassbench/raytrace/reference.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <array>
#include <mutex>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "float_mode.h"
#include "glassbench/core/clock.h"
#include "glassbench/core/error.h"
#include "glassbench/scene/spectrum.h"
#include "glassbench/scene/validate.h"
#include "transport.h"

namespace glassbench {

using detail::CounterRng;

namespace {

constexpr int kTile = 16;      // tile edge, pixels
constexpr int kOrderBase = 6;  // index of order0.R in reference_channels()
constexpr int kObjectIdChannel = 18;  // index of object_id in reference_channels()
constexpr int kMetBase = 19;  // index of self_interaction.R in reference_channels(); inter_object.R follows at +3

const ReferenceSettings& validated(const Scene& scene, const RenderAssets& assets) {
    validate_scene(scene);
    check_render_assets(scene, assets);
    return scene.reference;
}

// A pixel's sums over its samples: the total, the per-order layers and the counters.
struct PixelSums {
    glm::dvec3 total{0.0};
    glm::dvec3 orders[4] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    glm::dvec3 met[2] = {glm::dvec3(0.0), glm::dvec3(0.0)};  // paths with PathLeaf::met's kMetSelf, kMetOther
    glm::dvec3 tail{0.0};
    long long segments = 0;
    long long hits = 0;
    std::array<int, kMaxObjects> object_hits{};  // samples whose camera ray hit each object first
};

// Scratch space of one worker, reused between batches.
struct TileWorkspace {
    std::vector<detail::Root> roots;
    detail::TraceCounters counters;
    detail::TraceWorkspace trace;
    std::vector<detail::Leaf> leaves;  // the batch's leaves; their radiance is looked up afterwards (shade)
    std::vector<glm::vec3> radiance;   // the leaves' directions (cube lookup), then their radiance (shade)
    std::vector<glm::dvec3> directions;  // the leaves' directions (source lookup)
    std::vector<PixelSums> pixels;
    std::vector<int> pixel_of_root;    // the pixel (index in the row's run) of each camera ray: a table
                                       // rather than root / spp, an integer division per leaf
    std::vector<glm::dmat3> weights;   // spectral: each camera ray's wavelength weights, N per ray
    std::vector<glm::dmat3> sample;    // spectral: one ray's (sample_weights)
};

// The object most of the pixel's samples hit first (the lowest index of a tie), or -1 if none did.
int pixel_object(const PixelSums& p) {
    if (p.hits == 0) return -1;
    return static_cast<int>(std::max_element(p.object_hits.begin(), p.object_hits.end()) - p.object_hits.begin());
}

}  // namespace

const std::vector<std::string>& reference_channels() {
    static const std::vector<std::string> names = {
        "R", "G", "B", "coverage", "rays", "tail",
        "order0.R", "order0.G", "order0.B", "order1.R", "order1.G", "order1.B",
        "order2.R", "order2.G", "order2.B", "order3plus.R", "order3plus.G", "order3plus.B", "object_id",
        "self_interaction.R", "self_interaction.G", "self_interaction.B", "inter_object.R", "inter_object.G", "inter_object.B"};
    return names;
}

std::uint64_t sample_key(std::uint64_t seed, int x, int y, int width, int sample) {
    const std::uint64_t pixel = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) + static_cast<std::uint64_t>(x);
    return CounterRng::mix(CounterRng::mix(CounterRng::mix(seed) ^ pixel) ^ static_cast<std::uint64_t>(sample));
}

struct ReferenceRenderer::Impl {
    Impl(const Scene& scene, const RenderAssets& assets)
        : settings(validated(scene, assets)),
          camera(scene.camera), environment(assets.environment), transport(scene, scene.reference, assets.normal_map, assets.meshes),
          brightest(assets.environment.brightest(scene.reference.environment)), placement(scene.environment) {}

    void render_tile(int tile, int tiles_x, Image& image, TileWorkspace& work, long long& rays) const;
    void render_row(int y, int x0, int x1, Image& image, TileWorkspace& work, long long& rays) const;
    void shade(TileWorkspace& work) const;
    void spectral_weights(TileWorkspace& work) const;

    ReferenceSettings settings;
    Camera camera;
    const Environment& environment;
    detail::Transport transport;
    float brightest;
    EnvironmentSettings placement;  // its distance and centre decide where each leaf looks it up
    double build_seconds = 0.0;

    // Spectral: the radiance `leaf` carries, its wavelength's weight (sample_weights) applied to the
    // RGB radiance it sees; RGB (and the background): its weight per channel.
    static glm::dvec3 leaf_radiance(const PathLeaf& leaf, const glm::dvec3& seen, const glm::dmat3* weights) {
        if (leaf.band < 0) return leaf.weight() * seen;
        return weights[leaf.band] * (0.5 * (leaf.weight_s.x + leaf.weight_p.x) * seen);
    }

    // The direction `leaf` looks the environment up in (environment_direction).
    glm::dvec3 lookup_direction(const PathLeaf& leaf) const {
        return environment_direction(placement, leaf.origin, leaf.direction);
    }
};

void ReferenceRenderer::Impl::render_tile(int tile, int tiles_x, Image& image, TileWorkspace& work, long long& rays) const {
    const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
    for (int y = y0; y < std::min(y0 + kTile, image.height); ++y)
        render_row(y, x0, std::min(x0 + kTile, image.width), image, work, rays);
}

// Adds each leaf's weight x environment radiance to its pixel. The batch's leaves are looked up
// together (Environment::source_radiance_many, Environment::radiance_many): their directions are
// scattered over the environment, so a lookup one at a time spends most of its time on
// mispredicted branches and cache misses.
void ReferenceRenderer::Impl::shade(TileWorkspace& work) const {
    const auto& leaves = work.leaves;
    work.radiance.resize(leaves.size());
    if (settings.environment == EnvironmentLookup::source) {
        work.directions.resize(leaves.size());
        for (std::size_t k = 0; k < leaves.size(); ++k) work.directions[k] = lookup_direction(leaves[k].path);
        environment.source_radiance_many(work.directions.data(), leaves.size(), work.radiance.data());
    } else {
        for (std::size_t k = 0; k < leaves.size(); ++k) work.radiance[k] = glm::vec3(lookup_direction(leaves[k].path));
        environment.radiance_many(work.radiance.data(), leaves.size(), work.radiance.data());
    }
    const std::size_t bands = static_cast<std::size_t>(settings.spectral);
    for (std::size_t k = 0; k < leaves.size(); ++k) {
        const PathLeaf& l = leaves[k].path;
        const glm::dmat3* weights = bands > 0 ? &work.weights[static_cast<std::size_t>(leaves[k].root) * bands] : nullptr;
        const glm::dvec3 radiance = leaf_radiance(l, glm::dvec3(work.radiance[k]), weights);
        PixelSums& p = work.pixels[static_cast<std::size_t>(work.pixel_of_root[static_cast<std::size_t>(leaves[k].root)])];
        p.total += radiance;
        if (l.order >= 0) p.orders[std::min(l.order, 3)] += radiance;
        if (l.met & kMetSelf) p.met[0] += radiance;
        if (l.met & kMetOther) p.met[1] += radiance;
    }
}

// The wavelength weights of every camera ray of the batch (sample_weights of its offset), N per ray;
// rays with the same offset as the one before (grid sampling: all) reuse its weights.
void ReferenceRenderer::Impl::spectral_weights(TileWorkspace& work) const {
    const auto bands = static_cast<std::size_t>(settings.spectral);
    work.weights.resize(work.roots.size() * bands);
    double last = -1.0;
    for (std::size_t r = 0; r < work.roots.size(); ++r) {
        const double offset = work.roots[r].wavelength_offset;
        if (offset != last) sample_weights(settings.spectral, offset, work.sample), last = offset;
        std::copy(work.sample.begin(), work.sample.end(), work.weights.begin() + static_cast<std::ptrdiff_t>(r * bands));
    }
}

// One pixel = the mean of spp = n*n samples, one per cell of an n x n grid: jittered within its
// cell by the sample's counter-based RNG (stratified), or at the cell's centre (grid, the raster's
// ssaa = n points); spp = 1 is the pixel centre exactly. The samples of pixels x0..x1-1 of row y are
// traced as one batch.
void ReferenceRenderer::Impl::render_row(int y, int x0, int x1, Image& image, TileWorkspace& work, long long& rays) const {
    const int spp = settings.spp;
    const int n = spp_side(spp);
    const bool jitter = spp > 1 && settings.sampling == PixelSampling::stratified;
    work.roots.clear();
    work.pixel_of_root.clear();
    for (int x = x0; x < x1; ++x)
        for (int s = 0; s < spp; ++s) {
            work.pixel_of_root.push_back(x - x0);
            CounterRng rng(sample_key(settings.seed, x, y, image.width, s));
            const double jx = jitter ? rng.next() : 0.5, jy = jitter ? rng.next() : 0.5;
            const double px = x + (s % n + jx) / n, py = y + (s / n + jy) / n;
            // Spectral: the wavelengths' offset, jittered as the position is (grid, one sample: the midpoints).
            const double offset = settings.spectral > 0 && jitter ? rng.next() : 0.5;
            work.roots.push_back(detail::Root{camera.ray(px, py), rng, offset});
        }
    if (settings.spectral > 0) spectral_weights(work);
    work.leaves.clear();
    transport.trace(work.roots, work.leaves, work.counters, work.trace);
    work.pixels.assign(static_cast<std::size_t>(x1 - x0), PixelSums{});
    for (std::size_t r = 0; r < work.roots.size(); ++r) {
        PixelSums& p = work.pixels[static_cast<std::size_t>(work.pixel_of_root[r])];
        p.segments += work.counters.segments[r];
        p.tail += work.counters.tail[r];
        const int object = work.counters.object[r];
        if (object >= 0) ++p.hits, ++p.object_hits[static_cast<std::size_t>(object)];
    }
    shade(work);
    const double inv = 1.0 / spp;
    for (int x = x0; x < x1; ++x) {
        const PixelSums& p = work.pixels[static_cast<std::size_t>(x - x0)];
        const glm::dvec3 tail = p.tail * (inv / std::max(settings.spectral, 1));  // spectral: per wavelength
        const double values[6] = {p.total.x * inv, p.total.y * inv, p.total.z * inv, p.hits * inv,
                                  static_cast<double>(p.segments), std::max(tail.x, std::max(tail.y, tail.z))};
        for (int k = 0; k < 6; ++k) image.at(x, y, k) = static_cast<float>(values[k]);
        for (int o = 0; o < 4; ++o)
            for (int k = 0; k < 3; ++k) image.at(x, y, kOrderBase + 3 * o + k) = static_cast<float>(p.orders[o][k] * inv);
        image.at(x, y, kObjectIdChannel) = static_cast<float>(pixel_object(p));
        for (int m = 0; m < 2; ++m)
            for (int k = 0; k < 3; ++k) image.at(x, y, kMetBase + 3 * m + k) = static_cast<float>(p.met[m][k] * inv);
        rays += p.segments;
    }
}

ReferenceRenderer::ReferenceRenderer(const Scene& scene, const RenderAssets& assets) {
    const auto start = std::chrono::steady_clock::now();
    m_impl = std::make_unique<Impl>(scene, assets);
    m_impl->build_seconds = seconds_since(start);
}

ReferenceRenderer::~ReferenceRenderer() = default;
ReferenceRenderer::ReferenceRenderer(ReferenceRenderer&&) noexcept = default;

const ReferenceSettings& ReferenceRenderer::settings() const { return m_impl->settings; }
const Camera& ReferenceRenderer::camera() const { return m_impl->camera; }
const RayCaster& ReferenceRenderer::caster() const { return m_impl->transport.caster(); }
double ReferenceRenderer::build_seconds() const { return m_impl->build_seconds; }

RayTree ReferenceRenderer::trace(const Ray& ray, std::uint64_t path_key) const {
    RayTree tree;
    const std::vector<detail::Root> roots{detail::Root{ray, CounterRng(path_key)}};
    std::vector<detail::Leaf> leaves;
    detail::TraceCounters c;
    detail::TraceWorkspace work;
    const detail::FlushDenormalsScope ftz;
    m_impl->transport.trace(roots, leaves, c, work);
    for (const detail::Leaf& l : leaves) tree.leaves.push_back(l.path);
    tree.tail = c.tail[0];
    tree.segments = c.segments[0];
    tree.object = c.object[0];
    tree.hit = tree.object >= 0;
    return tree;
}

glm::dvec3 ReferenceRenderer::radiance(const RayTree& tree) const {
    std::vector<glm::dmat3> weights;
    if (m_impl->settings.spectral > 0) sample_weights(m_impl->settings.spectral, 0.5, weights);
    glm::dvec3 sum(0.0);
    for (const PathLeaf& l : tree.leaves)
        sum += Impl::leaf_radiance(l, glm::dvec3(m_impl->environment.radiance(m_impl->lookup_direction(l), m_impl->settings.environment)),
                                   weights.data());
    return sum;
}

ReferenceImage ReferenceRenderer::render(const RenderOptions& options) const {
    const Impl& m = *m_impl;
    ReferenceImage out;
    out.image = Image(m.camera.width(), m.camera.height(), reference_channels());
    const int tiles_x = (out.image.width + kTile - 1) / kTile, tiles_y = (out.image.height + kTile - 1) / kTile;
    const int tiles = tiles_x * tiles_y;
    std::atomic<long long> rays{0};
    std::mutex progress_mutex;
    int done = 0;
    // One workspace per thread for the whole render: its buffers reach their working size on the
    // first tiles and are not allocated (and page-faulted) again for every range TBB hands out.
    tbb::enumerable_thread_specific<TileWorkspace> workspaces;
    const auto start = std::chrono::steady_clock::now();
    const auto body = [&](const tbb::blocked_range<int>& range) {
        const detail::FlushDenormalsScope ftz;
        TileWorkspace& work = workspaces.local();
        long long local = 0;
        for (int t = range.begin(); t != range.end(); ++t) {
            m.render_tile(t, tiles_x, out.image, work, local);
            if (options.progress) {
                const std::lock_guard<std::mutex> lock(progress_mutex);
                options.progress(++done, tiles);
            }
        }
        rays += local;
    };
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), body); });
    out.stats.render_seconds = seconds_since(start);
    out.stats.rays = rays.load();
    out.stats.samples = static_cast<long long>(out.image.width) * out.image.height * m.settings.spp;
    const int tail_channel = out.image.channel_index("tail");
    for (int y = 0; y < out.image.height; ++y)
        for (int x = 0; x < out.image.width; ++x)
            out.stats.max_tail = std::max(out.stats.max_tail, static_cast<double>(out.image.at(x, y, tail_channel)));
    out.stats.tail_radiance_bound = out.stats.max_tail * m.brightest;
    return out;
}

}  // namespace glassbench
