// Method two-sided (Wyman 2005's image-space second refraction) against sphere-exact with 0 internal
// bounces on the analytic unit glass sphere, where both follow the same two interfaces and differ
// only by Wyman's estimate of the distance to the exit; a closed mesh (the torus) and a UV-sphere
// mesh drawn with the method. The numbers each test records are the ones docs/raster.md quotes.
//
// The distance approximation on a sphere of radius r. An eye ray with impact parameter b meets the
// sphere at incidence theta_i, sin theta_i = b / r, and refracts to theta_t, sin theta_t = eta
// sin theta_i (eta = ior_outside / ior). Its chord inside is exactly L = 2 r cos theta_t. The method
// takes d_V = 2 r cos theta_i (the eye ray's own chord: front and back depth at the pixel) and
// d_N = 2 r (the chord along the normal is the diameter), so with rho = theta_t / theta_i
//     d = rho 2 r cos theta_i + (1 - rho) 2 r,   d - L = 2 r (rho cos theta_i + 1 - rho - cos theta_t).
// Both are exact at b = 0; expanding cos to second order, d - L = r theta_t (theta_t - theta_i) +
// O(theta^4) = r eta (eta - 1) theta_i^2: the estimate falls short by 0.225 r theta_i^2 for glass of
// 1.52. The estimated exit point P2' = P1 + d T1 is inside the sphere; the back-face texture at its
// projection holds the back face Q on the eye ray through P2', so the exit normal is Q's instead of
// P2's, off by the angle |Q - P2| / r, and the exit direction moves by about
// (n_in cos theta_a / (n_out cos theta_b) - 1) times that (Snell's law differentiated at the exit,
// theta_a and theta_b the inner and outer angles), with the transmittance 1 - R2 moving with it.
// exit_model() evaluates exactly this geometry in double for each pixel's ray: the exit-direction
// error eps(b) and the transmittance difference dw(b). With the procedural "direction" environment,
// radiance 0.5 (d + 1), a channel changes by at most 0.5 |d - d'| <= 0.5 eps, so a pixel's largest
// channel difference is bounded by 0.5 eps + dw (radiance components are at most 1) plus the floor
// of float arithmetic and of the bilinear back-face texture (kFloor below).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/raster/raster.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/validate.h"
#include "raster_test_support.h"

namespace glassbench::test {
namespace {

using glm::dvec3;

double angle(const dvec3& a, const dvec3& b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

// Far root of o + t u (u unit) with the sphere.
double far_root(const dvec3& o, const dvec3& u, const SphereSettings& s) {
    const dvec3 f = o - s.center;
    const double b = glm::dot(f, u);
    return -b + std::sqrt(std::max(b * b - glm::dot(f, f) + s.radius * s.radius, 0.0));
}

struct ExitError {
    double impact = 0.0;     // b / r
    double distance = 0.0;   // d - L, in units of r
    double direction = 0.0;  // eps: angle between the true and the estimated exit directions
    double weight = 0.0;     // dw: |difference of the transmittances (1 - R1)(1 - R2)|, mean of s and p
};

// The method's geometry in double for the eye ray `ray` meeting the sphere at t (module comment).
ExitError exit_model(const Ray& ray, double t, const SphereSettings& s, double n_out, double n_in) {
    const double r = s.radius;
    const dvec3 p1 = ray.origin + t * ray.direction, n1 = (p1 - s.center) / r;
    const double theta_i = angle(-ray.direction, n1);
    const dvec3 t1 = refract_dir(ray.direction, n1, n_out / n_in);
    const double theta_t = angle(t1, -n1);
    const double rho = theta_i > 1e-9 ? theta_t / theta_i : n_out / n_in;
    const double chord = 2.0 * r * std::cos(theta_t);
    const double d = rho * 2.0 * r * std::cos(theta_i) + (1.0 - rho) * 2.0 * r;
    const dvec3 p2 = p1 + chord * t1, n2 = (p2 - s.center) / r;
    const dvec3 p2_est = p1 + d * t1;
    const dvec3 u = glm::normalize(p2_est - ray.origin);  // the eye ray through P2''s projection
    const dvec3 q = ray.origin + far_root(ray.origin, u, s) * u, n2_est = (q - s.center) / r;
    const auto out = [&](const dvec3& n) { return refract_dir(t1, -n, n_in / n_out); };
    const auto weight = [&](const dvec3& n) {
        const glm::dvec2 a = fresnel(std::cos(theta_i), n_out, n_in), b = fresnel(glm::dot(t1, n), n_in, n_out);
        return 0.5 * ((1.0 - a.x) * (1.0 - b.x) + (1.0 - a.y) * (1.0 - b.y));
    };
    ExitError e;
    e.impact = std::sin(theta_i);
    e.distance = (d - chord) / r;
    e.direction = angle(out(n2), out(n2_est));
    e.weight = std::abs(weight(n2) - weight(n2_est));
    return e;
}

// The analytic unit glass sphere at distance 4, pixel centres (MSAA 1), the "direction" environment
// at face size 256.
Scene glass_scene(const std::string& method) {
    Scene s = small_scene(160, method);
    s.environment.procedural = ProceduralEnv::direction;
    s.environment.face_size = 256;
    s.raster.geometry = GeometryMode::analytic;
    s.raster.msaa = 1;
    s.raster.bounces = 0;
    return s;
}

// The largest channel difference per pixel over the pixels both images cover fully.
struct PixelDiff {
    int x, y;
    double diff;
};
std::vector<PixelDiff> pixel_diffs(const Image& a, const Image& b) {
    std::vector<PixelDiff> out;
    const int ca = a.channel_index("coverage"), cb = b.channel_index("coverage");
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (a.at(x, y, ca) != 1.0f || b.at(x, y, cb) != 1.0f) continue;
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(a.at(x, y, c)) - b.at(x, y, c)));
            out.push_back({x, y, worst});
        }
    return out;
}

