// The dynamic-cube method (fresnel-exact looking its rays up in each object's own cube map of the
// rest of the scene, rendered from the object's centre) against the reference: two mirror spheres
// that reflect each other, one object alone (where the cube holds only the environment), a
// non-convex mirror torus (self-reflection stays missing) and the centre-of-projection error.
// The numbers each test records are the ones docs/raster.md quotes ("dynamic-cube").
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/validate.h"

namespace glassbench {
namespace {

ObjectSettings mirror_sphere(const glm::dvec3& centre, double radius) {
    ObjectSettings o;
    o.sphere.center = centre;
    o.sphere.radius = radius;
    o.material.kind = MaterialKind::mirror;
    return o;
}

// A mirror sphere of radius r at the origin beside a unit mirror sphere whose surface is 0.8 away,
// the camera 8 r in front and a little above the small one; pixel centres on both sides (spp 1,
// no MSAA), the analytic silhouette, and the reference reading the raster's cube map, so that what
// differs is what each mirror sees of the other.
Scene mirror_pair(double r, double gap = 0.8) {
    Scene s;
    s.source = "<dynamic-cube>";
    s.camera.eye = glm::dvec3(0.0, 1.2 * r, 8.0 * r);
    s.camera.target = glm::dvec3(0.0);
    s.camera.width = 128;
    s.camera.height = 96;
    s.environment.kind = EnvironmentKind::procedural;
    s.environment.procedural = ProceduralEnv::direction;  // every direction its own colour
    s.environment.face_size = 256;
    s.objects = {mirror_sphere(glm::dvec3(0.0), r), mirror_sphere(glm::dvec3(r + gap + 1.0, 0.0, 0.0), 1.0)};
    s.objects_listed = true;
    s.reference.spp = 1;
    s.reference.environment = EnvironmentLookup::cube;
    s.raster.msaa = 1;
    s.raster.geometry = GeometryMode::analytic;
    return s;
}

// Two unit mirror spheres whose centres are `distance` apart, both in view.
Scene equal_pair(double distance) {
    Scene s = mirror_pair(1.0);
    s.objects = {mirror_sphere(glm::dvec3(-distance / 2, 0.0, 0.0), 1.0), mirror_sphere(glm::dvec3(distance / 2, 0.0, 0.0), 1.0)};
    s.camera.eye = glm::dvec3(0.0, 0.6, 2.5 + 1.8 * distance / 2);
    s.camera.width = 192;
    return s;
}

// The mean of the largest channel difference over the pixels both renderers cover fully whose
// centre's camera ray meets objects[object] first (a sphere): that object's region error.
double object_error(const Scene& scene, const Image& ref, const Image& raster, std::size_t object = 0) {
    const int rc = ref.channel_index("coverage"), tc = raster.channel_index("coverage");
    const Camera camera(scene.camera);
    double sum = 0.0;
    long pixels = 0;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            if (ref.at(x, y, rc) != 1.0f || raster.at(x, y, tc) != 1.0f) continue;
            const Ray ray = camera.ray(x + 0.5, y + 0.5);
            double nearest = std::numeric_limits<double>::infinity();
            std::size_t hit = scene.objects.size();
            for (std::size_t i = 0; i < scene.objects.size(); ++i) {
                const SphereSettings& sp = scene.objects[i].sphere;
                const glm::dvec3 f = ray.origin - sp.center;
                const double b = glm::dot(f, ray.direction), disc = b * b - glm::dot(f, f) + sp.radius * sp.radius;
                if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0 && -b - std::sqrt(disc) < nearest) {
                    nearest = -b - std::sqrt(disc);
                    hit = i;
                }
            }
            if (hit != object) continue;
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(ref.at(x, y, c)) - raster.at(x, y, c)));
            sum += worst;
            ++pixels;
        }
    EXPECT_GT(pixels, 500);
    return pixels > 0 ? sum / pixels : 0.0;
}

Image raster(Scene s, const RenderAssets& assets, const std::string& method, int size = 256, int depth = 1) {
    s.raster.method = method;
    s.raster.dynamic_cube.size = size;
    s.raster.dynamic_cube.depth = depth;
    return render_raster(s, assets);
}

