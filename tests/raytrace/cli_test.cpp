// `glassbench reference` run as a user runs it: outputs, overrides, statistics, and bad input
// answered by a one-line error, the documented exit code and no output file.
#include <algorithm>
#include <filesystem>
#include <limits>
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

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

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

struct BadInput {
    const char* name;
    std::vector<std::string> args;  // after --scene S -o O
    std::string material;
    std::string message;  // must appear in the one-line error
    int exit_code;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class ReferenceBadInput : public ReferenceCli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(ReferenceBadInput, OneLineErrorExitCodeAndNoOutput) {
    const BadInput& b = GetParam();
    std::vector<std::string> args = {"reference", "--scene",
                                     b.material.empty() ? scene() : scene(b.material), "-o", out()};
    args.insert(args.end(), b.args.begin(), b.args.end());
    const auto r = run_glassbench(args);
    EXPECT_EQ(r.exit_code, b.exit_code) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(fs::exists(out()));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ReferenceBadInput,
    ::testing::Values(BadInput{"spp0", {"--spp", "0"}, "", "reference.spp", 4},
                      BadInput{"sppNotSquare", {"--spp", "8"}, "", "perfect square", 4},
                      BadInput{"minWeightZero", {"--min-weight", "0"}, "", "reference.min_weight", 4},
                      BadInput{"minWeightOne", {"--min-weight", "1"}, "", "reference.min_weight", 4},
                      BadInput{"maxDepthZero", {"--max-depth", "0"}, "", "reference.max_depth", 4},
                      BadInput{"iorZero", {}, R"("ior": 0)", "material.ior", 4},
                      BadInput{"iorNegative", {}, R"("ior": -1.5)", "material.ior", 4},
                      BadInput{"absorptionNegative", {}, R"("absorption": [0, -1, 0])", "material.absorption", 4},
                      BadInput{"unknownGeometry", {"--geometry", "cube"}, "", "--geometry", 3},
                      BadInput{"unknownMode", {"--mode", "bidir"}, "", "--mode", 3}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(ReferenceCli, PngOutputIsRefusedBeforeRendering) {
    const auto r = run_glassbench({"reference", "--scene", scene(), "-o", m_dir + "/ref.png"});
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("OpenEXR"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(m_dir + "/ref.png"));
}

TEST_F(ReferenceCli, EnvironmentWithNaNTexelsIsRejected) {
    Image env(8, 4, {"R", "G", "B"});
    std::fill(env.pixels.begin(), env.pixels.end(), 0.5f);
    env.at(3, 2, 1) = std::numeric_limits<float>::quiet_NaN();
    write_exr(m_dir + "/nan.exr", env);
    const auto r = run_glassbench({"reference", "--scene", scene(R"("ior": 1.5)", R"("equirect": "nan.exr")"), "-o", out()});
    EXPECT_EQ(r.exit_code, 4) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("NaN"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out()));
}

TEST_F(ReferenceCli, MissingOutputDirectoryIsAnOutputError) {
    const auto r = run_glassbench({"reference", "--scene", scene(), "-o", m_dir + "/no/such/dir/ref.exr"});
    EXPECT_EQ(r.exit_code, 5) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
}

}  // namespace
}  // namespace glassbench
