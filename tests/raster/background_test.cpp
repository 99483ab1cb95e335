// The background pass against the CPU cube-map sampler: for every environment kind and views
// across cube faces, edges and corners, llvmpipe's lookup of the seed's recovered direction must
// equal Environment::radiance of the camera ray through the pixel centre.
#include <gtest/gtest.h>

#include <filesystem>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/raster/raster.h"
#include "raster_test_support.h"
#include "run_binary.h"

namespace glassbench::test {
namespace {

struct View {
    const char* name;
    glm::dvec3 direction;  // from the eye
    double fov_y;
};

// Straight at a face centre, across an edge, into a corner (three faces), and a skew wide view.
const View kViews[] = {{"face", {0, 0, -1}, 40.0},
                       {"edge", {1, 0, -1}, 60.0},
                       {"corner", {1, 1, -1}, 90.0},
                       {"skew", {-0.3, -0.8, 0.5}, 120.0}};

DiffStats background_agreement(Scene scene, const View& view) {
    scene.camera.target = scene.camera.eye + view.direction;
    scene.camera.fov_y = view.fov_y;
    const Environment env = Environment::load(scene);
    const Image image = render_raster(scene, env);
    const Camera camera(scene.camera);
    return compare_to(
        image, [&](int i, int j) { return env.radiance(glm::vec3(camera.ray(i + 0.5, j + 0.5).direction)); },
        [](int, int) { return true; });
}

// llvmpipe filters float textures in float arithmetic; what is left between it and the CPU sampler
// is float rounding of the texel coordinates (~1e-7 relative), which the brightest texel
// gradients turn into at most ~1e-5. The bounds are the issue's: max 1e-4, mean 1e-6.
void expect_agreement(const Scene& scene, const std::string& what) {
    for (const View& view : kViews) {
        const DiffStats d = background_agreement(scene, view);
        EXPECT_LE(d.max_abs, 1e-4) << what << ", view " << view.name;
        EXPECT_LE(d.mean_abs, 1e-6) << what << ", view " << view.name;
        ::testing::Test::RecordProperty(fmt::format("{}_{}", what, view.name), fmt::format("max {:.3g} mean {:.3g}", d.max_abs, d.mean_abs));
    }
}

TEST(BackgroundAgreement, ProceduralSkyMatchesCpuSampler) {
    Scene scene = small_scene(64, "background");
    scene.environment.rotation_deg = 30.0;
    expect_agreement(scene, "sky");
}

TEST(BackgroundAgreement, ProceduralDirectionMatchesCpuSampler) {
    Scene scene = small_scene(64, "background");
    scene.environment.procedural = ProceduralEnv::direction;
    scene.environment.face_size = 8;  // large texels: the bilinear weights and seams dominate
    expect_agreement(scene, "direction");
}

TEST(BackgroundAgreement, ConstantMatchesCpuSampler) {
    Scene scene = small_scene(64, "background");
    scene.environment.kind = EnvironmentKind::constant;
    scene.environment.constant = {0.25, 0.5, 2.0};
    expect_agreement(scene, "constant");
}

TEST(BackgroundAgreement, EquirectMatchesCpuSampler) {
    Scene scene = small_scene(64, "background");
    scene.environment.kind = EnvironmentKind::equirect;
    scene.environment.equirect = std::string(GLASSBENCH_SOURCE_DIR) + "/assets/env/courtyard.exr";
    scene.environment.face_size = 16;
    scene.environment.rotation_deg = -75.0;
    expect_agreement(scene, "equirect");
}

TEST(BackgroundAgreement, SixFacesMatchCpuSampler) {
    // Faces exported from a procedural cube map (so every face differs) and read back as files.
    const std::string dir = make_temp_dir("raster_faces");
    const auto faces = cube_to_face_images(procedural_to_cube(ProceduralEnv::direction, 6));
    Scene scene = small_scene(64, "background");
    scene.environment.kind = EnvironmentKind::faces;
    for (int f = 0; f < 6; ++f) {
        scene.environment.faces[f] = fmt::format("{}/face_{}.exr", dir, face_suffixes()[f]);
        write_exr(scene.environment.faces[f], faces[f]);
    }
    expect_agreement(scene, "faces");
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glassbench::test
