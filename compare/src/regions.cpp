#include "glassbench/compare/regions.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "glassbench/core/error.h"

namespace glassbench {

const std::vector<std::string>& region_names() {
    static const std::vector<std::string> names{"image", "object", "background", "silhouette"};
    return names;
}

namespace {

constexpr const char* kObjectRegionPrefix = "object.";

std::string object_region_name_pattern() { return std::string(kObjectRegionPrefix) + "<k>"; }

}  // namespace

std::string object_region_name(int id) { return fmt::format("{}{}", kObjectRegionPrefix, id); }

int object_region_id(const std::string& region) {
    const std::string prefix = kObjectRegionPrefix;
    if (region.rfind(prefix, 0) != 0) return -1;
    const std::string digits = region.substr(prefix.size());
    // One spelling per object, so a bound names a region exactly as the report does.
    if (digits.empty() || digits.size() > 6 || (digits.size() > 1 && digits[0] == '0')) return -1;
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
    return std::stoi(digits);
}

bool is_region_name(const std::string& region) {
    const auto& names = region_names();
    return std::find(names.begin(), names.end(), region) != names.end() || object_region_id(region) >= 0;
}

std::string region_name_list() { return fmt::format("{}, {}", fmt::join(region_names(), ", "), object_region_name_pattern()); }

std::vector<std::string> Regions::names() const {
    if (!available()) return {"image"};
    std::vector<std::string> out{"image", "object"};
    for (int id : objects) out.push_back(object_region_name(id));
    out.insert(out.end(), region_names().begin() + 2, region_names().end());
    return out;
}

std::string Regions::absence(const std::string& region, const std::string& image) const {
    if (!is_region_name(region)) return "is not a region name";
    if (!available()) return fmt::format("needs a coverage channel or --mask ({} has none)", image);
    return fmt::format("is not a region of {} (its regions: {})", image, fmt::join(names(), ", "));
}

std::vector<unsigned char> Regions::mask(const std::string& region) const {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (region == "image") return std::vector<unsigned char>(n, 1);
    const auto& fixed = region_names();
    const auto it = std::find(fixed.begin() + 1, fixed.end(), region);
    const int id = object_region_id(region);
    const bool has = available() && (it != fixed.end() || std::count(objects.begin(), objects.end(), id) > 0);
    if (!has) throw InputError("region '" + region + "' " + absence(region));
    std::vector<unsigned char> m(n);
    if (id >= 0) {
        for (std::size_t i = 0; i < n; ++i) m[i] = object_ids[i] == id;
        return m;
    }
    const auto wanted = static_cast<Region>(it - fixed.begin() - 1);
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
    Regions r{width, height, std::vector<Region>(coverage.size()), std::move(source), {}, {}};
    for (std::size_t i = 0; i < coverage.size(); ++i)
        r.labels[i] = band[i] ? Region::silhouette : cls[i] == 2 ? Region::object : Region::background;
    return r;
}

namespace {

// The ids as integers; -1 for none.
std::vector<int> object_indices(const std::vector<float>& object_id, int width, const std::string& source) {
    std::vector<int> ids(object_id.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const float v = object_id[i];
        if (!(v >= -1.0f && v < 1e6f && v == std::floor(v)))
            throw InputError(fmt::format("{}: channel object_id: pixel ({}, {}) holds {}, not an object index (an integer >= -1)",
                                         source, i % width, i / width, v));
        ids[i] = static_cast<int>(v);
    }
    return ids;
}

// Pixels of an object with a 4-neighbour of another object: both sides of where two objects meet
// (where one meets nothing, the coverage's silhouette band already applies).
std::vector<unsigned char> id_edges(const std::vector<int>& ids, int w, int h) {
    std::vector<unsigned char> edge(ids.size());
    const auto other = [&](std::size_t i, std::size_t j) { return ids[j] >= 0 && ids[j] != ids[i]; };
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
        edge[i] = ids[i] >= 0 && ((x > 0 && other(i, i - 1)) || (x + 1 < w && other(i, i + 1)) ||
                                  (y > 0 && other(i, i - w)) || (y + 1 < h && other(i, i + w)));
    }
    return edge;
}

}  // namespace

void add_object_regions(Regions& regions, const std::vector<float>& object_id, const RegionOptions& options,
                        const std::string& source) {
    if (!regions.available()) return;
    if (object_id.size() != regions.labels.size())
        throw Error(fmt::format("{}: object_id has {} pixels, the regions {}", source, object_id.size(), regions.labels.size()));
    const int w = regions.width, h = regions.height;
    const std::vector<int> ids = object_indices(object_id, w, source);
    std::set<int> seen;
    for (int id : ids)
        if (id >= 0) seen.insert(id);
    if (seen.size() < 2) return;  // one object: its region is "object", and the report stays as it was
    // Where one object stands in front of another, coverage is full across the front one's rim, so
    // no silhouette band keeps that rim out of "object"; the band about the id edges does, as the
    // silhouette band does where the object meets the background. One pixel wider: an id edge
    // pixel is often mixed, as a partial pixel would be, and the coverage band's edge takes the
    // partial pixel and the full one beside it.
    const auto seam = dilate(id_edges(ids, w, h), w, h, options.silhouette_radius + 1);
    regions.objects.assign(seen.begin(), seen.end());
    regions.object_ids.assign(ids.size(), -1);
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (regions.labels[i] == Region::object && !seam[i]) regions.object_ids[i] = ids[i];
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
