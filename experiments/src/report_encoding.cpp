// The report's image and byte encodings: box-filtered RGBE and base64.
#include <algorithm>
#include <cmath>

#include "glassbench/error.h"
#include "glassbench/report.h"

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

RgbeImage encode_rgbe(const std::vector<float>& rgb, int width, int height, int max_size) {
    if (width <= 0 || height <= 0 || max_size < 1 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
        throw Error("encode_rgbe: image size and pixel count disagree");
    const int factor = (std::max(width, height) + max_size - 1) / max_size;
    RgbeImage out;
    out.width = (width + factor - 1) / factor;
    out.height = (height + factor - 1) / factor;
    out.bytes.resize(static_cast<std::size_t>(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            double sum[3] = {0, 0, 0};
            int n = 0;
            for (int j = y * factor; j < std::min(height, (y + 1) * factor); ++j)
                for (int i = x * factor; i < std::min(width, (x + 1) * factor); ++i, ++n)
                    for (int c = 0; c < 3; ++c) {
                        const float v = rgb[(static_cast<std::size_t>(j) * width + i) * 3 + c];
                        sum[c] += std::isfinite(v) && v > 0.0f ? v : 0.0f;
                    }
            encode_pixel(static_cast<float>(sum[0] / n), static_cast<float>(sum[1] / n), static_cast<float>(sum[2] / n),
                         &out.bytes[(static_cast<std::size_t>(y) * out.width + x) * 4]);
        }
    }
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