std::string key(const char* name, double value) { return fmt::format("{}_{:g}", name, value); }

// The small sphere (radius 0.25, its neighbour 0.8 away): fresnel-exact shows the environment where
// it shows its neighbour; the cube shows the neighbour. Against the reference the error stops
// falling at 32 texels: what is left is the centre-of-projection error (the next test), which no
// size removes; against the cube's own limit (2048 texels) the frame converges as the cube grows.
TEST(DynamicCube, TwoMirrorSpheresApproachTheReferenceAsTheCubeGrows) {
    const Scene s = mirror_pair(0.25);
    const Environment env = Environment::load(s);
    const Image ref = ReferenceRenderer(s, env).render().image;
    const double exact = object_error(s, ref, raster(s, env, "fresnel-exact"));
    RecordProperty("fresnel_exact", std::to_string(exact));
    const Image limit = raster(s, env, kDynamicCubeMethod, 2048);
    double previous = 1.0, floor = 0.0;
    std::vector<double> log_size, log_to_limit;
    for (const int size : {16, 32, 64, 128, 256, 512}) {
        const Image frame = raster(s, env, kDynamicCubeMethod, size);
        const double e = object_error(s, ref, frame), to_limit = object_error(s, limit, frame);
        RecordProperty(key("dynamic_cube", size), std::to_string(e));
        RecordProperty(key("to_2048", size), std::to_string(to_limit));
        EXPECT_LT(e, 0.5 * exact) << "size " << size;  // measured 0.39 at 16, 0.38 from 32 on
        EXPECT_LT(to_limit, previous) << "size " << size;
        if (size == 32) floor = e;
        // Measured within 0.5% of the 32-texel error from 32 on: 2% is the run-to-run room.
        if (size > 32) EXPECT_NEAR(e, floor, 0.02 * floor) << "size " << size;
        previous = to_limit;
        log_size.push_back(std::log(double(size)));
        log_to_limit.push_back(std::log(to_limit));
    }
    // The rate: the least-squares slope of log(error to the limit) against log(size). A face texel
    // is 1/size wide, so a first-order (bilinear) lookup errs in proportion to it where the image
    // has edges (slope -1) and to its square where it is smooth (-2); measured -1.73 (0.0030 at 16
    // texels to 1.0e-5 at 512), and the range leaves room for either regime to dominate.
    const double n = double(log_size.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < log_size.size(); ++k)
        sx += log_size[k], sy += log_to_limit[k], sxx += log_size[k] * log_size[k], sxy += log_size[k] * log_to_limit[k];
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    RecordProperty("to_2048_slope", std::to_string(slope));
    EXPECT_LT(slope, -0.7);
    EXPECT_GT(slope, -2.3);
}

// Two unit spheres 0.2 apart reflect each other's reflection: a second level shows it, a third
// adds nothing the frame resolves.
TEST(DynamicCube, ASecondLevelShowsTheNeighboursReflectionOfTheMirror) {
    const Scene s = equal_pair(2.2);
    const Environment env = Environment::load(s);
    const Image ref = ReferenceRenderer(s, env).render().image;
    const double one = object_error(s, ref, raster(s, env, kDynamicCubeMethod, 256, 1));
    const double two = object_error(s, ref, raster(s, env, kDynamicCubeMethod, 256, 2));
    RecordProperty("depth_1", std::to_string(one));
    RecordProperty("depth_2", std::to_string(two));
    EXPECT_LT(two, one);
}

TEST(DynamicCube, OneObjectAloneIsFresnelExactWithTheEnvironmentResampled) {
    Scene s = mirror_pair(0.25);
    s.objects = {s.objects.front()};
    s.objects.front().material.kind = MaterialKind::glass;
    const Environment env = Environment::load(s);
    const Image exact = raster(s, env, "fresnel-exact");
    // Bounds: the measured worst (64: 2.8e-4; 256, the environment's own face size, whose texel
    // centres the cube's coincide with: 0; 1024: 3e-6) with room for llvmpipe's rounding.
    const std::vector<std::pair<int, double>> bounds = {{64, 1e-3}, {256, 1e-5}, {1024, 1e-5}};
    for (const auto& [size, bound] : bounds) {
        const Image dynamic = raster(s, env, kDynamicCubeMethod, size);
        double worst = 0.0;
        for (std::size_t k = 0; k < exact.pixels.size(); ++k) worst = std::max(worst, std::abs(double(exact.pixels[k]) - dynamic.pixels[k]));
        RecordProperty(key("alone_max", size), std::to_string(worst));
        EXPECT_LE(worst, bound) << size;
    }
}