double mean_diff(const std::vector<PixelDiff>& d) {
    double sum = 0.0;
    for (const PixelDiff& p : d) sum += p.diff;
    return d.empty() ? 0.0 : sum / d.size();
}

// Float arithmetic in both programs (directions and colours to about 1e-6) and the back-face
// texture's bilinear exit normal (texels about 1/50 rad of normal apart: interpolation error about
// (1/50)^2 / 8 = 5e-5 rad, 2.5e-5 of a channel): 1e-4 is four times their sum. Measured: no pixel
// with b <= r / 2 exceeds the model's 0.5 eps + dw (largest excess <= 1e-6).
constexpr double kFloor = 1e-4;

TEST(TwoSided, OnTheGlassSphereItsErrorAgainstSphereExactIsTheDistanceApproximations) {
    const Scene exact_scene = glass_scene("sphere-exact"), scene = glass_scene(kTwoSidedMethod);
    const Environment env = Environment::load(scene);
    const Image exact = render_raster(exact_scene, env), two_sided = render_raster(scene, env);
    const Camera camera(scene.camera);
    const double n_out = scene.material().ior_outside, n_in = scene.material().ior;
    double worst_tight = 0.0, worst_excess = -1.0, model_tight = 0.0;
    long tight = 0;
    for (const PixelDiff& p : pixel_diffs(exact, two_sided)) {
        const Ray ray = camera.ray(p.x + 0.5, p.y + 0.5);
        const double t = hit_sphere(ray, scene.sphere());
        if (t < 0.0) continue;
        const ExitError e = exit_model(ray, t, scene.sphere(), n_out, n_in);
        if (e.impact > 0.5) continue;  // where the approximation is tight: b <= r / 2
        const double bound = 0.5 * e.direction + e.weight + kFloor;
        EXPECT_LE(p.diff, bound) << "pixel " << p.x << "," << p.y << " b/r " << e.impact;
        worst_tight = std::max(worst_tight, p.diff);
        worst_excess = std::max(worst_excess, p.diff - (0.5 * e.direction + e.weight));
        model_tight = std::max(model_tight, 0.5 * e.direction + e.weight);
        ++tight;
    }
    EXPECT_GT(tight, 2000);
    RecordProperty("tight_pixels", std::to_string(tight));
    RecordProperty("tight_max_diff", std::to_string(worst_tight));
    RecordProperty("tight_max_model_bound", std::to_string(model_tight));
    RecordProperty("tight_max_excess_over_model", std::to_string(worst_excess));
}

