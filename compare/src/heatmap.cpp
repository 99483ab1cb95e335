#include "glassbench/compare/heatmap.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/core/oiio_module.h"
#include "glassbench/compare/statistics.h"

namespace glassbench {

namespace {

constexpr float background = 0.03f;  // linear grey of the canvas (about 0.19 in sRGB)
constexpr int margin = 8;
constexpr int bar_width = 16;
constexpr int min_body_height = 120;

Image rgb_canvas(int w, int h) {
    Image canvas(w, h, {"R", "G", "B"});
    std::fill(canvas.pixels.begin(), canvas.pixels.end(), background);
    return canvas;
}

// Colour-maps a plane of positions in [0, 1] (linear output, as OIIO defines its maps).
Image colour_mapped(const std::vector<float>& t, int w, int h, const std::string& map) {
    Image out(w, h, {"R", "G", "B"});
    oiio_module::functions().colour_map(t.data(), t.size(), map, out.pixels.data());
    return out;
}

void draw_text(Image& canvas, int x, int y, const std::string& text, const HeatmapOptions& o) {
    oiio_module::functions().draw_text(canvas.pixels.data(), canvas.width, canvas.height, x, y, text, o.font_size,
                                       o.font);
}

// Copies src's RGB onto canvas with its top left corner at (x0, y0), clipped to the canvas.
void paste(Image& canvas, int x0, int y0, const Image& src) {
    const Image rgb = src.num_channels() == 3 ? src : src.select({"R", "G", "B"});
    for (int y = std::max(0, -y0); y < rgb.height && y0 + y < canvas.height; ++y)
        for (int x = std::max(0, -x0); x < rgb.width && x0 + x < canvas.width; ++x)
            for (int c = 0; c < 3; ++c) canvas.at(x0 + x, y0 + y, c) = rgb.at(x, y, c);
}

void fill_row(Image& canvas, int x0, int x1, int y, const float (&colour)[3]) {
    if (y < 0 || y >= canvas.height) return;
    for (int x = std::max(0, x0); x < std::min(x1, canvas.width); ++x)
        for (int c = 0; c < 3; ++c) canvas.at(x, y, c) = colour[c];
}

std::string tick_label(double v) { return fmt::format("{:.3g}", v); }

// The colour bar at (x0, y0) of height h, ticks and labels to its right.
void draw_colour_bar(Image& canvas, int x0, int y0, int h, const HeatRange& range, const HeatmapOptions& o) {
    std::vector<float> t(static_cast<std::size_t>(bar_width) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < bar_width; ++x) t[static_cast<std::size_t>(y) * bar_width + x] = 1.0f - (y + 0.5f) / h;
    paste(canvas, x0, y0, colour_mapped(t, bar_width, h, o.colormap));
    const int ticks = std::clamp(h / 40, 2, 6);
    const float white[3] = {1, 1, 1};
    for (int k = 0; k < ticks; ++k) {
        const double f = static_cast<double>(k) / (ticks - 1);
        const double v = o.scale == HeatScale::log
                             ? std::pow(10.0, std::log10(range.lo) + f * (std::log10(range.hi) - std::log10(range.lo)))
                             : range.lo + f * (range.hi - range.lo);
        const int y = y0 + static_cast<int>(std::lround((1 - f) * (h - 1)));
        fill_row(canvas, x0 + bar_width, x0 + bar_width + 3, y, white);
        draw_text(canvas, x0 + bar_width + 5, y + o.font_size / 2 - 1, tick_label(v), o);
    }
}

}  // namespace

const std::vector<std::string>& colormap_names() {
    static const std::vector<std::string> names{"magma", "inferno", "viridis", "plasma", "turbo"};
    return names;
}

HeatRange heatmap_range(FloatView values, const std::vector<unsigned char>& valid,
                        const std::string& metric, const HeatmapOptions& o) {
    if (!o.automatic_range) {
        if (!(o.lo < o.hi)) throw InputError(fmt::format("heatmap range: lo must be < hi, got {},{}", o.lo, o.hi));
        if (o.scale == HeatScale::log && o.lo <= 0)
            throw InputError(fmt::format("heatmap range: log scale needs lo > 0, got {}", o.lo));
        return {o.lo, o.hi};
    }
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (valid.empty() || valid[i]) {
            lo = std::min(lo, values[i]);
            hi = std::max(hi, values[i]);
        }
    HeatRange r{0, hi > 0 ? hi : 1.0};
    if (metric == "flip") r = {0, 1};
    if (metric == "ssim") r = {lo < 1 ? lo : 0.0, 1};
    if (o.scale == HeatScale::log) r = {r.hi / 1000, r.hi > 0 ? r.hi : 1.0};
    return r;
}

float heat_position(double v, const HeatRange& r, HeatScale scale) {
    if (!std::isfinite(v)) return 0;
    const double t = scale == HeatScale::log
                         ? (std::log10(std::max(v, r.lo)) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo))
                         : (v - r.lo) / (r.hi - r.lo);
    return static_cast<float>(std::clamp(t, 0.0, 1.0));
}

