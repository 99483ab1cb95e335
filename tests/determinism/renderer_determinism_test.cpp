// Determinism of the renderers (issue 6): the reference is bitwise identical across runs and with
// 1 or 2 threads (TBB's limit and RenderOptions::threads), the raster across frames, contexts and
// processes. Every channel is compared, not only the colour. The environment is built once outside
// each producer: the property under test is the renderer's (environment_determinism_test covers it).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "bitwise.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/image.h"
#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "run_binary.h"
#include "test_scenes.h"

using namespace glassbench;
using namespace glassbench::test;

namespace {

// The reference tests' glass sphere filling ~80% of the view under the per-direction colour
// environment (any change of a ray's path changes a pixel), jittered with 9 samples.
Scene reference_scene(int w, int h) {
    Scene s = small_scene(w, h);
    s.reference.spp = 9;
    s.reference.seed = 12345;
    return s;
}

// The renderer is built inside the producer, so Embree's scene build runs under each thread limit.
void expect_reference_deterministic(const Scene& s) {
    const Environment env = Environment::load(s);
    expect_bitwise_deterministic([&] { return ReferenceRenderer(s, env).render().image.pixels; }, {1, 2}, 2);
}

TEST(ReferenceDeterminism, SplitModeIsBitwiseIdenticalAcrossRunsAndThreads) {
    expect_reference_deterministic(reference_scene(40, 24));
}

TEST(ReferenceDeterminism, PathModeIsBitwiseIdenticalAcrossRunsAndThreads) {
    Scene s = reference_scene(40, 24);
    s.reference.mode = TransportMode::path;
    expect_reference_deterministic(s);
}

// Mesh geometry: Embree builds a BVH over the triangles with TBB; its traversal order must not leak.
TEST(ReferenceDeterminism, MeshWithDispersionIsBitwiseIdenticalAcrossRunsAndThreads) {
    Scene s = reference_scene(24, 24);
    s.reference.geometry = GeometryMode::mesh;
    s.sphere().segments = 32;
    s.sphere().rings = 16;
    s.material().dispersion = glm::dvec3(1.50, 1.52, 1.55);
    s.reference.spp = 4;
    expect_reference_deterministic(s);
}

TEST(ReferenceDeterminism, ThreadsOptionDoesNotChangeTheImage) {
    Scene s = reference_scene(24, 24);
    s.reference.spp = 4;
    s.reference.mode = TransportMode::path;
    const Environment env = Environment::load(s);
    const ReferenceRenderer renderer(s, env);
    int call = 0;
    // Alternates RenderOptions::threads 1, 2, 1, 2 under TBB's default limit.
    expect_bitwise_deterministic(
        [&] {
            RenderOptions options;
            options.threads = 1 + call++ % 2;
            return renderer.render(options).image.pixels;
        },
        {0}, 4);
    EXPECT_EQ(call, 4);
}

// Dispersion, a normal map and MSAA x4: the most arithmetic per pixel the raster does.
Scene raster_scene() {
    Scene s;
    s.source = "<determinism>";
    s.camera.width = 64;
    s.camera.height = 64;
    s.environment.face_size = 32;
    s.raster.method = "dispersion";
    s.material().dispersion = glm::dvec3(1.50, 1.52, 1.55);
    s.material().normal_map.builtin = "bumps";
    s.raster.msaa = 4;
    return s;
}

TEST(RasterDeterminism, FramesOfOneContextAreBitwiseIdentical) {
    const Scene s = raster_scene();
    const SceneAssets assets = SceneAssets::load(s);
    RasterRenderer renderer(s, assets);
    expect_bitwise_deterministic([&] { return renderer.render().pixels; }, {0}, 3);
}

TEST(RasterDeterminism, FreshContextsAreBitwiseIdentical) {
    const Scene s = raster_scene();
    const SceneAssets assets = SceneAssets::load(s);
    expect_bitwise_deterministic([&] { return render_raster(s, assets).pixels; }, {0}, 2);
}

// What a regression gate sees: the output files of separate processes, every channel read back
// bit for bit, the reference with --threads 1 and 2. (The files' bytes differ: OIIO stamps each
// EXR header with the time it was written.)
TEST(RendererDeterminism, OutputFilesOfSeparateRunsHoldBitwiseIdenticalPixels) {
    const std::string dir = make_temp_dir("determinism-cli");
    write_file(dir + "/scene.json", R"({"camera": {"width": 24, "height": 16}, "environment": {"procedural": "sky", "face_size": 16},
        "material": {"dispersion": {"ior": [1.50, 1.52, 1.55]}}, "reference": {"spp": 4}, "raster": {"method": "dispersion"}})");
    const auto render = [&](const std::vector<std::string>& args) {
        const RunResult r = run_glassbench(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return read_image(args[4]);
    };
    const Image ref1 = render({"reference", "--scene", dir + "/scene.json", "-o", dir + "/ref1.exr", "--threads", "1"});
    const Image ref2 = render({"reference", "--scene", dir + "/scene.json", "-o", dir + "/ref2.exr", "--threads", "2"});
    const Image raster1 = render({"raster", "--scene", dir + "/scene.json", "-o", dir + "/raster1.exr"});
    const Image raster2 = render({"raster", "--scene", dir + "/scene.json", "-o", dir + "/raster2.exr"});
    EXPECT_EQ(ref1.channels, ref2.channels);
    EXPECT_EQ(first_bitwise_difference(ref1.pixels, ref2.pixels), -1) << "reference --threads 1 and 2";
    EXPECT_EQ(raster1.channels, raster2.channels);
    EXPECT_EQ(first_bitwise_difference(raster1.pixels, raster2.pixels), -1) << "two raster runs";
    EXPECT_EQ(ref1.pixels.size(), 24u * 16u * reference_channels().size());
    EXPECT_EQ(raster1.pixels.size(), 24u * 16u * raster_channels().size());
    std::filesystem::remove_all(dir);
}

}  // namespace
