// The live page's reference grid of a spectral scene (live_data.h, private to the live library):
// which references are traced spectrally, how each is labelled, and that the spectrum reaches the
// dispersive reference's pixels. No browser: the page data is built and decoded here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "glassbench/core/rgbe.h"
#include "glassbench/live/live.h"
#include "glassbench/scene/provenance.h"
#include "glassbench/scene/scene_file.h"
#include "live_data.h"
#include "page_bytes.h"

using namespace glassbench;
using namespace glassbench::live_detail;

namespace {

// N-SF11 (V_d 25.7, the catalogue's most dispersive glass) under the procedural sky, whose sun
// disc and checkered ground have sharp edges for the paths' wavelengths to spread; 32 x 32, one
// sample per pixel, 8 wavelengths.
Scene spectral_scene() {
    const nlohmann::json file = {{"camera", {{"width", 32}, {"height", 32}}},
                                 {"environment", {{"procedural", "sky"}, {"face_size", 16}}},
                                 {"material", {{"glass", "N-SF11"}}},
                                 {"reference", {{"spp", 1}, {"spectral", 8}}}};
    return parse_scene(file, "<test>", ".");
}

LiveOptions small_options() {
    LiveOptions o;
    o.size = 32;
    o.face_size = 16;
    o.ior_grid = {1.5};
    return o;
}

// The page's references of `scene` (live_scene first, as write_live_page does) and the objects'
// coverage at offset 0 (255: the pixel is wholly on the sphere).
nlohmann::json page_references(const Scene& scene, const LiveOptions& o, std::vector<std::uint8_t>* covered = nullptr) {
    const Scene s = live_scene(scene, o);
    nlohmann::json coverage;
    nlohmann::json refs = references_json(s, o, page_environments(s, o), coverage);
    if (covered) *covered = test::base64_decode(coverage.at(0)["bytes"].get<std::string>());
    return refs;
}

const nlohmann::json& find_reference(const nlohmann::json& refs, const std::string& material, double ior) {
    for (const auto& r : refs)
        if (r["material"] == material && std::abs(r["ior"].get<double>() - ior) < 1e-12) return r;
    throw std::runtime_error("no reference " + material + " at " + std::to_string(ior));
}

// Mean over the pixels wholly on the sphere (coverage 255) and the channels of |a - b| of two
// references' RGBE-decoded pixels.
double mean_abs_difference(const nlohmann::json& a, const nlohmann::json& b, const std::vector<std::uint8_t>& covered) {
    const auto x = test::base64_decode(a["rgbe"].get<std::string>()), y = test::base64_decode(b["rgbe"].get<std::string>());
    EXPECT_EQ(x.size(), y.size());
    EXPECT_EQ(x.size(), 4 * covered.size());
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t p = 0; p < covered.size() && 4 * p + 4 <= std::min(x.size(), y.size()); ++p) {
        if (covered[p] != 255) continue;
        float u[3], v[3];
        decode_rgbe(&x[4 * p], u);
        decode_rgbe(&y[4 * p], v);
        for (int c = 0; c < 3; ++c) sum += std::abs(static_cast<double>(u[c]) - v[c]);
        ++n;
    }
    EXPECT_GT(n, 100u);  // the sphere fills much of the 32 x 32 image
    return n ? sum / (3.0 * static_cast<double>(n)) : 0.0;
}

}  // namespace

TEST(LiveSpectral, TheDispersiveReferenceAtTheScenesIorIsSpectralLabelledAndDiffersFromTheRgbOne) {
    const Scene scene = spectral_scene();
    const double ior = scene.material().ior;  // N-SF11's n_d, which the page adds to its IOR grid
    LiveOptions o = small_options();
    o.ior_grid.push_back(ior);
    std::vector<std::uint8_t> covered;
    const nlohmann::json spectral = page_references(scene, o, &covered);
    Scene rgb_scene = scene;
    rgb_scene.reference.spectral = 0;
    const nlohmann::json rgb = page_references(rgb_scene, o);

    const nlohmann::json& dispersive = find_reference(spectral, "dispersion", ior);
    EXPECT_EQ(dispersive["spectral"], 8);
    EXPECT_EQ(dispersive["label"], "spectral reference, 8 wavelengths");
    EXPECT_EQ(dispersive["label"], reference_kind_label(8));
    const nlohmann::json& dispersive_rgb = find_reference(rgb, "dispersion", ior);
    EXPECT_EQ(dispersive_rgb["spectral"], 0);
    EXPECT_EQ(dispersive_rgb["label"], "RGB reference");
    // A glass of one index renders spectrally as in RGB (the uplift's round trip, docs/reference.md:
    // bound 1e-4 on the mean; measured here 0), so the spectrum changes only the dispersive
    // reference, which must differ from its RGB image by 5x that bound over the sphere: the
    // spectrum smears what three wavelengths draw as three copies (measured 1.28e-3 under the
    // sky's sun and checkered ground).
    const double d = mean_abs_difference(dispersive, dispersive_rgb, covered);
    std::printf("dispersive N-SF11 reference, spectral N = 8 vs RGB: mean |d| = %.4g\n", d);
    EXPECT_GT(d, 5e-4);
    const nlohmann::json& glass = find_reference(spectral, "glass", ior);
    EXPECT_EQ(glass["spectral"], 8);
    const double g = mean_abs_difference(glass, find_reference(rgb, "glass", ior), covered);
    std::printf("glass of one index, spectral N = 8 vs RGB: mean |d| = %.4g\n", g);
    EXPECT_LE(g, 1e-4);
}

TEST(LiveSpectral, ThePagesOwnDispersionOffTheScenesIorHasNoFormulaAndStaysRgb) {
    const Scene scene = spectral_scene();
    const nlohmann::json refs = page_references(scene, small_options());
    // At 1.5 the dispersive glass is the page's: 1.5 plus the scene's offsets, three indices.
    const nlohmann::json& dispersive = find_reference(refs, "dispersion", 1.5);
    EXPECT_EQ(dispersive["spectral"], 0);
    EXPECT_EQ(dispersive["label"], reference_kind_label(0));
    // The mirror and the glass of one index are traced at the scene's wavelengths.
    EXPECT_EQ(find_reference(refs, "glass", 1.5)["spectral"], 8);
    EXPECT_EQ(find_reference(refs, "mirror", 0.0)["spectral"], 8);
}

TEST(LiveSpectral, AnRgbSceneHasEveryReferenceInRgb) {
    Scene scene = spectral_scene();
    scene.reference.spectral = 0;
    for (const auto& r : page_references(scene, small_options())) {
        EXPECT_EQ(r["spectral"], 0) << r["material"];
        EXPECT_EQ(r["label"], "RGB reference") << r["material"];
    }
}
