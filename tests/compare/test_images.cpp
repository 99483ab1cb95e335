#include "test_images.h"

namespace glassbench::test {

Image solid_rgb(int width, int height, float r, float g, float b) {
    Image img(width, height, {"R", "G", "B"});
    for (std::size_t i = 0; i < img.pixels.size(); i += 3) {
        img.pixels[i] = r;
        img.pixels[i + 1] = g;
        img.pixels[i + 2] = b;
    }
    return img;
}

Image grey_rgb(int width, int height, const std::function<float(int, int)>& f) {
    Image img(width, height, {"R", "G", "B"});
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = f(x, y);
    return img;
}

Image with_channel(const Image& image, const std::string& name, const std::function<float(int, int)>& f) {
    std::vector<std::string> names = image.channels;
    names.push_back(name);
    Image out(image.width, image.height, names);
    const int nc = image.num_channels();
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < nc; ++c) out.at(x, y, c) = image.at(x, y, c);
            out.at(x, y, nc) = f(x, y);
        }
    return out;
}

ColourPlanes planes(const Image& image) { return colour_planes(image, "test image"); }

std::string write_test_image(const std::string& dir, const std::string& name, const Image& image) {
    const std::string path = dir + "/" + name;
    write_image(path, image);
    return path;
}

}  // namespace glassbench::test