// The derivation's numbers at a few impact parameters (the eye at distance 4), recorded for the
// docs, and its leading term: d - L = r eta (eta - 1) theta_i^2 to within the fourth-order rest.
TEST(TwoSided, TheDistanceEstimateFallsShortAsEtaEtaMinusOneThetaSquared) {
    const Scene scene = glass_scene(kTwoSidedMethod);
    const double n_out = scene.material().ior_outside, n_in = scene.material().ior, eta = n_out / n_in;
    const dvec3 eye = Camera(scene.camera).eye();
    for (const double b : {0.05, 0.1, 0.25, 0.5, 0.75, 0.9}) {
        // A ray from the eye whose perpendicular distance to the centre is b.
        const double dist = glm::length(eye), along = std::sqrt(dist * dist - b * b);
        const dvec3 axis = -eye / dist, side(1.0, 0.0, 0.0);
        const dvec3 dir = glm::normalize(along * axis + b * side);  // |eye x dir| = b
        Ray ray{eye, dir};
        const ExitError e = exit_model(ray, hit_sphere(ray, scene.sphere()), scene.sphere(), n_out, n_in);
        EXPECT_NEAR(e.impact, b, 1e-9);
        const double theta = std::asin(b);
        if (b <= 0.25) {
            EXPECT_NEAR(e.distance, eta * (eta - 1.0) * theta * theta, 0.05 * std::abs(eta * (eta - 1.0)) * theta * theta) << b;
        }
        RecordProperty(fmt::format("b_{:g}_distance_error", b), std::to_string(e.distance));
        RecordProperty(fmt::format("b_{:g}_direction_error", b), std::to_string(e.direction));
        RecordProperty(fmt::format("b_{:g}_weight_error", b), std::to_string(e.weight));
    }
}

// Over the whole sphere the second refraction matters more than the distance estimate: two-sided
// is nearer sphere-exact (0 bounces) than the seed's single refraction and fresnel-exact.
TEST(TwoSided, IsCloserToSphereExactThanTheSingleRefractionsOverTheWholeSphere) {
    const Environment env = Environment::load(glass_scene("refract"));
    const Image exact = render_raster(glass_scene("sphere-exact"), env);
    const double two_sided = mean_diff(pixel_diffs(exact, render_raster(glass_scene(kTwoSidedMethod), env)));
    const double refract = mean_diff(pixel_diffs(exact, render_raster(glass_scene("refract"), env)));
    const double fresnel_exact = mean_diff(pixel_diffs(exact, render_raster(glass_scene("fresnel-exact"), env)));
    RecordProperty("whole_two_sided", std::to_string(two_sided));
    RecordProperty("whole_refract", std::to_string(refract));
    RecordProperty("whole_fresnel_exact", std::to_string(fresnel_exact));
    EXPECT_LT(two_sided, refract);
    EXPECT_LT(two_sided, fresnel_exact);
}

// The error in rings of impact parameter b / r (tenths): it grows toward the silhouette as the
// derivation's model does, and beyond about b = 0.85 r the estimated exit normal turns the exit
// totally internally reflecting, where the method falls back to the single refraction. Recorded
// per ring: two-sided's and fresnel-exact's mean difference from sphere-exact, the model's mean
// bound and two-sided's fraction of tir pixels.
TEST(TwoSided, ItsErrorGrowsTowardTheSilhouette) {
    const Scene scene = glass_scene(kTwoSidedMethod);
    const Environment env = Environment::load(scene);
    const Image exact = render_raster(glass_scene("sphere-exact"), env), two_sided = render_raster(scene, env);
    const Image single = render_raster(glass_scene("fresnel-exact"), env);
    const Camera camera(scene.camera);
    const int tir = two_sided.channel_index("tir");
    std::vector<double> two(10), one(10), model(10), tir_fraction(10);
    std::vector<long> pixels(10);
    const std::vector<PixelDiff> d2 = pixel_diffs(exact, two_sided), d1 = pixel_diffs(exact, single);
    ASSERT_EQ(d2.size(), d1.size());
    for (std::size_t k = 0; k < d2.size(); ++k) {
        const Ray ray = camera.ray(d2[k].x + 0.5, d2[k].y + 0.5);
        const double t = hit_sphere(ray, scene.sphere());
        if (t < 0.0) continue;
        const ExitError e = exit_model(ray, t, scene.sphere(), scene.material().ior_outside, scene.material().ior);
        const auto ring = static_cast<std::size_t>(std::min(9, static_cast<int>(e.impact * 10.0)));
        two[ring] += d2[k].diff;
        one[ring] += d1[k].diff;
        model[ring] += 0.5 * e.direction + e.weight;
        tir_fraction[ring] += two_sided.at(d2[k].x, d2[k].y, tir);
        ++pixels[ring];
    }
    for (std::size_t r = 0; r < 10; ++r) {
        ASSERT_GT(pixels[r], 50) << r;
        const double n = static_cast<double>(pixels[r]);
        RecordProperty(fmt::format("ring_{}_two_sided", r), std::to_string(two[r] / n));
        RecordProperty(fmt::format("ring_{}_fresnel_exact", r), std::to_string(one[r] / n));
        RecordProperty(fmt::format("ring_{}_model", r), std::to_string(model[r] / n));
        RecordProperty(fmt::format("ring_{}_tir", r), std::to_string(tir_fraction[r] / n));
        if (r > 0) {
            EXPECT_GT(two[r] / n, two[r - 1] / pixels[r - 1]) << r;
        }
        if (r < 5) {  // the model's exit angle stays far below critical
            EXPECT_EQ(tir_fraction[r], 0.0) << r;
        }
    }
}

