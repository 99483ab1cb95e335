// `glassbench reference` run as a user runs it: outputs, overrides and statistics (its bad inputs
// are cases of the catalogue, tests/bad_inputs/cases/).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "glassbench/core/image.h"
#include "glassbench/raytrace/reference.h"
#include "run_binary.h"

namespace glassbench {
namespace {

namespace fs = std::filesystem;
using test::run_glassbench;

class ReferenceCli : public ::testing::Test {
protected:
    void SetUp() override { m_dir = test::make_temp_dir("reference-cli"); }
    void TearDown() override { fs::remove_all(m_dir); }
    // A 16x16 scene; `material` is the JSON body of the material section.
    std::string scene(const std::string& material = R"("kind": "glass", "ior": 1.5)", const std::string& env = R"("procedural": "sky", "face_size": 32)") {
        const std::string path = m_dir + "/scene.json";
        test::write_file(path, R"({"camera": {"width": 16, "height": 16}, "environment": {)" + env + R"(}, "material": {)" +
                                   material + "}}");
        return path;
    }
    std::string out() const { return m_dir + "/ref.exr"; }
    std::string m_dir;
};

TEST_F(ReferenceCli, WritesEveryDocumentedChannel) {
    const auto r = run_glassbench({"reference", "--scene", scene(), "-o", out(), "--spp", "4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, out() + "\n");
    EXPECT_EQ(r.err.find('['), std::string::npos);  // no progress bar: stderr is not a terminal
    const Image img = read_image(out());
    EXPECT_EQ(img.width, 16);
    for (const std::string& c : reference_channels()) EXPECT_GE(img.channel_index(c), 0) << c;
    EXPECT_EQ(count_nonfinite(img), 0u);
}

TEST_F(ReferenceCli, OverridesAndStatsOnStderr) {
    const auto r = run_glassbench({"reference", "--scene", scene(), "-o", out(), "--spp", "1", "--max-depth", "3",
                                   "--min-weight", "1e-3", "--geometry", "mesh", "--mode", "path", "--seed", "5",
                                   "--threads", "1", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, out() + "\n");
    EXPECT_NE(r.err.find("M rays/s"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("render"), std::string::npos) << r.err;
    // Path mode with spp 1: one primary ray and a few secondary ones per pixel at most 3 deep.
    const Image img = read_image(out());
    const int rays = img.channel_index("rays");
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) EXPECT_LE(img.at(x, y, rays), 4.0f);
}


// The PNG is the EXR's RGB through the documented display chain (2^EV, the curve, sRGB, 8 bits):
// the reference is deterministic (split mode, counter-based jitter), so the two runs render the
// same floats and every byte is within the half level of rounding plus a float ulp or two.
TEST_F(ReferenceCli, TonemappedPngIsTheExrThroughTheDisplayChain) {
    const std::string png = m_dir + "/ref.png";
    ASSERT_EQ(run_glassbench({"reference", "--scene", scene(), "-o", out(), "--spp", "4"}).exit_code, 0);
    const auto r = run_glassbench({"reference", "--scene", scene(), "-o", png, "--spp", "4", "--tonemap", "aces", "--exposure", "1.5"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image exr = read_image(out());
    ReadOptions raw;
    raw.decode = Decode::raw;
    const Image bytes = read_image(png, raw);
    ASSERT_EQ(bytes.channels, (std::vector<std::string>{"R", "G", "B"}));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(bytes.at(x, y, c), linear_to_srgb(tone_map(exr.at(x, y, c), 1.5f, ToneMap::aces)), 0.51f / 255.0f);
}

// --layers main keeps the channels outside the order layers; --half stores 16-bit floats, which
// keep 11 significant bits (relative error <= 2^-11).
TEST_F(ReferenceCli, MainLayerHalfExrDropsTheOrderLayers) {
    const std::string small = m_dir + "/main.exr";
    ASSERT_EQ(run_glassbench({"reference", "--scene", scene(), "-o", out(), "--spp", "4"}).exit_code, 0);
    const auto r = run_glassbench({"reference", "--scene", scene(), "-o", small, "--spp", "4", "--layers", "main", "--half", "--compression", "piz"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image full = read_image(out()), main = read_image(small);
    EXPECT_EQ(main.channels, (std::vector<std::string>{"R", "G", "B", "coverage", "object_id", "rays", "tail"}));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (const std::string c : {"R", "G", "B", "coverage", "object_id"}) {
                const float v = full.at(x, y, full.channel_index(c));
                EXPECT_NEAR(main.at(x, y, main.channel_index(c)), v, std::abs(v) / 2048.0f) << c;
            }
    EXPECT_LT(fs::file_size(small), fs::file_size(out()) / 2);
}

}  // namespace
}  // namespace glassbench
