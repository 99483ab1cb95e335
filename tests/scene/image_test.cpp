#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "glassbench/core/error.h"
#include "glassbench/core/image.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

Image gradient(int w, int h, std::vector<std::string> channels) {
    Image img(w, h, std::move(channels));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < img.num_channels(); ++c) img.at(x, y, c) = 0.01f * x + 0.1f * y + 0.3f * c;
    return img;
}

}  // namespace

TEST(Image, ExrRoundTripKeepsValuesAndChannelNames) {
    const Image img = gradient(7, 5, {"R", "G", "B", "coverage"});
    const std::string path = temp_path("glassbench_roundtrip.exr");
    write_exr(path, img);
    const Image back = read_image(path);
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 5);
    EXPECT_EQ(back.channel_index("coverage"), 3);
    EXPECT_EQ(back.pixels, img.pixels);  // float EXR with lossless ZIP: bit-exact
}

TEST(Image, PngIsSrgbEncodedAndDecodedBackToLinear) {
    Image img(4, 1, {"R", "G", "B"});
    const float values[4] = {0.0f, 0.002f, 0.18f, 1.0f};
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) img.at(x, 0, c) = values[x];
    const std::string path = temp_path("glassbench_srgb.png");
    write_png(path, img);
    const Image back = read_image(path);
    for (int x = 0; x < 4; ++x) {
        // 8-bit sRGB quantisation: half a code value (1/510) in the encoded domain, mapped back
        // through the curve's slope (at most 1/12.92 per encoded unit near black, ~2.4 at 1).
        EXPECT_NEAR(back.at(x, 0, 0), values[x], 2.4f / 510.0f) << x;
    }
    ReadOptions raw;
    raw.decode = Decode::raw;
    EXPECT_NEAR(read_image(path, raw).at(2, 0, 0), linear_to_srgb(0.18f), 0.5f / 255.0f);
}

TEST(Image, ExposureScalesBeforeEncoding) {
    Image img(1, 1, {"R", "G", "B"});
    img.at(0, 0, 0) = 0.25f;
    const std::string path = temp_path("glassbench_exposure.png");
    write_png(path, img, PngOptions{2.0f, true});
    EXPECT_NEAR(read_image(path).at(0, 0, 0), 1.0f, 1e-6f);
}

TEST(Image, SrgbCurveInvertsItself) {
    for (float v = 0.0f; v <= 1.0f; v += 0.01f) EXPECT_NEAR(srgb_to_linear(linear_to_srgb(v)), v, 1e-6f);
}

TEST(Image, BadFilesGiveInputErrorsNamingThePath) {
    const std::string zero = temp_path("glassbench_zero.exr");
    std::ofstream(zero).close();
    const std::string junk = temp_path("glassbench_junk.png");
    std::ofstream(junk) << "this is not a png file at all";
    const Image img = gradient(64, 64, {"R", "G", "B"});
    const std::string full = temp_path("glassbench_full.exr"), cut = temp_path("glassbench_truncated.exr");
    write_exr(full, img);
    fs::copy_file(full, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, fs::file_size(full) / 2);
    for (const std::string& path : {temp_path("glassbench_missing.exr"), zero, junk, cut, fs::temp_directory_path().string()}) {
        try {
            read_image(path);
            ADD_FAILURE() << "no error for " << path;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
}

TEST(Image, OversizedImagesAreRejectedBeforeAllocation) {
    const std::string path = temp_path("glassbench_big.exr");
    write_exr(path, gradient(64, 64, {"R", "G", "B"}));
    ReadOptions small;
    small.max_pixels = 1000;
    EXPECT_THROW(read_image(path, small), InputError);
}

TEST(Image, WritingIntoAMissingDirectoryFailsAndLeavesNothing) {
    const std::string path = temp_path("glassbench_no_such_dir/out.exr");
    EXPECT_THROW(write_exr(path, gradient(2, 2, {"R", "G", "B"})), OutputError);
    EXPECT_FALSE(fs::exists(path));
}

TEST(Image, AFailedWriteLeavesAnExistingFileUntouched) {
    const std::string path = temp_path("glassbench_keep.png");
    write_png(path, gradient(3, 3, {"R", "G", "B"}));
    const auto before = fs::file_size(path);
    EXPECT_THROW(write_png(path, gradient(3, 3, {"Y"})), Error);  // one channel cannot make a PNG
    EXPECT_EQ(fs::file_size(path), before);
    for (const auto& entry : fs::directory_iterator(fs::temp_directory_path()))
        EXPECT_EQ(entry.path().filename().string().rfind(".glassbench_keep.tmp", 0), std::string::npos);
}