// A mirror torus, tilted so that its inner side faces its outer side: the reference shows it in
// itself, and a cube of the rest of the scene holds no torus, so dynamic-cube is fresnel-exact.
TEST(DynamicCube, SelfReflectionStaysMissing) {
    Scene s = mirror_pair(1.0);
    ObjectSettings torus;
    torus.shape = ShapeKind::mesh;
    torus.mesh.file = "torus (generated)";
    torus.mesh.transform.rotate_deg = glm::dvec3(60.0, 0.0, 0.0);
    torus.mesh.transform.scale = glm::dvec3(3.0);
    torus.material.kind = MaterialKind::mirror;
    s.objects = {torus};
    s.raster.geometry = GeometryMode::mesh;
    const std::vector<TriangleMesh> meshes{place_mesh(torus_mesh(0.7, 0.3, 256, 128), torus.mesh)};
    check_scene_geometry(s, meshes);
    const Environment env = Environment::load(s);
    const RenderAssets assets(env, nullptr, &meshes);
    const Image ref = ReferenceRenderer(s, assets).render().image;
    const Image exact_image = raster(s, assets, "fresnel-exact"), dynamic_image = raster(s, assets, kDynamicCubeMethod, 512);
    const auto error = [&](const Image& image) {  // every fully covered pixel is the torus's
        double sum = 0.0;
        long pixels = 0;
        for (int y = 0; y < ref.height; ++y)
            for (int x = 0; x < ref.width; ++x) {
                if (ref.at(x, y, 3) != 1.0f || image.at(x, y, 3) != 1.0f) continue;
                double worst = 0.0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(ref.at(x, y, c)) - image.at(x, y, c)));
                sum += worst;
                ++pixels;
            }
        EXPECT_GT(pixels, 1000);
        return sum / pixels;
    };
    const double exact = error(exact_image), dynamic = error(dynamic_image);
    RecordProperty("torus_fresnel_exact", std::to_string(exact));
    RecordProperty("torus_dynamic_cube", std::to_string(dynamic));
    EXPECT_NEAR(dynamic, exact, 1e-3 * exact);
}