Image render_heatmap(FloatView values, int width, int height, const std::vector<unsigned char>& valid,
                     const HeatRange& range, const HeatmapOptions& o) {
    const auto& maps = colormap_names();
    if (std::find(maps.begin(), maps.end(), o.colormap) == maps.end())
        throw InputError(fmt::format("colour map '{}': must be one of {}", o.colormap, fmt::join(maps, ", ")));
    const int title_h = o.font_size + 8, body_h = std::max(height, min_body_height);
    const int label_w = 7 * o.font_size / 2 + 8;  // room for "1.23e-05" at this font size
    Image canvas = rgb_canvas(width + 2 * margin + bar_width + label_w, title_h + body_h);
    std::vector<float> t(values.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = heat_position(values[i], range, o.scale);
    Image mapped = colour_mapped(t, width, height, o.colormap);
    const float grey[3] = {0.2f, 0.2f, 0.2f};
    for (std::size_t i = 0; i < valid.size(); ++i)
        if (!valid[i]) std::copy(grey, grey + 3, mapped.pixels.begin() + 3 * static_cast<std::ptrdiff_t>(i));
    paste(canvas, 0, title_h, mapped);
    // Keep half a label's height free above and below the bar so the end labels are not clipped.
    const int pad = o.font_size / 2 + 3;
    draw_colour_bar(canvas, width + margin, title_h + pad, body_h - 2 * pad, range, o);
    draw_text(canvas, width + margin, o.font_size + 2, o.title + (o.scale == HeatScale::log ? " (log)" : ""), o);
    return canvas;
}

double automatic_exposure(const ColourPlanes& reference) {
    const MapValues luminance = reference.luminance();
    std::vector<float> y(luminance.begin(), luminance.end());  // nearest_rank reorders it
    if (y.empty() || *std::max_element(y.begin(), y.end()) <= 1) return 0;
    const double p99 = nearest_rank(y, 0.99);
    return p99 > 0 ? -std::log2(p99) : 0;
}

Image render_sheet(const ColourPlanes& reference, const ColourPlanes& test, const Image& heatmap, double exposure,
                   const HeatmapOptions& o, ToneMap curve) {
    const int w = reference.width, h = reference.height, label_h = o.font_size + 8;
    // The heatmap brings its own title row of label_h, so all three panels start at the same height.
    Image sheet = rgb_canvas(2 * (w + margin) + heatmap.width, std::max(label_h + h, heatmap.height));
    const auto stops = static_cast<float>(exposure);
    const std::pair<const ColourPlanes*, const char*> panels[2] = {{&reference, "reference"}, {&test, "test"}};
    for (int p = 0; p < 2; ++p) {
        const ColourPlanes& c = *panels[p].first;
        Image img(w, h, {"R", "G", "B"});
        for (std::size_t i = 0; i < c.size(); ++i) {
            img.pixels[3 * i] = tone_map(c.r[i], stops, curve);
            img.pixels[3 * i + 1] = tone_map(c.g[i], stops, curve);
            img.pixels[3 * i + 2] = tone_map(c.b[i], stops, curve);
        }
        paste(sheet, p * (w + margin), label_h, img);
        const std::string label = std::string(panels[p].second) + (exposure != 0 ? fmt::format(" {:+.1f} EV", exposure) : "") +
                                  (curve == ToneMap::aces ? " ACES" : "");
        draw_text(sheet, p * (w + margin), o.font_size + 2, label, o);
    }
    paste(sheet, 2 * (w + margin), 0, heatmap);
    return sheet;
}

}  // namespace glassbench
