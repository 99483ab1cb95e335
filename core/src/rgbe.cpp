#include "glassbench/core/rgbe.h"

#include <algorithm>
#include <cmath>

#include "glassbench/core/error.h"

namespace glassbench {

namespace {

// Ward's encoding: the largest channel's binary exponent is shared and each channel keeps 8 bits
// of mantissa relative to it, so the relative error is at most 2^-8 of the largest channel.
void encode_pixel(float r, float g, float b, std::uint8_t* out) {
    const auto clean = [](float v) { return std::isfinite(v) && v > 0.0f ? std::min(v, 1e30f) : 0.0f; };
    r = clean(r), g = clean(g), b = clean(b);
    const float v = std::max({r, g, b});
    if (v < 1e-32f) {
        std::fill(out, out + 4, std::uint8_t{0});
        return;
    }
    int e = 0;
    const float scale = std::frexp(v, &e) * 256.0f / v;
    out[0] = static_cast<std::uint8_t>(std::min(255.0f, r * scale));
    out[1] = static_cast<std::uint8_t>(std::min(255.0f, g * scale));
    out[2] = static_cast<std::uint8_t>(std::min(255.0f, b * scale));
    out[3] = static_cast<std::uint8_t>(e + 128);
}

}  // namespace

Image box_downsample(const Image& image, int max_size) {
    if (image.width <= 0 || image.height <= 0 || max_size < 1) throw Error("box_downsample: empty image or size cap");
    const int factor = (std::max(image.width, image.height) + max_size - 1) / max_size;
    Image out((image.width + factor - 1) / factor, (image.height + factor - 1) / factor, image.channels);
    const int nc = image.num_channels();
    std::vector<double> sum(nc);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            std::fill(sum.begin(), sum.end(), 0.0);
            int n = 0;
            for (int j = y * factor; j < std::min(image.height, (y + 1) * factor); ++j)
                for (int i = x * factor; i < std::min(image.width, (x + 1) * factor); ++i, ++n)
                    for (int c = 0; c < nc; ++c) {
                        const float v = image.at(i, j, c);
                        sum[c] += std::isfinite(v) && v > 0.0f ? v : 0.0f;
                    }
            for (int c = 0; c < nc; ++c) out.at(x, y, c) = static_cast<float>(sum[c] / n);
        }
    return out;
}

RgbeImage encode_rgbe(const Image& image, int max_size) {
    const Image small = box_downsample(image.select({"R", "G", "B"}), max_size);
    RgbeImage out;
    out.width = small.width;
    out.height = small.height;
    out.bytes.resize(static_cast<std::size_t>(out.width) * out.height * 4);
    for (std::size_t p = 0; p < static_cast<std::size_t>(out.width) * out.height; ++p)
        encode_pixel(small.pixels[3 * p], small.pixels[3 * p + 1], small.pixels[3 * p + 2], &out.bytes[4 * p]);
    return out;
}

void decode_rgbe(const std::uint8_t* rgbe, float rgb[3]) {
    // The page's script decodes the same way: (mantissa + 0.5) * 2^(e - 136), e = 0 is black.
    const float unit = rgbe[3] == 0 ? 0.0f : std::ldexp(1.0f, static_cast<int>(rgbe[3]) - 136);
    for (int c = 0; c < 3; ++c) rgb[c] = (rgbe[c] + 0.5f) * unit;
}

std::string base64_encode(const std::uint8_t* data, std::size_t size) {
    static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((size + 2) / 3 * 4);
    for (std::size_t i = 0; i < size; i += 3) {
        const std::uint32_t b = (std::uint32_t{data[i]} << 16) | (i + 1 < size ? std::uint32_t{data[i + 1]} << 8 : 0u) |
                                (i + 2 < size ? std::uint32_t{data[i + 2]} : 0u);
        out += table[(b >> 18) & 63];
        out += table[(b >> 12) & 63];
        out += i + 1 < size ? table[(b >> 6) & 63] : '=';
        out += i + 2 < size ? table[b & 63] : '=';
    }
    return out;
}

}  // namespace glassbench
