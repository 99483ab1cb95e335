// Pixel sampling and the stochastic mode: spp 1 is the pixel centre, the seed changes the jitter,
// stratified error falls at the stratified rate, and the path mode's expectation equals the split
// ray tree. Bitwise identity across runs and thread counts: tests/determinism/.
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "glassbench/scene/environment.h"
#include "glassbench/raytrace/reference.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

// The environment is built once outside: the property under test is the renderer's.
Image render_with_threads(const Scene& scene, const Environment& env, int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    return ReferenceRenderer(scene, env).render().image;
}

bool bitwise_equal(const Image& a, const Image& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

TEST(Sampling, OneSampleIsExactlyThePixelCentre) {
    const Scene scene = test::small_scene(16, 12);
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    const Image image = renderer.render().image;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x) {
            const glm::dvec3 l = renderer.radiance(renderer.trace(renderer.camera().ray(x + 0.5, y + 0.5)));
            for (int c = 0; c < 3; ++c) ASSERT_EQ(image.at(x, y, c), static_cast<float>(l[c])) << x << "," << y;
        }
}

TEST(Sampling, SeedChangesTheJitter) {
    Scene scene = test::small_scene(16, 16);
    scene.reference.spp = 4;
    const Environment env = Environment::load(scene);
    const Image a = render_with_threads(scene, env, 2);
    scene.reference.seed = 1;
    EXPECT_FALSE(bitwise_equal(a, render_with_threads(scene, env, 2)));
}

double rms_difference(const Image& a, const Image& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) sum += std::pow(double(a.at(x, y, c)) - b.at(x, y, c), 2);
    return std::sqrt(sum / (3.0 * a.width * a.height));
}

TEST(Sampling, StratifiedErrorFallsFasterThanMonteCarlo) {
    // Box filter over pixels cut by the silhouette and the refracted sky: stratified jitter gives an
    // RMS error ~ N^-0.75 for pixels with edges and ~ N^-1 for smooth ones, pure Monte Carlo
    // N^-0.5. The fitted log-log slope over N = 4 ... 256 must lie in [-1.25, -0.65].
    Scene scene = test::small_scene(16, 16);
    scene.environment.procedural = ProceduralEnv::sky;
    scene.camera.fov_y = 40.0;
    scene.reference.spp = 64 * 64;
    scene.reference.seed = 99;
    const Environment env = Environment::load(scene);
    const Image truth = render_with_threads(scene, env, 2);
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    const int ns[] = {2, 4, 8, 16};
    for (int n : ns) {
        scene.reference.spp = n * n;
        scene.reference.seed = 7;
        const double e = rms_difference(render_with_threads(scene, env, 2), truth);
        const double lx = std::log(double(n * n)), ly = std::log(e);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    const double k = 4.0, slope = (k * sxy - sx * sy) / (k * sxx - sx * sx);
    RecordProperty("slope", std::to_string(slope));
    EXPECT_LT(slope, -0.65);
    EXPECT_GT(slope, -1.25);
}

// Mean and standard error of the path-mode radiance of one camera ray over n keys.
void path_estimate(const ReferenceRenderer& r, const Ray& ray, int n, glm::dvec3& mean, glm::dvec3& se) {
    glm::dvec3 s(0.0), s2(0.0);
    for (int k = 0; k < n; ++k) {
        const glm::dvec3 l = r.radiance(r.trace(ray, sample_key(3, k, 0, n, 0)));
        s += l;
        s2 += l * l;
    }
    mean = s / double(n);
    se = glm::sqrt(glm::max(s2 / double(n) - mean * mean, glm::dvec3(0.0)) / double(n));
}

void expect_path_matches_split(Scene scene, const char* what) {
    const Environment env = Environment::load(scene);
    const ReferenceRenderer split(scene, env);
    scene.reference.mode = TransportMode::path;
    const ReferenceRenderer path(scene, env);
    for (double x : {0.0, 0.45, 0.8, 0.95}) {
        const Ray ray{glm::dvec3(0.0, 0.0, 4.0), glm::normalize(glm::dvec3(x / 4.0, 0.1 * x, -1.0))};
        const RayTree tree = split.trace(ray);
        const glm::dvec3 exact = split.radiance(tree);
        glm::dvec3 mean, se;
        path_estimate(path, ray, 20000, mean, se);
        // Deterministic keys, so this is not flaky; 5 standard errors bound the estimator's
        // deviation from its expectation with probability 1 - 6e-7 per channel. The cut tail
        // (<= 1e-6, radiance <= 1 here) is reached by so few paths that 20000 samples may hold
        // none of them, so it is added to the tolerance.
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(mean[c], exact[c], 5.0 * se[c] + tree.tail[c] + 1e-12) << what << " x=" << x << " c=" << c;
    }
}

TEST(PathMode, ExpectationEqualsTheSplitRayTree) {
    expect_path_matches_split(test::small_scene(), "glass");
    Scene mixed = test::small_scene();
    mixed.material().dispersion = glm::dvec3(1.45, 1.6, 1.9);
    mixed.material().absorption = glm::dvec3(0.2, 0.6, 1.0);
    expect_path_matches_split(mixed, "dispersion and absorption");
    Scene bubble = test::small_scene();
    bubble.material().ior = 1.0;
    bubble.material().ior_outside = 1.33;
    expect_path_matches_split(bubble, "bubble");
}

TEST(PathMode, IsActuallyStochastic) {
    // A path-mode sample follows one branch per interface, so it has fewer leaves and different keys
    // give different answers.
    Scene scene = test::small_scene();
    scene.reference.mode = TransportMode::path;
    const Environment env = Environment::load(scene);
    const ReferenceRenderer r(scene, env);
    const Ray ray{glm::dvec3(0.0, 0.0, 4.0), glm::normalize(glm::dvec3(0.15, 0.0, -1.0))};
    int distinct = 0;
    const glm::dvec3 first = r.radiance(r.trace(ray, 1));
    for (std::uint64_t k = 2; k < 50; ++k) {
        const RayTree t = r.trace(ray, k);
        EXPECT_LE(t.leaves.size(), 1u);  // 0 if the path was cut
        distinct += r.radiance(t) != first ? 1 : 0;
    }
    EXPECT_GT(distinct, 0);
}

}  // namespace
}  // namespace glassbench
