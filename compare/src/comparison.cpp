#include "glassbench/compare/comparison.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>

#include "glassbench/core/error.h"

namespace glassbench {

namespace {

std::vector<std::string> compared_channels(const std::vector<std::string>& channels) {
    static const std::vector<std::string> auxiliary{"coverage", "rays", "tail", "object_id", "undefined", "tir", "fresnel_clamped"};
    // The reference's layers (docs/reference.md, "Channels"): per order, and the paths that met an object again.
    static const std::vector<std::string> layers{"order", "self_interaction.", "inter_object."};
    std::vector<std::string> kept;
    for (const auto& c : channels)
        if (std::find(auxiliary.begin(), auxiliary.end(), c) == auxiliary.end() &&
            std::none_of(layers.begin(), layers.end(), [&](const std::string& l) { return c.rfind(l, 0) == 0; }))
            kept.push_back(c);
    return kept;
}

void check_comparable(const InputInfo& ref, const InputInfo& test) {
    if (ref.width != test.width || ref.height != test.height)
        throw InputError(fmt::format("size mismatch: {} is {}x{}, {} is {}x{}", ref.path, ref.width, ref.height,
                                     test.path, test.width, test.height));
    // What is compared is colour and alpha. The renderers' auxiliary channels (coverage, the
    // reference's rays and per-order layers, the raster's failure flags) differ by design and are
    // not compared, so glassbench's own outputs compare directly; the rest must match exactly.
    if (compared_channels(ref.channels) != compared_channels(test.channels))
        throw InputError(fmt::format("channel mismatch: {} has {}, {} has {}", ref.path, fmt::join(ref.channels, ","),
                                     test.path, fmt::join(test.channels, ",")));
}

void check_finite(const InputInfo& info, const CompareOptions& options) {
    if (info.nonfinite > 0 && options.nonfinite == NonFinite::error)
        throw InputError(fmt::format("{}: {} NaN/Inf value(s) (--nonfinite exclude leaves those pixels out)",
                                     info.path, info.nonfinite));
}

// Marks pixels whose colour is not finite in either plane set and replaces those values by 0 so
// that no NaN reaches a filter; returns the number of excluded pixels.
std::size_t sanitise(ColourPlanes& ref, ColourPlanes& test, std::vector<unsigned char>& valid) {
    valid.assign(ref.size(), 1);
    std::size_t excluded = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        float* v[6] = {&ref.r[i], &ref.g[i], &ref.b[i], &test.r[i], &test.g[i], &test.b[i]};
        for (float* p : v)
            if (!std::isfinite(*p)) {
                valid[i] = 0;
                *p = 0;
            }
        excluded += !valid[i];
    }
    return excluded;
}

float max_value(const ColourPlanes& p) {
    float m = 0;
    for (const auto* plane : {&p.r, &p.g, &p.b})
        for (float v : *plane) m = std::max(m, v);
    return m;
}

float max_luminance(const ColourPlanes& p) {
    const auto y = p.luminance();
    return y.empty() ? 0.0f : *std::max_element(y.begin(), y.end());
}

Regions coverage_regions(const ImageView& ref, const ImageView& test, const Image* mask, const CompareOptions& options) {
    const int w = ref.width, h = ref.height;
    if (mask) {
        if (mask->width != w || mask->height != h)
            throw InputError(fmt::format("{}: mask is {}x{}, the images are {}x{}", options.mask, mask->width,
                                         mask->height, w, h));
        return regions_from_coverage(mask_coverage(*mask), w, h, options.regions, "mask " + options.mask);
    }
    for (const auto& [image, name] : {std::pair{&ref, "reference"}, std::pair{&test, "test"}}) {
        if (image->channel_index("coverage") < 0) continue;
        return regions_from_coverage(image->channel("coverage"), w, h, options.regions, std::string(name) + " channel coverage");
    }
    return Regions{w, h, {}, "none", {}, {}};
}

// The coverage regions, and on a reference of several objects one region per object: the
// object_id channel is the reference's, the renderer that knows which object a ray hit.
Regions find_regions(const ImageView& ref, const ImageView& test, const Image* mask, const CompareOptions& options,
                     const std::string& ref_path) {
    Regions r = coverage_regions(ref, test, mask, options);
    if (ref.channel_index("object_id") >= 0) add_object_regions(r, ref.channel("object_id"), options.regions, ref_path);
    return r;
}

void report_phase(const CompareOptions& o, int done) {
    if (o.progress) o.progress(done, kComparePhases);
}

void compute_maps(Comparison& c) {
    const auto& o = c.options;
    c.maps.width = c.reference.width;
    c.maps.height = c.reference.height;
    add_difference_maps(c.reference_colour, c.test_colour, o.difference, c.maps);
    report_phase(o, 4);
    if (c.hdr) {
        c.exposures = flip_exposure_range(c.reference_colour, c.valid);
        c.maps.maps.push_back({"flip", flip_hdr(c.reference_colour, c.test_colour, c.exposures, o.flip)});
    } else {
        c.maps.maps.push_back({"flip", flip_ldr(c.reference_colour, c.test_colour, o.flip)});
    }
    report_phase(o, 5);
    SsimOptions ssim;
    ssim.dynamic_range = c.ssim_dynamic_range;
    c.maps.maps.push_back({"ssim", ssim_map(c.reference_colour.luminance(), c.test_colour.luminance(),
                                            c.maps.width, c.maps.height, ssim)});
    report_phase(o, 6);
}

void compute_stats(Comparison& c) {
    const std::vector<std::string> regions = c.regions.names();
    c.stats.resize(regions.size());
    const std::size_t nmaps = c.maps.maps.size();
    for (std::size_t r = 0; r < regions.size(); ++r) {
        auto& rs = c.stats[r];
        rs.region = regions[r];
        rs.maps.resize(nmaps);
    }
    std::vector<std::vector<unsigned char>> selects(regions.size());
    for (std::size_t r = 0; r < regions.size(); ++r) {
        selects[r] = c.regions.mask(regions[r]);
        for (std::size_t i = 0; i < selects[r].size(); ++i) selects[r][i] &= c.valid[i];
        c.stats[r].pixels = static_cast<std::size_t>(std::count(selects[r].begin(), selects[r].end(), 1));
    }
    tbb::parallel_for(std::size_t{0}, regions.size() * nmaps, [&](std::size_t job) {
        const std::size_t r = job / nmaps, m = job % nmaps;
        StatsOptions so = c.options.stats;
        so.weighted = c.maps.maps[m].name == "flip";
        c.stats[r].maps[m] = compute_map_stats(c.maps.maps[m].values, c.maps.width, selects[r], so);
    });
}

}  // namespace

