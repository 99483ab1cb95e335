// Heatmaps: a per-pixel map colour-mapped through OIIO's colour maps, with a colour bar and
// numeric labels drawn by OIIO's text rendering; and a labelled side-by-side sheet
// (reference | test | heatmap) with one shared exposure. Results are linear RGB Images, so
// write_png encodes them to sRGB correctly. Depends on OIIO (through core/oiio_module.h) and a TrueType font
// (DejaVu Sans from Debian's fonts-dejavu-core).
#pragma once

#include <string>
#include <vector>

#include "glassbench/core/image.h"
#include "glassbench/compare/metrics.h"

namespace glassbench {

enum class HeatScale { linear, log };

// The colour maps offered: magma (default), inferno, viridis, plasma, turbo.
const std::vector<std::string>& colormap_names();

struct HeatmapOptions {
    std::string colormap = "magma";       // one of colormap_names()
    bool automatic_range = true;          // true: see heatmap_range(); false: [lo, hi] below
    double lo = 0;                        // value at the bottom of the colour bar (fixed range)
    double hi = 1;                        // value at the top of the colour bar (fixed range)
    HeatScale scale = HeatScale::linear;  // log: positions follow log10(value); needs lo > 0
    std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";  // TrueType font for labels
    int font_size = 12;                   // pixels
    std::string title;                    // drawn above the colour bar, e.g. "flip (HDR)"
};

struct HeatRange {
    double lo = 0;
    double hi = 1;
};

// The range of a heatmap. Fixed: (lo, hi), validated (lo < hi, lo > 0 for log). Automatic:
// "flip" [0, 1]; "ssim" [min, 1]; other maps [0, max]; a degenerate range becomes [0, 1]; with
// log scale [hi / 1000, hi]. Pixels with valid[i] == 0 are ignored (valid may be empty).
HeatRange heatmap_range(FloatView values, const std::vector<unsigned char>& valid,
                        const std::string& metric, const HeatmapOptions& options);

// Position in [0, 1] of value v on the colour bar (clamped).
float heat_position(double v, const HeatRange& range, HeatScale scale);

// The colour-mapped map with a colour bar, tick labels and the title on a dark grey canvas at
// least 120 pixels tall; excluded pixels (valid[i] == 0) are drawn mid grey. Throws InputError
// for an unknown colour map and Error if the font cannot be used.
Image render_heatmap(FloatView values, int width, int height, const std::vector<unsigned char>& valid,
                     const HeatRange& range, const HeatmapOptions& options);

// The exposure (stops) the sheet uses when none is given: 0 if the reference's luminance never
// exceeds 1, else -log2 of its 99th-percentile luminance, so bright HDR content is not all white.
double automatic_exposure(const ColourPlanes& reference);

// reference | test | heatmap side by side, each under a label; reference and test through
// tone_map(v, exposure, curve) (core/image.h: linear values in [0, 1]), the heatmap as rendered.
Image render_sheet(const ColourPlanes& reference, const ColourPlanes& test, const Image& heatmap, double exposure,
                   const HeatmapOptions& options, ToneMap curve = ToneMap::clip);

}  // namespace glassbench
