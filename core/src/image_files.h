// Readers that decode EXR and PNG files without OIIO (image.cpp's read_image chooses among them).
// Each returns false, having read nothing, for a file it does not take; read_image then asks OIIO.
#pragma once

#include <string>

#include "glassbench/core/oiio_module.h"

namespace glassbench::image_files {

// Throws InputError unless a decoded width x height x nchannels float image fits the byte budget
// (memory_budget.h); every reader calls it before allocating pixels.
void check_decoded_size(const std::string& path, long long width, long long height, int nchannels);

// OpenEXR: scanline or tiled, half or float channels whose order OIIO would not change beyond
// putting R, G, B, Y, A first in each layer (exr_file.cpp says which names those are).
bool read_exr(const std::string& path, long long max_pixels, oiio_module::DecodedImage& out);

// libpng: 8- or 16-bit grey or RGB without transparency, the files OIIO decodes without
// premultiplying (PNG alpha is associated by OIIO, so files with alpha are left to it).
bool read_png(const std::string& path, long long max_pixels, oiio_module::DecodedImage& out);

}  // namespace glassbench::image_files
