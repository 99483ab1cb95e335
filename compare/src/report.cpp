#include "glassbench/compare/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"

namespace glassbench {

namespace {

// A float option as the decimal it was written as (0.001, not 0.0010000000474974513).
double shortest(float v) { return std::stod(fmt::format("{}", v)); }

nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

// `path` (as the comparison was given it, relative to the working directory) relative to
// `base_dir`, through both directories' real locations (fs::relative), so a reader joining
// base_dir and the result reaches the same file even where a directory is a symbolic link; the
// absolute path where no relative one exists; unchanged for an empty base_dir.
std::string path_from(const std::string& path, const std::string& base_dir) {
    if (base_dir.empty()) return path;
    std::error_code ec;
    const std::filesystem::path relative = std::filesystem::relative(path, base_dir, ec);
    if (!ec && !relative.empty()) return relative.generic_string();
    return std::filesystem::absolute(path).lexically_normal().generic_string();
}

nlohmann::ordered_json input_json(const InputInfo& in, const std::string& base_dir) {
    nlohmann::ordered_json provenance = nlohmann::ordered_json::object();
    for (const auto& [key, value] : in.provenance) provenance[key] = value;
    return {{"path", path_from(in.path, base_dir)}, {"width", in.width}, {"height", in.height},
            {"channels", in.channels}, {"float_file", in.float_file}, {"max_value", shortest(in.max_value)},
            {"nonfinite", in.nonfinite}, {"provenance", provenance}};
}

std::string threshold_key(double t) { return fmt::format("{}", t); }


nlohmann::ordered_json map_stats_json(const MapStats& s, const StatsOptions& o) {
    nlohmann::ordered_json j{{"count", s.count}, {"mean", s.mean},     {"rms", s.rms},   {"min", s.min},
                     {"max", s.max},     {"max_at", {s.max_x, s.max_y}},          {"median", s.median},
                     {"p25", s.p25},     {"p75", s.p75},       {"p95", s.p95},   {"p99", s.p99}};
    if (s.has_weighted) {
        j["weighted_median"] = s.weighted_median;
        j["weighted_q1"] = s.weighted_q1;
        j["weighted_q3"] = s.weighted_q3;
    }
    nlohmann::ordered_json over = nlohmann::ordered_json::object();
    for (std::size_t t = 0; t < o.thresholds.size() && t < s.fraction_over.size(); ++t)
        over[threshold_key(o.thresholds[t])] = s.fraction_over[t];
    j["fraction_over"] = over;
    return j;
}

const char* flip_mode_name(FlipMode m) { return m == FlipMode::ldr ? "ldr" : m == FlipMode::hdr ? "hdr" : "auto"; }

nlohmann::ordered_json options_json(const Comparison& c) {
    const CompareOptions& o = c.options;
    nlohmann::ordered_json flip{{"mode", flip_mode_name(o.flip_mode)},
                        {"used", c.hdr ? "hdr" : "ldr"},
                        {"pixels_per_degree", o.flip.pixels_per_degree}};
    if (c.hdr) flip["exposures"] = {{"start", c.exposures.start}, {"stop", c.exposures.stop}, {"count", c.exposures.count}};
    return {{"flip", flip},
            {"ssim", {{"sigma", 1.5}, {"window", 11}, {"dynamic_range", c.ssim_dynamic_range}}},
            {"relative_epsilon", shortest(o.difference.relative_epsilon)},
            {"psnr_peak", o.psnr_peak},
            {"thresholds", o.stats.thresholds},
            {"nonfinite", o.nonfinite == NonFinite::error ? "error" : "exclude"},
            {"regions", {{"source", c.regions.source}, {"mask", o.mask},
                         {"coverage_epsilon", shortest(o.regions.coverage_epsilon)},
                         {"silhouette_radius", o.regions.silhouette_radius}}}};
}

const std::vector<std::string>& summary_quantities() {
    static const std::vector<std::string> q{"psnr", "rmse", "psnr.R", "psnr.G", "psnr.B", "psnr.Y",
                                            "rmse.R", "rmse.G", "rmse.B", "rmse.Y"};
    return q;
}

}  // namespace

nlohmann::ordered_json comparison_json(const Comparison& c, const std::string& base_dir) {
    nlohmann::ordered_json regions = nlohmann::ordered_json::object();
    for (const auto& rs : c.stats) {
        nlohmann::ordered_json maps = nlohmann::ordered_json::object(), quantities = nlohmann::ordered_json::object();
        for (std::size_t m = 0; m < rs.maps.size(); ++m) maps[c.maps.maps[m].name] = map_stats_json(rs.maps[m], c.options.stats);
        if (rs.pixels > 0)
            for (const auto& q : summary_quantities()) quantities[q] = number(c.quantity(rs.region, q));
        regions[rs.region] = {{"pixels", rs.pixels}, {"quantities", quantities}, {"maps", maps}};
    }
    return {{"tool", "glassbench compare"},
            {"schema_version", 1},
            {"reference", input_json(c.reference, base_dir)},
            {"test", input_json(c.test, base_dir)},
            {"options", options_json(c)},
            {"width", c.maps.width},
            {"height", c.maps.height},
            {"excluded_pixels", c.excluded_pixels},
            {"regions", regions}};
}

namespace {

std::string cell(double v) {
    if (std::isinf(v)) return "inf";
    return fmt::format("{:.4g}", v);
}

}  // namespace

nlohmann::ordered_json heat_legend_json(const HeatLegend& legend, int map_width, int map_height) {
    nlohmann::ordered_json ticks = nlohmann::ordered_json::array();
    for (const HeatTick& t : legend.ticks) ticks.push_back({{"position", t.position}, {"label", t.label}});
    return {{"map", {map_width, map_height}}, {"heading", legend.heading}, {"ticks", ticks}, {"notes", legend.notes},
            {"colours", legend.colours}};
}

nlohmann::ordered_json heatmap_legend_json(const HeatRange& range, const HeatmapOptions& options,
                                           const std::vector<unsigned char>& valid, int width, int height) {
    const bool excluded = std::find(valid.begin(), valid.end(), 0) != valid.end();
    return heat_legend_json(heat_legend(range, options, excluded), width, height);
}

std::string comparison_table(const Comparison& c, const std::string& metric) {
    const std::size_t mi = map_index(metric);
    std::string out = fmt::format("reference  {} ({}x{}, {})\ntest       {}\nflip       {}-FLIP at {:.2f} px/deg",
                                  c.reference.path, c.maps.width, c.maps.height, fmt::join(c.reference.channels, ","),
                                  c.test.path, c.hdr ? "HDR" : "LDR", c.options.flip.pixels_per_degree);
    if (c.hdr) out += fmt::format(", exposures {:.2f} to {:.2f} stops ({})", c.exposures.start, c.exposures.stop, c.exposures.count);
    out += fmt::format("\nregions    {}\n", c.regions.source);
    if (c.excluded_pixels) out += fmt::format("excluded   {} pixel(s) with NaN/Inf\n", c.excluded_pixels);
    out += fmt::format("\n{:<11}{:>8} {:>10} {:>10} {:>8} {:>8} {:>9} {:>9}   {}: {:>9} {:>9} {:>9} {:>9} {:>11}",
                       "region", "pixels", "mean|d|", "RMSE", "PSNR dB", "SSIM", "FLIP", "FLIP wmed", metric,
                       "median", "p95", "p99", "max", "at (x,y)");
    for (double t : c.options.stats.thresholds) out += fmt::format(" {:>8}", ">" + cell(t));
    out += "\n";
    for (const auto& rs : c.stats) {
        out += fmt::format("{:<11}{:>8}", rs.region, rs.pixels);
        if (rs.pixels == 0) {
            out += "  (no pixels)\n";
            continue;
        }
        const MapStats& s = rs.maps[mi];
        out += fmt::format(" {:>10} {:>10} {:>8} {:>8} {:>9} {:>9}   {:{}} {:>9} {:>9} {:>9} {:>9} {:>11}",
                           cell(c.quantity(rs.region, "abs.mean")), cell(c.quantity(rs.region, "rmse")),
                           cell(c.quantity(rs.region, "psnr")), cell(c.quantity(rs.region, "ssim.mean")),
                           cell(c.quantity(rs.region, "flip.mean")), cell(c.quantity(rs.region, "flip.weighted_median")),
                           "", metric.size() + 1, cell(s.median), cell(s.p95), cell(s.p99), cell(s.max),
                           fmt::format("({},{})", s.max_x, s.max_y));
        for (double f : s.fraction_over) out += fmt::format(" {:>7.3g}%", 100 * f);
        out += "\n";
    }
    return out;
}

namespace {

const std::vector<std::string>& csv_quantities() {
    static const std::vector<std::string> q{"abs.mean", "rmse", "psnr", "abs.max", "abs.p95", "abs.p99",
                                            "abs.Y.mean", "psnr.Y", "rel.mean", "rel.p95", "flip.mean",
                                            "flip.weighted_median", "flip.weighted_q1", "flip.weighted_q3",
                                            "flip.max", "ssim.mean", "ssim.min"};
    return q;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

// Full float precision for machine-read files.
std::string csv_number(double v) { return std::isinf(v) ? "inf" : fmt::format("{:.9g}", v); }

// The CSV columns, in order: reference, test, flip, region, pixels, then the quantities listed
// in docs/compare.md.
std::string csv_header() { return fmt::format("reference,test,flip,region,pixels,{}", fmt::join(csv_quantities(), ",")); }

// The existing text of the CSV file (empty if there is none), after checking its header.
std::string existing_csv(const std::string& path) {
    check_output_path(path);
    const std::string text = existing_output_text(path);
    if (!text.empty() && text.substr(0, text.find('\n')) != csv_header())
        throw InputError(path + ": existing CSV has different columns; not appending");
    return text;
}

}  // namespace

void check_csv_appendable(const std::string& path) { existing_csv(path); }

void append_csv(OutputBatch& batch, const std::string& path, const Comparison& c) {
    std::string text = existing_csv(path);
    if (text.empty()) text = csv_header() + "\n";
    if (text.back() != '\n') text += '\n';
    for (const auto& rs : c.stats) {
        text += fmt::format("{},{},{},{},{}", csv_field(c.reference.path), csv_field(c.test.path), c.hdr ? "hdr" : "ldr",
                            rs.region, rs.pixels);
        for (const auto& q : csv_quantities()) text += "," + (rs.pixels ? csv_number(c.quantity(rs.region, q)) : std::string());
        text += "\n";
    }
    batch.add_text(path, text);
}

}  // namespace glassbench