// Each face of a cube draws only the objects whose bounding spheres reach into its frustum
// (raster_cube_faces). Leaving one out must change no texel, so every point of every drawn triangle
// (the raster's own, raster_object_mesh, sampled on a barycentric grid) that lies inside a face's
// clip volume, by that face's own view-projection, belongs to an object the face draws. Scene: a
// torus with a small sphere in its hole and spheres near the cubes' face edges and corners; and
// the culling must leave faces out.
TEST(DynamicCube, EachFaceDrawsEveryObjectReachingIntoItAndLeavesTheRestOut) {
    Scene s = mirror_pair(1.0);
    s.raster.geometry = GeometryMode::mesh;
    ObjectSettings torus;
    torus.shape = ShapeKind::mesh;
    torus.mesh.file = "torus (generated)";
    torus.mesh.transform.translate = glm::dvec3(0.0, 0.0, -6.0);
    torus.mesh.transform.scale = glm::dvec3(2.0);
    torus.material.kind = MaterialKind::mirror;
    s.objects = {mirror_sphere(glm::dvec3(0.0), 1.0), mirror_sphere(glm::dvec3(3.0, 3.1, 0.0), 0.8),
                 mirror_sphere(glm::dvec3(-2.5, 0.3, 2.6), 0.5), mirror_sphere(glm::dvec3(0.2, -4.0, 4.1), 1.2),
                 mirror_sphere(glm::dvec3(0.0, 0.0, -6.0), 0.3), torus};
    std::vector<TriangleMesh> meshes(s.objects.size());
    meshes.back() = place_mesh(torus_mesh(0.7, 0.3, 64, 32), torus.mesh);
    check_scene_geometry(s, meshes);
    const auto views = raster_cube_faces(s, &meshes);
    ASSERT_EQ(views.size(), s.objects.size());
    std::size_t drawn = 0, left_out = 0;
    for (std::size_t i = 0; i < views.size(); ++i)
        for (int f = 0; f < 6; ++f) {
            const CubeFaceView& view = views[i][f];
            EXPECT_TRUE(std::is_sorted(view.objects.begin(), view.objects.end()));
            for (std::size_t j = 0; j < s.objects.size(); ++j) {
                if (j == i) continue;
                const bool listed = std::find(view.objects.begin(), view.objects.end(), j) != view.objects.end();
                (listed ? drawn : left_out) += 1;
                if (listed) continue;
                const RasterMesh mesh = raster_object_mesh(s, j, &meshes);
                const auto corner = [&](unsigned v) { return glm::vec3(mesh.vertices[6 * v], mesh.vertices[6 * v + 1], mesh.vertices[6 * v + 2]); };
                long inside = 0;
                for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
                    for (int a = 0; a <= 8; ++a)
                        for (int b = 0; a + b <= 8; ++b) {
                            const glm::vec3 p = (corner(mesh.indices[t]) * float(8 - a - b) + corner(mesh.indices[t + 1]) * float(a) +
                                                 corner(mesh.indices[t + 2]) * float(b)) / 8.0f;
                            const glm::vec4 c = view.camera.view_projection * glm::vec4(p, 1.0f);
                            inside += c.w > 0.0f && std::abs(c.x) < c.w && std::abs(c.y) < c.w && std::abs(c.z) < c.w;
                        }
                EXPECT_EQ(inside, 0) << "objects[" << j << "] in face " << f << " of objects[" << i << "]'s cube";
            }
        }
    RecordProperty("faces_objects_drawn", std::to_string(drawn));
    RecordProperty("faces_objects_left_out", std::to_string(left_out));
    // 6 viewers x 6 faces x 5 others = 180 pairs; most objects lie in one or two faces of each cube.
    EXPECT_GT(left_out, drawn);
    // The small sphere's centre lies inside the torus's bounding sphere: each of its faces draws it.
    for (int f = 0; f < 6; ++f) EXPECT_EQ(std::count(views[4][f].objects.begin(), views[4][f].objects.end(), 5u), 1) << f;
}

// objects[0]'s region error of dynamic-cube (512 texels, 3 levels) and of fresnel-exact, recorded
// as <name>_dynamic_cube_<x> and <name>_fresnel_exact_<x>.
std::pair<double, double> errors_of(const Scene& s, const std::string& name, double x) {
    const Environment env = Environment::load(s);
    const Image ref = ReferenceRenderer(s, env).render().image;
    const double dynamic = object_error(s, ref, raster(s, env, kDynamicCubeMethod, 512, 3));
    const double exact = object_error(s, ref, raster(s, env, "fresnel-exact"));
    ::testing::Test::RecordProperty(key((name + "_dynamic_cube").c_str(), x), std::to_string(dynamic));
    ::testing::Test::RecordProperty(key((name + "_fresnel_exact").c_str(), x), std::to_string(exact));
    return {dynamic, exact};
}

// The neighbour is seen from the object's centre, not from the reflecting point. For two equal
// unit spheres that error outweighs what the cube adds: at every distance the left sphere's error
// is above fresnel-exact's (which shows no neighbour at all). For a small sphere beside the unit
// one the cube wins, the more the smaller the sphere.
TEST(DynamicCube, TheCentreOfProjectionErrorOutweighsTheNeighbourForEqualSpheres) {
    for (const double distance : {2.2, 3.0, 4.0, 6.0}) {
        const auto [dynamic, exact] = errors_of(equal_pair(distance), "equal", distance);
        EXPECT_GT(dynamic, exact) << distance;
    }
    double previous = 1.0;
    for (const double r : {0.5, 0.25, 0.125}) {
        const auto [dynamic, exact] = errors_of(mirror_pair(r), "small", r);
        EXPECT_LT(dynamic / exact, previous) << r;
        previous = dynamic / exact;
    }
}

}  // namespace
}  // namespace glassbench