// The scene's object replaced by a placed mesh (mesh geometry).
Scene with_mesh(Scene s, const std::string& name, const glm::dvec3& rotate_deg) {
    ObjectSettings& o = s.objects.front();
    o.shape = ShapeKind::mesh;
    o.mesh.file = name;
    o.mesh.transform.rotate_deg = rotate_deg;
    s.objects_listed = true;
    s.raster.geometry = GeometryMode::mesh;
    return s;
}

// The torus, a closed non-convex mesh, tilted so that the view passes through its hole and its
// tube: every pixel finite, nothing undefined, and the second refraction visible against
// fresnel-exact.
TEST(TwoSided, RendersAClosedTorusFinite) {
    const Scene scene = with_mesh(glass_scene(kTwoSidedMethod), "torus (generated)", glm::dvec3(60.0, 0.0, 0.0));
    const std::vector<TriangleMesh> meshes{place_mesh(torus_mesh(0.7, 0.3, 128, 64), scene.objects.front().mesh)};
    check_scene_geometry(scene, meshes);
    const Environment env = Environment::load(scene);
    const RenderAssets assets(env, nullptr, &meshes);
    const Image image = render_raster(scene, assets);
    const RasterStats stats = raster_stats(image);
    EXPECT_GT(stats.object_pixels, 3000u);
    EXPECT_EQ(stats.undefined_pixels, 0u);  // counts NaN and infinite colours too
    Scene single = scene;
    single.raster.method = "fresnel-exact";
    const double moved = mean_diff(pixel_diffs(image, render_raster(single, assets)));
    RecordProperty("torus_vs_fresnel_exact", std::to_string(moved));
    RecordProperty("torus_tir_pixels", std::to_string(stats.tir_pixels));
    EXPECT_GT(moved, 0.01);  // the exit refraction moves the image by far more than rounding
}

// The unit sphere as a 256 x 128 UV mesh object: d_N by inward_thickness (the diameter, to
// rounding), the normals interpolated over flat triangles. Against the analytic sphere the
// difference is the tessellation's: normals and positions off by at most about (2 pi / 256)^2 / 8
// = 8e-5 rad and r, amplified at most about 3 times through two refractions and the exit estimate,
// 0.5 of a channel per radian: 5e-4 at most on average (measured 8.7e-5); silhouette pixels are
// left out (full coverage in both).
TEST(TwoSided, AUvSphereMeshApproximatesTheAnalyticSphere) {
    const Scene analytic = glass_scene(kTwoSidedMethod);
    Scene mesh = with_mesh(analytic, "uv sphere (generated)", glm::dvec3(0.0));
    SphereSettings tessellated = analytic.sphere();
    tessellated.segments = 256;
    tessellated.rings = 128;
    const std::vector<TriangleMesh> meshes{uv_sphere_mesh(tessellated)};
    check_scene_geometry(mesh, meshes);
    const Environment env = Environment::load(analytic);
    const RenderAssets assets(env, nullptr, &meshes);
    const Image reference = render_raster(analytic, env);
    const double mesh_error = mean_diff(pixel_diffs(reference, render_raster(mesh, assets)));
    Scene single = analytic;
    single.raster.method = "fresnel-exact";
    const double single_error = mean_diff(pixel_diffs(reference, render_raster(single, env)));
    RecordProperty("uv_mesh_vs_analytic", std::to_string(mesh_error));
    RecordProperty("fresnel_exact_vs_analytic", std::to_string(single_error));
    EXPECT_LT(mesh_error, 5e-4);
    EXPECT_LT(mesh_error, 0.1 * single_error);
}

}  // namespace
}  // namespace glassbench::test
