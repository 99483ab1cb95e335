// The seed's programs keep their known failures, exposed in the flag channels: refract() at total
// internal reflection (undefined with the guard off, reflected with it on), the saturating
// empirical Fresnel coefficient, and the pieces that must still be exact (normal map, dispersion
// with equal indices, exact single-interface Fresnel).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/scene/normal_map.h"
#include "glassbench/raster/raster.h"
#include "raster_test_support.h"

namespace glassbench::test {
namespace {

using glm::dvec3;

// A bubble: the sphere's index below the surrounding medium's, so refract() meets total internal
// reflection where sin(incidence) > ior / ior_outside.
Scene bubble_scene(bool guard) {
    Scene s = small_scene(96, "refract");
    s.material().ior = 1.0;
    s.material().ior_outside = 1.33;
    s.raster.geometry = GeometryMode::analytic;
    s.raster.guard_tir = guard;
    return s;
}

// Pixels whose centre ray hits the sphere and satisfies `counts(I.N)` (double precision).
long count_object_pixels(const Scene& s, const std::function<bool(double i_dot_n)>& counts) {
    const Camera camera(s.camera);
    long n = 0;
    for (int j = 0; j < s.camera.height; ++j)
        for (int i = 0; i < s.camera.width; ++i) {
            const Ray ray = camera.ray(i + 0.5, j + 0.5);
            const double t = hit_sphere(ray, s.sphere());
            if (t > 0.0) n += counts(glm::dot(ray.direction, glm::normalize(ray.origin + t * ray.direction - s.sphere().center)));
        }
    return n;
}

// Object pixels whose centre ray meets total internal reflection at the entry.
long expected_tir_pixels(const Scene& s) {
    const double eta = s.material().ior_outside / s.material().ior;
    return count_object_pixels(s, [&](double d) { return 1.0 - eta * eta * (1.0 - d * d) < 0.0; });
}

TEST(SeedRefract, TotalInternalReflectionIsFlaggedUndefinedWithoutTheGuard) {
    const Scene s = bubble_scene(false);
    const Environment env = Environment::load(s);
    const Image image = render_raster(s, env);
    const RasterStats st = raster_stats(image);
    const long expected = expected_tir_pixels(s);
    ASSERT_GT(expected, 500);  // a wide ring: critical angle asin(1/1.33) = 49 degrees
    // Float rounding decides the pixels right at the critical angle: a ring of ~1% either way.
    EXPECT_NEAR(static_cast<double>(st.tir_pixels), expected, 0.01 * expected);
    EXPECT_EQ(st.undefined_pixels, st.tir_pixels);
    // What llvmpipe returns for the zero vector: the centre of the +Z face (cube_map.h), so every
    // undefined pixel shows that one colour.
    const glm::vec3 zero_lookup = env.cube().sample(glm::vec3(0.0f));
    const int und = image.channel_index("undefined");
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i)
            if (image.at(i, j, und) > 0.0f) {
                for (int c = 0; c < 3; ++c) ASSERT_NEAR(image.at(i, j, c), zero_lookup[c], 1e-6) << i << "," << j;
            }
}

TEST(SeedRefract, TheGuardReflectsAtTotalInternalReflectionAndLeavesNothingUndefined) {
    const Scene s = bubble_scene(true);
    const Environment env = Environment::load(s);
    const Image image = render_raster(s, env);
    const RasterStats st = raster_stats(image);
    EXPECT_EQ(st.undefined_pixels, 0u);
    EXPECT_NEAR(static_cast<double>(st.tir_pixels), expected_tir_pixels(s), 0.01 * expected_tir_pixels(s));
    // Guarded pixels show the mirror reflection (float shader vs double CPU: 1e-3 on this sky).
    const Camera camera(s.camera);
    const int tir = image.channel_index("tir");
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            if (image.at(i, j, tir) == 0.0f) continue;
            const Ray ray = camera.ray(i + 0.5, j + 0.5);
            const dvec3 n = glm::normalize(ray.origin + hit_sphere(ray, s.sphere()) * ray.direction);
            const glm::vec3 mirror = env.radiance(glm::vec3(ray.direction - 2.0 * glm::dot(ray.direction, n) * n));
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(image.at(i, j, c), mirror[c], 1e-3) << i << "," << j;
        }
}

