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

}  // namespace
}  // namespace glassbench
