// An environment at a finite distance (environment.distance, .center): the reference looks each
// leaving ray up where it meets the environment's sphere. Checked against closed forms written
// here in long double, independently of environment_direction, and against the infinite limit.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

using LVec = long double[3];

// Where the ray o + t d (t > 0, o inside) meets the sphere |x - c| = R: the larger root of the
// quadratic, in long double. Returns the unit direction from c to that point.
glm::dvec3 closed_form_lookup(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, double radius) {
    LVec f = {static_cast<long double>(o.x) - c.x, static_cast<long double>(o.y) - c.y, static_cast<long double>(o.z) - c.z};
    const long double dd = static_cast<long double>(d.x) * d.x + static_cast<long double>(d.y) * d.y + static_cast<long double>(d.z) * d.z;
    const long double fd = f[0] * d.x + f[1] * d.y + f[2] * d.z;
    const long double ff = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    const long double t = (-fd + std::sqrt(fd * fd - dd * (ff - static_cast<long double>(radius) * radius))) / dd;
    LVec p = {f[0] + t * d.x, f[1] + t * d.y, f[2] + t * d.z};
    const long double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return {static_cast<double>(p[0] / len), static_cast<double>(p[1] / len), static_cast<double>(p[2] / len)};
}

// The "direction" environment's radiance (test_scenes.h): 0.5 (d + 1).
glm::dvec3 direction_radiance(const glm::dvec3& d) { return 0.5 * (d + 1.0); }

TEST(NearbyEnvironment, LookupDirectionIsWhereTheRayMeetsTheSphere) {
    EnvironmentSettings e;
    e.distance = 7.5;
    e.center = glm::dvec3(0.3, -1.2, 0.8);
    const glm::dvec3 origins[] = {glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(-3.0, 2.0, 1.0), glm::dvec3(0.3, -1.2, 8.29)};
    const glm::dvec3 dirs[] = {glm::normalize(glm::dvec3(1, 0, 0)), glm::normalize(glm::dvec3(-1, 2, 0.5)),
                               glm::normalize(glm::dvec3(0.1, -0.2, -1)), glm::normalize(glm::dvec3(0.0, 0.0, 1.0))};
    for (const auto& o : origins)
        for (const auto& d : dirs) {
            const glm::dvec3 got = environment_direction(e, o, d), want = closed_form_lookup(o, d, e.center, e.distance);
            // Double against long double over distances of ~10: a few ulps of 1.
            EXPECT_LT(glm::length(got - want), 1e-14) << o.x << "," << o.y << "," << o.z;
        }
    e.distance = std::numeric_limits<double>::infinity();
    EXPECT_EQ(environment_direction(e, origins[2], dirs[1]), dirs[1]);  // infinitely distant: the direction itself
}

TEST(NearbyEnvironment, AMillionRadiiAwayItIsTheInfiniteEnvironment) {
    Scene infinite = test::small_scene(32, 32);
    Scene far = infinite;
    far.environment.distance = 1e6;
    const Environment env = Environment::load(infinite);
    const Image a = ReferenceRenderer(infinite, env).render().image, b = ReferenceRenderer(far, env).render().image;
    // Every leaving ray starts within |f| <= 4.2 of the centre (the eye at 4, the sphere of radius
    // 1), so its lookup turns by at most 4.2e-6 rad and the direction environment's radiance,
    // 0.5 (d + 1), moves by at most 2.1e-6 per channel; a clear glass pixel's weights sum to 1 (less
    // the cut tail). The mean over R, G, B of 0.5 (d + 1) is at least 0.5 - sqrt(3)/6 = 0.21, so
    // the ratio below stays under 2.1e-6 / 0.21 = 1e-5.
    double worst = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            double diff = 0.0, mean = 0.0;
            for (int c = 0; c < 3; ++c) {
                diff = std::max(diff, std::abs(double(a.at(x, y, c)) - b.at(x, y, c)));
                mean += a.at(x, y, c) / 3.0;
            }
            worst = std::max(worst, diff / mean);
        }
    RecordProperty("worst_relative", std::to_string(worst));
    EXPECT_LE(worst, 1e-5);
    EXPECT_GT(worst, 0.0);  // the distance is used at all
}

TEST(NearbyEnvironment, OffCentreMirrorReflectsWhatTheSphereAroundItShows) {
    Scene s = test::small_scene(48, 48);
    s.material().kind = MaterialKind::mirror;
    s.sphere().center = glm::dvec3(0.6, 0.2, 0.0);
    s.environment.distance = 5.0;
    s.environment.center = glm::dvec3(-0.5, 0.3, 0.2);
    const Environment env = Environment::load(s);
    const Image image = ReferenceRenderer(s, env).render().image;
    const Camera camera(s.camera);
    int mirrored = 0;
    double worst = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Ray ray = camera.ray(x + 0.5, y + 0.5);
            const glm::dvec3 f = ray.origin - s.sphere().center;
            const double b = glm::dot(f, ray.direction), disc = b * b - (glm::dot(f, f) - 1.0);
            if (std::abs(disc) < 1e-6) continue;  // tangent rays: hit or miss is a rounding decision
            glm::dvec3 origin = ray.origin, direction = ray.direction;
            if (disc > 0.0) {  // an ideal mirror: the whole path is the one reflection
                origin = ray.origin + (-b - std::sqrt(disc)) * ray.direction;
                const glm::dvec3 n = glm::normalize(origin - s.sphere().center);
                direction = ray.direction - 2.0 * glm::dot(ray.direction, n) * n;
                ++mirrored;
            }
            const glm::dvec3 want = direction_radiance(closed_form_lookup(origin, direction, s.environment.center, s.environment.distance));
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(image.at(x, y, c) - want[c]));
        }
    ASSERT_GT(mirrored, 300);
    // The image stores float: half an ulp of values below 1 is 6e-8; the directions agree to 1e-14.
    EXPECT_LE(worst, 1e-7);
}

double mean_abs_difference(const Image& a, const Image& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) sum += std::abs(double(a.at(x, y, c)) - b.at(x, y, c));
    return sum / (3.0 * a.width * a.height);
}

TEST(NearbyEnvironment, MovingCameraAndSphereTogetherChangesTheImageOnlyWhenTheEnvironmentIsNear) {
    // At infinity only directions matter: moving the eye, its target and the glass by one offset
    // renders the same image (up to the rounding of the moved coordinates). On a nearby sphere the
    // leaving rays meet it elsewhere: the parallax the seed's technique cannot show.
    Scene s = test::small_scene(32, 32);
    const glm::dvec3 offset(1.5, -0.5, 0.8);
    Scene moved = s;
    moved.camera.eye += offset;
    moved.camera.target += offset;
    moved.sphere().center += offset;
    const Environment env = Environment::load(s);
    const auto render = [&](const Scene& scene) { return ReferenceRenderer(scene, env).render().image; };
    EXPECT_LT(mean_abs_difference(render(s), render(moved)), 1e-7);  // float rounding of a few pixels
    s.environment.distance = moved.environment.distance = 8.0;
    const double parallax = mean_abs_difference(render(s), render(moved));
    RecordProperty("parallax_mean_abs", std::to_string(parallax));
    EXPECT_GT(parallax, 1e-3);
}

}  // namespace
}  // namespace glassbench