const std::vector<std::string>& map_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& kind : difference_kinds())
            for (const auto& ch : difference_channels()) n.push_back(ch.empty() ? kind : kind + "." + ch);
        n.push_back("flip");
        n.push_back("ssim");
        return n;
    }();
    return names;
}

namespace {

const std::vector<std::string>& stat_names() {
    static const std::vector<std::string> names{"mean", "rms", "min", "max", "median", "p25", "p75", "p95", "p99"};
    return names;
}

const std::vector<std::string>& weighted_names() {
    static const std::vector<std::string> names{"weighted_median", "weighted_q1", "weighted_q3"};
    return names;
}

double stat_value(const MapStats& s, const std::string& stat) {
    const double values[] = {s.mean, s.rms, s.min, s.max, s.median, s.p25, s.p75, s.p95, s.p99,
                             s.weighted_median, s.weighted_q1, s.weighted_q3};
    const auto& names = stat_names();
    const auto it = std::find(names.begin(), names.end(), stat);
    if (it != names.end()) return values[it - names.begin()];
    const auto& w = weighted_names();
    return values[names.size() + (std::find(w.begin(), w.end(), stat) - w.begin())];
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

// Splits "<map>.<stat>" at the last dot.
std::pair<std::string, std::string> split_quantity(const std::string& name) {
    const auto dot = name.find_last_of('.');
    if (dot == std::string::npos) return {name, ""};
    return {name.substr(0, dot), name.substr(dot + 1)};
}

}  // namespace

std::size_t map_index(const std::string& map) {
    const auto& names = map_names();
    const auto it = std::find(names.begin(), names.end(), map);
    if (it == names.end()) throw InputError(fmt::format("unknown metric '{}' (one of {})", map, fmt::join(names, ", ")));
    return static_cast<std::size_t>(it - names.begin());
}

bool is_quantity_name(const std::string& name) {
    if (name == "psnr" || name == "rmse") return true;
    const auto [head, tail] = split_quantity(name);
    if ((head == "psnr" || head == "rmse") && contains({"R", "G", "B", "Y"}, tail)) return true;
    if (!contains(map_names(), head)) return false;
    return contains(stat_names(), tail) || (head == "flip" && contains(weighted_names(), tail));
}

const RegionStats* Comparison::find_region(const std::string& region) const {
    for (const auto& s : stats)
        if (s.region == region) return &s;
    return nullptr;
}

double Comparison::quantity(const std::string& region, const std::string& name) const {
    if (!is_quantity_name(name)) throw InputError("unknown quantity '" + name + "'");
    const RegionStats* rs = find_region(region);
    if (!rs) throw InputError("region '" + region + "' " + regions.absence(region));
    const auto [head, tail] = split_quantity(name);
    if (head == "psnr" || head == "rmse") {
        const double mse = rs->maps[map_index(tail.empty() ? "sq" : "sq." + tail)].mean;
        return head == "psnr" ? psnr_from_mse(mse, options.psnr_peak) : std::sqrt(mse);
    }
    return stat_value(rs->maps[map_index(head)], tail);
}

InputInfo describe_input(const std::string& path, const Image& image) {
    InputInfo info = describe_input(path, ImageView(image));
    info.provenance = image.attributes;
    return info;
}

InputInfo describe_input(const std::string& path, const ImageView& image) {
    InputInfo info;
    info.path = path;
    info.width = image.width;
    info.height = image.height;
    info.channels = image.channels;
    info.nonfinite = count_nonfinite(image);
    return info;
}

Comparison compare_images(const ImageView& reference, const ImageView& test, InputInfo reference_info, InputInfo test_info,
                          const CompareOptions& options, const Image* mask) {
    Comparison c;
    c.reference = std::move(reference_info);
    c.test = std::move(test_info);
    c.options = options;
    check_comparable(c.reference, c.test);
    check_finite(c.reference, options);
    check_finite(c.test, options);
    c.regions = find_regions(reference, test, mask, options, c.reference.path);
    c.reference_colour = colour_planes(reference, c.reference.path);
    c.test_colour = colour_planes(test, c.test.path);
    c.excluded_pixels = sanitise(c.reference_colour, c.test_colour, c.valid);
    c.reference.max_value = max_value(c.reference_colour);
    c.test.max_value = max_value(c.test_colour);
    const bool hdr_input = c.reference.float_file || c.test.float_file || c.reference.max_value > 1 ||
                           c.test.max_value > 1;
    c.hdr = options.flip_mode == FlipMode::hdr || (options.flip_mode == FlipMode::automatic && hdr_input);
    c.ssim_dynamic_range = options.ssim_dynamic_range > 0 ? options.ssim_dynamic_range
                           : c.hdr ? std::max(1e-6, static_cast<double>(max_luminance(c.reference_colour)))
                                   : 1.0;
    report_phase(options, 3);
    compute_maps(c);
    compute_stats(c);
    report_phase(options, kComparePhases);
    return c;
}

Comparison compare_files(const std::string& reference, const std::string& test, const CompareOptions& options) {
    const ImageFile ref = read_image_file(reference);
    report_phase(options, 1);
    const ImageFile tst = read_image_file(test);
    report_phase(options, 2);
    InputInfo ri = describe_input(reference, ref.image), ti = describe_input(test, tst.image);
    ri.float_file = ref.float_format;
    ti.float_file = tst.float_format;
    Image mask;
    if (!options.mask.empty()) {
        ReadOptions raw;
        raw.decode = Decode::raw;
        mask = read_image(options.mask, raw);
    }
    return compare_images(ref.image, tst.image, std::move(ri), std::move(ti), options, options.mask.empty() ? nullptr : &mask);
}

}  // namespace glassbench