TEST(SeedRefract, OrdinaryGlassNeverMeetsTotalInternalReflection) {
    Scene s = bubble_scene(false);
    s.material().ior = 1.52;
    s.material().ior_outside = 1.0003;
    const RasterStats st = raster_stats(render_raster(s, Environment::load(s)));
    EXPECT_GT(st.object_pixels, 1000u);
    EXPECT_EQ(st.tir_pixels, 0u);
    EXPECT_EQ(st.undefined_pixels, 0u);
}

// Object pixels where bias + scale (1 + I.N)^power leaves [0, 1].
long expected_clamped_pixels(const Scene& s) {
    const auto& f = s.material().fresnel_approx;
    return count_object_pixels(s, [&](double d) {
        const double k = f.bias + f.scale * std::pow(1.0 + d, f.power);
        return k > 1.0 || k < 0.0;
    });
}

TEST(SeedFresnel, TheSeedsScaleFourSaturatesTheCoefficientOnTheRim) {
    // Seed figure 11: bias 0.1, scale 4, power 5. k > 1 once (1 + I.N)^5 > 0.225, i.e. I.N > -0.26.
    Scene s = small_scene(96, "fresnel");
    s.raster.geometry = GeometryMode::analytic;
    s.material().fresnel_approx = {0.1, 4.0, 5.0};
    const RasterStats st = raster_stats(render_raster(s, Environment::load(s)));
    const long expected = expected_clamped_pixels(s);
    ASSERT_GT(expected, 100);
    EXPECT_NEAR(static_cast<double>(st.fresnel_clamped_pixels), expected, 0.02 * expected);
}

TEST(SeedFresnel, TheDefaultCoefficientNeverClamps) {
    // bias 0, scale 1, power 5: k = (1 + I.N)^5 stays in [0, 1] on a smooth sphere.
    Scene s = small_scene(96, "fresnel");
    s.raster.geometry = GeometryMode::analytic;
    const RasterStats st = raster_stats(render_raster(s, Environment::load(s)));
    EXPECT_GT(st.object_pixels, 1000u);
    EXPECT_EQ(st.fresnel_clamped_pixels, 0u);
    EXPECT_EQ(st.undefined_pixels, 0u);
}

TEST(SeedDispersion, EqualChannelIndicesGiveTheFresnelImageBitForBit) {
    Scene s = small_scene(64, "fresnel");
    s.material().dispersion = dvec3(s.material().ior);
    const Environment env = Environment::load(s);
    const Image fresnel = render_raster(s, env);
    s.raster.method = "dispersion";
    const Image dispersion = render_raster(s, env);
    ASSERT_EQ(fresnel.pixels.size(), dispersion.pixels.size());
    EXPECT_EQ(std::memcmp(fresnel.pixels.data(), dispersion.pixels.data(), fresnel.pixels.size() * sizeof(float)), 0);
}

TEST(SeedDispersion, DistinctIndicesSeparateTheChannels) {
    // With the R index below the B index the red refraction bends less: the channels come from
    // different directions, so some object pixels differ from the single-index image per channel.
    Scene s = small_scene(64, "dispersion");
    s.material().dispersion = dvec3(1.50, 1.52, 1.56);
    const Environment env = Environment::load(s);
    const Image disp = render_raster(s, env);
    s.material().dispersion = dvec3(1.52);
    const Image plain = render_raster(s, env);
    double red = 0.0, green = 0.0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            red += std::abs(disp.at(i, j, 0) - plain.at(i, j, 0));
            green += std::abs(disp.at(i, j, 1) - plain.at(i, j, 1));
        }
    EXPECT_GT(red, 1.0);          // summed over the ~800 object pixels of the sky
    EXPECT_LT(green, 1e-3 * red);  // the green index is unchanged
}

