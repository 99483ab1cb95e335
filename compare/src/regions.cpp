#include "glassbench/compare/regions.h"

#include <algorithm>

#include "glassbench/core/error.h"

namespace glassbench {

const std::vector<std::string>& region_names() {
    static const std::vector<std::string> names{"image", "object", "background", "silhouette"};
    return names;
}

std::vector<unsigned char> Regions::mask(const std::string& region) const {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (region == "image") return std::vector<unsigned char>(n, 1);
    if (!available()) throw InputError("region '" + region + "' needs a coverage channel or a mask image");
    const auto& names = region_names();
    const auto it = std::find(names.begin() + 1, names.end(), region);
    if (it == names.end()) throw InputError("unknown region '" + region + "'");
    const auto wanted = static_cast<Region>(it - names.begin() - 1);
    std::vector<unsigned char> m(n);
    for (std::size_t i = 0; i < n; ++i) m[i] = labels[i] == wanted;
    return m;
}

namespace {

// 0 empty, 1 partial, 2 full.
std::vector<unsigned char> classify(const std::vector<float>& coverage, float eps) {
    std::vector<unsigned char> c(coverage.size());
    for (std::size_t i = 0; i < c.size(); ++i)
        c[i] = coverage[i] >= 1 - eps ? 2 : coverage[i] > eps ? 1 : 0;
    return c;
}

std::vector<unsigned char> edge_pixels(const std::vector<unsigned char>& cls, int w, int h) {
    std::vector<unsigned char> edge(cls.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            bool e = cls[i] == 1;
            if (x > 0) e = e || cls[i - 1] != cls[i];
            if (x + 1 < w) e = e || cls[i + 1] != cls[i];
            if (y > 0) e = e || cls[i - w] != cls[i];
            if (y + 1 < h) e = e || cls[i + w] != cls[i];
            edge[i] = e;
        }
    return edge;
}

// Square dilation by radius r, done as a row pass and a column pass.
std::vector<unsigned char> dilate(const std::vector<unsigned char>& in, int w, int h, int r) {
    std::vector<unsigned char> rows(in.size()), out(in.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            unsigned char v = 0;
            for (int k = std::max(0, x - r); k <= std::min(w - 1, x + r) && !v; ++k) v = in[static_cast<std::size_t>(y) * w + k];
            rows[static_cast<std::size_t>(y) * w + x] = v;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            unsigned char v = 0;
            for (int k = std::max(0, y - r); k <= std::min(h - 1, y + r) && !v; ++k) v = rows[static_cast<std::size_t>(k) * w + x];
            out[static_cast<std::size_t>(y) * w + x] = v;
        }
    return out;
}

}  // namespace

Regions regions_from_coverage(const std::vector<float>& coverage, int width, int height,
                              const RegionOptions& options, std::string source) {
    if (options.silhouette_radius < 0) throw InputError("silhouette radius must be >= 0");
    const auto cls = classify(coverage, options.coverage_epsilon);
    const auto band = dilate(edge_pixels(cls, width, height), width, height, options.silhouette_radius);
    Regions r{width, height, std::vector<Region>(coverage.size()), std::move(source)};
    for (std::size_t i = 0; i < coverage.size(); ++i)
        r.labels[i] = band[i] ? Region::silhouette : cls[i] == 2 ? Region::object : Region::background;
    return r;
}

std::vector<float> mask_coverage(const Image& mask) {
    int c = mask.channel_index("coverage");
    if (c < 0) c = mask.channel_index("A");
    if (c < 0) c = 0;
    std::vector<float> out(static_cast<std::size_t>(mask.width) * mask.height);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = mask.pixels[i * mask.channels.size() + c];
    return out;
}

}  // namespace glassbench
