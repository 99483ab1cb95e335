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

// The curves at points worked out by hand from their formulas (core/image.h): clip is the identity
// on [0, 1]; Narkowicz's fit maps 0 to 0, mid grey 0.18 to 0.18 (2.51 * 0.18 + 0.03) /
// (0.18 (2.43 * 0.18 + 0.59) + 0.14) = 0.26690, and reaches 1 at x = 7.24 (0.08x^2 - 0.56x - 0.14 = 0).
TEST(ToneMap, CurvesTakeTheirDocumentedValues) {
    EXPECT_EQ(tone_map(0.5f, 0.0f, ToneMap::clip), 0.5f);
    EXPECT_EQ(tone_map(0.25f, 2.0f, ToneMap::clip), 1.0f);  // 2^2 is exact in binary
    EXPECT_EQ(tone_map(7.0f, 0.0f, ToneMap::clip), 1.0f);
    EXPECT_EQ(tone_map(-1.0f, 0.0f, ToneMap::aces), 0.0f);
    EXPECT_EQ(tone_map(0.0f, 0.0f, ToneMap::aces), 0.0f);
    EXPECT_EQ(tone_map(std::nanf(""), 0.0f, ToneMap::aces), 0.0f);
    // float evaluation of a rational function of a few operations: a few ulps of 0.27
    EXPECT_NEAR(tone_map(0.18f, 0.0f, ToneMap::aces), 0.26690f, 1e-5f);
    EXPECT_LT(tone_map(7.0f, 0.0f, ToneMap::aces), 1.0f);
    EXPECT_EQ(tone_map(100.0f, 0.0f, ToneMap::aces), 1.0f);
    // Monotone over 16 stops: the curve never darkens a brighter value.
    float previous = 0.0f;
    for (float ev = -8.0f; ev <= 8.0f; ev += 0.125f) {
        const float v = tone_map(1.0f, ev, ToneMap::aces);
        EXPECT_GE(v, previous) << ev;
        previous = v;
    }
    EXPECT_EQ(tone_map_by_name("--tonemap", "aces"), ToneMap::aces);
    EXPECT_THROW(tone_map_by_name("--tonemap", "reinhard"), InputError);
}

TEST(ToneMap, PngAndJpegCarryTheCurve) {
    Image img(8, 8, {"R", "G", "B"});
    std::fill(img.pixels.begin(), img.pixels.end(), 0.18f);
    PngOptions aces;
    aces.tonemap = ToneMap::aces;
    const std::string png = temp_path("glassbench_aces.png"), jpg = temp_path("glassbench_aces.jpg");
    write_png(png, img, aces);
    write_image(jpg, img, aces);
    const float expected = tone_map(0.18f, 0.0f, ToneMap::aces);
    // PNG: one 8-bit sRGB level; JPEG of a flat image: its DC quantisation adds at most about one more.
    EXPECT_NEAR(read_image(png).at(3, 3, 1), expected, 2.4f / 510.0f);
    EXPECT_NEAR(read_image(jpg).at(3, 3, 1), expected, 2 * 2.4f / 255.0f);
}

// Half floats keep 11 significant bits (relative error <= 2^-11 after rounding); "none" stores every
// float of a smooth gradient, which ZIP compresses, so the uncompressed file is the larger.
TEST(ExrOptions, HalfCompressionAndMainLayer) {
    const Image img = gradient(32, 32, {"R", "G", "B", "coverage", "order0.R", "order0.G"});
    const std::string zip = temp_path("glassbench_zip.exr"), none = temp_path("glassbench_none.exr"),
                      half = temp_path("glassbench_half.exr");
    write_exr(zip, img);
    write_exr(none, img, ExrOptions{false, "none", false});
    write_exr(half, img, ExrOptions{true, "zip", true});
    EXPECT_GT(fs::file_size(none), fs::file_size(zip));
    const Image back = read_image(half);
    EXPECT_EQ(back.channels, (std::vector<std::string>{"R", "G", "B", "coverage"}));
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(back.at(x, y, c), img.at(x, y, c), std::abs(img.at(x, y, c)) / 2048.0f);
    EXPECT_LT(fs::file_size(half), fs::file_size(zip));
    EXPECT_THROW(write_exr(zip, img, ExrOptions{false, "lzma", false}), Error);
}
