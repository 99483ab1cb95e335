// read_image decodes EXR and plain PNG files itself (OpenEXR, libpng) and leaves every other file
// to OIIO; either way it must give what OIIO gives: the same channels in the same order, the same
// float values bit for bit, the same float/integer flag. Each test reads one file both ways.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/core/oiio_module.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "glassbench_image_readers_test";
    fs::create_directories(dir);
    return (dir / name).string();
}

// read_image_file with raw decoding against OIIO's own reading of the same file.
void expect_same_as_oiio(const std::string& path) {
    ReadOptions raw;
    raw.decode = Decode::raw;
    const ImageFile ours = read_image_file(path, raw);
    oiio_module::DecodedImage theirs;
    // The test images are small: no size is refused.
    const oiio_module::CheckSize any_size = [](const std::string&, long long, long long, int) {};
    oiio_module::functions().read(path, raw.max_pixels, any_size, theirs);
    EXPECT_EQ(ours.image.width, theirs.width) << path;
    EXPECT_EQ(ours.image.height, theirs.height) << path;
    EXPECT_EQ(ours.image.channels, theirs.channels) << path;
    EXPECT_EQ(ours.float_format, theirs.float_format) << path;
    ASSERT_EQ(ours.image.pixels.size(), theirs.pixels.size()) << path;
    for (std::size_t i = 0; i < theirs.pixels.size(); ++i)
        ASSERT_EQ(ours.image.pixels[i], theirs.pixels[i]) << path << " value " << i;  // bitwise: same decode
}

Image pattern(int w, int h, std::vector<std::string> channels) {
    Image img(w, h, std::move(channels));
    for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<float>((i * 37) % 101) / 7.0f;
    return img;
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A PNG of the given colour type and depth whose samples count up, in one stored (uncompressed)
// deflate block (RFC 1950/1951), so the test needs no zlib.
void write_counting_png(const std::string& path, int w, int h, int colour_type, int depth) {
    const int channels = colour_type == 2 ? 3 : 1, bytes_per_sample = depth / 8;
    std::string raw;
    for (int y = 0; y < h; ++y) {
        raw.push_back(0);  // filter type none
        for (int i = 0; i < w * channels; ++i) {
            const unsigned v = static_cast<unsigned>((y * w * channels + i) * 2654435761u >> 16);
            if (bytes_per_sample == 2) raw.push_back(static_cast<char>(v >> 8));
            raw.push_back(static_cast<char>(v));
        }
    }
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    const auto n = static_cast<std::uint16_t>(raw.size());
    std::string z = "\x78\x01\x01";
    z += {static_cast<char>(n & 0xFF), static_cast<char>(n >> 8), static_cast<char>(~n & 0xFF), static_cast<char>((~n >> 8) & 0xFF)};
    z += raw + be32(b << 16 | a);
    const std::string ihdr = be32(w) + be32(h) + std::string{static_cast<char>(depth), static_cast<char>(colour_type), 0, 0, 0};
    std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
                                                chunk("gAMA", be32(100000)) + chunk("IDAT", z) + chunk("IEND", "");
}

}  // namespace

TEST(ImageReaders, ExrChannelsComeInOiiosOrder) {
    // Layers after the unlayered channels, R G B Y A first within each layer, then the file's order.
    const std::string path = temp_path("layers.exr");
    write_exr(path, pattern(7, 5, {"coverage", "A", "rays", "B", "G", "R", "order0.G", "order0.R", "abs.Y", "abs.R", "tail"}));
    expect_same_as_oiio(path);
    EXPECT_EQ(read_image(path).channels[0], "R");
}

TEST(ImageReaders, ExrNamesOiioReordersOtherwiseStillMatch) {
    // OIIO ranks some names case-blind or from a longer list; each set below comes out of OIIO in
    // another order than the file's sorted one ("blue" before "alpha", "b" before "a", ...).
    const std::vector<std::vector<std::string>> sets{
        {"R", "alpha", "blue"}, {"R", "a", "b"}, {"Z", "A", "R", "depth", "x"}, {"G", "red", "green"}};
    for (std::size_t k = 0; k < sets.size(); ++k) {
        const std::string path = temp_path("special" + std::to_string(k) + ".exr");
        write_exr(path, pattern(3, 4, sets[k]));
        expect_same_as_oiio(path);
    }
}

TEST(ImageReaders, PngRgbAndGreyAt8And16BitsMatchOiio) {
    for (const auto& [colour, depth] : {std::pair{2, 8}, {2, 16}, {0, 8}, {0, 16}}) {
        const std::string path = temp_path("counting_" + std::to_string(colour) + "_" + std::to_string(depth) + ".png");
        write_counting_png(path, 13, 9, colour, depth);
        expect_same_as_oiio(path);
    }
}

TEST(ImageReaders, PngWithAlphaMatchesOiio) {
    // OIIO associates PNG alpha; such files are left to it.
    const std::string path = temp_path("rgba.png");
    Image img = pattern(6, 6, {"R", "G", "B", "A"});
    for (float& v : img.pixels) v = v / 15.0f;
    write_png(path, img);
    expect_same_as_oiio(path);
}

TEST(ImageReaders, SrgbDecodingAppliesToDirectlyReadPngs) {
    const std::string path = temp_path("srgb.png");
    write_counting_png(path, 4, 4, 2, 8);
    const Image raw = read_image(path, ReadOptions{Decode::raw});
    const Image linear = read_image(path);
    for (std::size_t i = 0; i < raw.pixels.size(); ++i) EXPECT_EQ(linear.pixels[i], srgb_to_linear(raw.pixels[i]));
}

TEST(ImageReaders, TruncatedExrIsBadInputNamingTheFile) {
    const std::string path = temp_path("truncated.exr");
    write_exr(path, pattern(64, 64, {"R", "G", "B"}));
    fs::resize_file(path, fs::file_size(path) / 2);
    try {
        read_image(path);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
}