TEST(NormalMap, BumpedReflectionMatchesTheCpuFrameAndSampler) {
    // The shader's per-fragment UV frame and GL bilinear normal-map lookup against sphere_frame,
    // NormalMap::sample and perturb_normal in double. Float atan and texture coordinates leave
    // ~1e-5 in the normal; the sky's sun (radiance 40) turns that into a mean of ~3e-5 (measured),
    // while llvmpipe's coarse acos() (not used, normal_map.glsl) gave 2e-3.
    Scene s = small_scene(128, "reflect");
    s.raster.geometry = GeometryMode::analytic;
    s.material().normal_map.builtin = "waves";
    s.material().normal_map.strength = 2.0;
    const Environment env = Environment::load(s);
    const NormalMap map = NormalMap::builtin("waves");
    const Image image = render_raster(s, RenderAssets(env, &map));
    const Camera camera(s.camera);
    const DiffStats d = compare_to(
        image,
        [&](int i, int j) {
            const Ray ray = camera.ray(i + 0.5, j + 0.5);
            const SurfaceFrame f = sphere_frame(ray.origin + hit_sphere(ray, s.sphere()) * ray.direction);
            const dvec3 n = perturb_normal(f, dvec3(map.sample(f.u, f.v)), 2.0);
            return env.radiance(glm::vec3(ray.direction - 2.0 * glm::dot(ray.direction, n) * n));
        },
        [&](int i, int j) { return image.at(i, j, 3) == 1.0f && hit_sphere(camera.ray(i + 0.5, j + 0.5), s.sphere()) > 0.0; });
    ASSERT_GT(d.pixels, 3000);
    EXPECT_LE(d.mean_abs, 2e-4);
    ::testing::Test::RecordProperty("normal_map_reflect", fmt::format("mean {:.3g} max {:.3g}", d.mean_abs, d.max_abs));
}

TEST(FresnelExact, MatchesTheExactSingleInterfaceMix) {
    // colour = F reflect + (1 - F) refract with the unpolarised exact F, one refraction.
    Scene s = small_scene(96, "fresnel-exact");
    s.raster.geometry = GeometryMode::analytic;
    const Environment env = Environment::load(s);
    const Image image = render_raster(s, env);
    const Camera camera(s.camera);
    const double n1 = s.material().ior_outside, n2 = s.material().ior;
    const DiffStats d = compare_to(
        image,
        [&](int i, int j) {
            const Ray ray = camera.ray(i + 0.5, j + 0.5);
            const dvec3 n = glm::normalize(ray.origin + hit_sphere(ray, s.sphere()) * ray.direction);
            const double c = -glm::dot(ray.direction, n), eta = n1 / n2;
            const double ct = std::sqrt(1.0 - eta * eta * (1.0 - c * c));
            const double rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct), rp = (n1 * ct - n2 * c) / (n1 * ct + n2 * c);
            const double f = 0.5 * (rs * rs + rp * rp);
            const glm::vec3 refl = env.radiance(glm::vec3(ray.direction + 2.0 * c * n));
            const glm::vec3 refr = env.radiance(glm::vec3(eta * ray.direction + (eta * c - ct) * n));
            return glm::vec3(f) * refl + glm::vec3(1.0 - f) * refr;
        },
        [&](int i, int j) { return image.at(i, j, 3) == 1.0f && hit_sphere(camera.ray(i + 0.5, j + 0.5), s.sphere()) > 0.0; });
    ASSERT_GT(d.pixels, 1500);
    EXPECT_LE(d.mean_abs, 1e-4);  // float shader arithmetic only
}

}  // namespace
}  // namespace glassbench::test

// A colour that overflowed to NaN or infinity is counted undefined even though no program flag
// saw it coming, so the note's count never reads 0 over a NaN frame.
TEST(RasterStats, ANonFiniteColourCountsAsUndefined) {
    using namespace glassbench;
    Image image(3, 1, raster_channels());
    const int coverage = image.channel_index("coverage");
    for (int x = 0; x < 3; ++x) image.at(x, 0, coverage) = 1.0f;
    image.at(0, 0, 1) = std::nanf("");
    image.at(1, 0, 2) = INFINITY;
    const RasterStats st = raster_stats(image);
    EXPECT_EQ(st.object_pixels, 3u);
    EXPECT_EQ(st.undefined_pixels, 2u);
}
