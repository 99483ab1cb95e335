// Image encodings for the HTML pages (report and live view): box-filtered Radiance RGBE and base64.
// Depends on image.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "glassbench/core/image.h"

namespace glassbench {

// An image as the page embeds it: Radiance RGBE, 4 bytes per pixel, rows from the top.
struct RgbeImage {
    int width = 0;                 // pixels
    int height = 0;                // pixels
    std::vector<std::uint8_t> bytes;  // width*height*4: R, G, B mantissas and a shared exponent
};

// The image box-filtered by the smallest integer factor that brings both sides to at most
// `max_size` (the image itself if it already fits); negative and non-finite values count as 0.
Image box_downsample(const Image& image, int max_size);

// Encodes the "R", "G", "B" channels (linear) after box_downsample; negative and non-finite values
// become 0, which RGBE cannot hold (Ward, "Real Pixels", Graphics Gems II, 1991).
RgbeImage encode_rgbe(const Image& image, int max_size);
// The inverse of encode_rgbe for one pixel (the page's script does the same): linear RGB.
void decode_rgbe(const std::uint8_t* rgbe, float rgb[3]);

std::string base64_encode(const std::uint8_t* data, std::size_t size);

}  // namespace glassbench
