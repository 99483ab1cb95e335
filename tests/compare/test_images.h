// Small synthetic images for the compare tests, built in memory and written to temp files.
// Depends on the foundation's Image.
#pragma once

#include <functional>
#include <string>

#include "glassbench/core/image.h"
#include "glassbench/compare/metrics.h"

namespace glassbench::test {

// An RGB image with every pixel (r, g, b).
Image solid_rgb(int width, int height, float r, float g, float b);

// An RGB image whose pixel (x, y) is f(x, y) (grey).
Image grey_rgb(int width, int height, const std::function<float(int, int)>& f);

// Adds a channel named `name` with value f(x, y).
Image with_channel(const Image& image, const std::string& name, const std::function<float(int, int)>& f);

// colour_planes(image) for an image known to have R, G, B.
ColourPlanes planes(const Image& image);

// Writes image to dir/name (format by extension) and returns the path.
std::string write_test_image(const std::string& dir, const std::string& name, const Image& image);

}  // namespace glassbench::test
