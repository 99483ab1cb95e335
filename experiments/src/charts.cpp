#include "glassbench/experiments/charts.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/json_file.h"

extern char** environ;

namespace glassbench {

namespace {

namespace fs = std::filesystem;

// A gnuplot single-quoted string: no escapes are interpreted except '' for a quote.
std::string gp_quote(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'') out += "''";
        else out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return out + "'";
}

std::string number(double v) { return fmt::format("{:.10g}", v); }

bool plottable(const ChartPoint& p, const ChartOptions& o) {
    return std::isfinite(p.x) && std::isfinite(p.y) && (!o.log_x || p.x > 0) && (!o.log_y || p.y > 0);
}

// One data block of the .dat file and how the script draws it.
struct Block {
    std::string title;
    std::vector<ChartPoint> points;
    std::string style;  // gnuplot "with ..." clause
};

std::vector<ChartPoint> slope_points(const ReferenceSlope& s, double x_lo, double x_hi, bool log_x) {
    // Sampled rather than drawn as a gnuplot function so the .dat holds everything plotted and
    // the line's extent follows the data instead of widening the autoscaled y range.
    std::vector<ChartPoint> out;
    const int n = 32;
    for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / (n - 1);
        const double x = log_x ? x_lo * std::pow(x_hi / x_lo, t) : x_lo + (x_hi - x_lo) * t;
        out.push_back({x, s.y_at_x0 * std::pow(x / s.x0, s.slope)});
    }
    return out;
}

void validate(const Chart& chart, const std::string& stem) {
    const ChartOptions& o = chart.options;
    const std::string where = "chart " + stem;
    if (chart.series.empty()) throw InputError(where + ": has no series");
    if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        throw InputError(fmt::format("{}: size {}x{} must be in [16, 8192]", where, o.width, o.height));
    for (const auto& r : o.shaded) {
        if (!(r.x_min < r.x_max)) throw InputError(fmt::format("{}: shaded range '{}': x_min must be < x_max", where, r.label));
        if (o.log_x && r.x_min <= 0) throw InputError(fmt::format("{}: shaded range '{}': x_min must be > 0 on a log x axis", where, r.label));
    }
    if (o.reference_slope && o.log_x && o.reference_slope->x0 <= 0)
        throw InputError(where + ": reference slope: x0 must be > 0 on a log x axis");
}

std::vector<Block> chart_blocks(const Chart& chart, const std::string& stem) {
    const ChartOptions& o = chart.options;
    std::vector<Block> blocks;
    std::vector<ChartPoint> all;
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        const ChartSeries& s = chart.series[k];
        // Colour and marker both change from series to series, so neighbours differ in two ways.
        static constexpr int markers[] = {7, 5, 9, 11, 13, 15, 4, 6, 8, 10, 12, 14};
        Block b{s.title, {}, fmt::format("{} lt {} pt {} ps 0.9 lw 1.5", s.lines ? "linespoints" : "points", k + 1,
                                         markers[k % std::size(markers)])};
        std::copy_if(s.points.begin(), s.points.end(), std::back_inserter(b.points),
                     [&](const ChartPoint& p) { return plottable(p, o); });
        all.insert(all.end(), b.points.begin(), b.points.end());
        if (!b.points.empty()) blocks.push_back(std::move(b));
    }
    if (all.empty()) throw InputError("chart " + stem + ": no series has a plottable point");
    if (o.pareto_front) {
        Block b{"Pareto front", {}, "lines lc rgb 'black' lw 2 dt 2"};
        for (std::size_t i : pareto_front(all)) b.points.push_back(all[i]);
        blocks.push_back(std::move(b));
    }
    if (o.reference_slope) {
        const auto [lo, hi] = std::minmax_element(all.begin(), all.end(),
                                                  [](const ChartPoint& a, const ChartPoint& b) { return a.x < b.x; });
        Block b{o.reference_slope->label, slope_points(*o.reference_slope, lo->x, hi->x, o.log_x),
                "lines lc rgb '#555555' lw 1.5 dt 3"};
        b.points.erase(std::remove_if(b.points.begin(), b.points.end(), [&](const ChartPoint& p) { return !plottable(p, o); }),
                       b.points.end());
        if (!b.points.empty()) blocks.push_back(std::move(b));
    }
    return blocks;
}

std::string data_text(const std::vector<Block>& blocks) {
    std::string out;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        out += fmt::format("# index {}: {}\n", k, blocks[k].title);
        for (const auto& p : blocks[k].points) out += number(p.x) + " " + number(p.y) + "\n";
        out += "\n\n";  // two blank lines end a gnuplot index block
    }
    return out;
}

// The script's prologue: the file names default to the files beside it, so `gnuplot NAME.gp`
// re-plots in place; glassbench sets them to temporary paths with -e.
std::string script_header(const std::string& stem, const std::string& title) {
    const std::string base = fs::path(stem).filename().string();
    return fmt::format(
        "# Generated by glassbench. Re-plot with `gnuplot {0}.gp` in this directory.\n"
        "if (!exists(\"data_file\")) data_file = {1}\n"
        "if (!exists(\"svg_file\")) svg_file = {2}\n"
        "if (!exists(\"png_file\")) png_file = {3}\n"
        "set title {4}\n"
        "set grid\n"
        // Below the plot, in columns: a legend of long series names takes height, never the plot's width.
        "set key outside below center horizontal Left reverse maxcols 2 samplen 2 spacing 1.1\n",
        base, gp_quote(base + ".dat"), gp_quote(base + ".svg"), gp_quote(base + ".png"), gp_quote(title));
}

// Draws the plot once to the SVG and again to the PNG; both terminals without enhanced text so
// names such as "raster_ms" are shown as written.
std::string script_outputs(int width, int height, const std::string& plot) {
    return fmt::format(
        "set terminal svg size {0},{1} dynamic noenhanced font 'DejaVu Sans,12' background rgb 'white'\n"
        "set output svg_file\n{2}\n"
        "set terminal pngcairo size {0},{1} noenhanced font 'DejaVu Sans,10' background rgb 'white'\n"
        "set output png_file\nreplot\nunset output\n",
        width, height, plot);
}

std::string chart_script(const Chart& chart, const std::vector<Block>& blocks, const std::string& stem) {
    const ChartOptions& o = chart.options;
    std::string s = script_header(stem, o.title);
    s += "set xlabel " + gp_quote(o.x_label) + "\nset ylabel " + gp_quote(o.y_label) + "\n";
    if (o.log_x) s += "set logscale x 10\n";
    if (o.log_y) s += "set logscale y 10\n";
    // The data's x extent: a label of a range at either end is anchored inside the plot.
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
    for (const Block& b : blocks)
        for (const ChartPoint& p : b.points) x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
    for (std::size_t k = 0; k < o.shaded.size(); ++k) {
        const ShadedRange& r = o.shaded[k];
        const double mid = o.log_x ? std::sqrt(r.x_min * r.x_max) : 0.5 * (r.x_min + r.x_max);
        s += fmt::format("set object {} rect from {}, graph 0 to {}, graph 1 behind fillcolor rgb '#e8a0a0' "
                         "fillstyle transparent solid 0.35 noborder\n", k + 1, number(r.x_min), number(r.x_max));
        // Neighbouring ranges' labels on staggered rows, so they cannot overlap however close the ranges
        // are; centred on the range, but one that starts at the data's first x runs rightwards from its
        // start and one that ends at the last x leftwards from its end, so neither runs off the canvas.
        const bool at_start = r.x_min <= x_lo, at_end = !at_start && r.x_max >= x_hi;
        s += fmt::format("set label {} {} at {}, graph {} {} front\n", k + 1, gp_quote(r.label),
                         number(at_start ? r.x_min : at_end ? r.x_max : mid), number(0.96 - 0.06 * static_cast<double>(k % 4)),
                         at_start ? "left" : at_end ? "right" : "center");
    }
    std::string plot = "plot ";
    for (std::size_t k = 0; k < blocks.size(); ++k)
        plot += fmt::format("{}data_file index {} using 1:2 with {} title {}", k ? ", \\\n     " : "", k,
                            blocks[k].style, gp_quote(blocks[k].title));
    // The legend's rows below the plot: the canvas grows by them instead. gnuplot puts two series on
    // a row only if the longest title fits half the width (about 7.5 px a character at the SVG's
    // 12 pt, plus the sample), so the rows are counted as it will lay them out, never fewer.
    std::size_t longest = 0;
    for (const Block& b : blocks) longest = std::max(longest, b.title.size());
    const double title_width = 7.5 * static_cast<double>(longest) + 60.0;
    const int columns = title_width * 2.0 <= o.width ? 2 : 1;
    const int key_rows = static_cast<int>((blocks.size() + columns - 1) / columns);
    // A title longer than the canvas widens it rather than being cut at its edge.
    const int width = std::max(o.width, static_cast<int>(std::ceil(title_width)));
    return s + script_outputs(width, o.height + kKeyRowHeight * key_rows, plot);
}

// gnuplot's last non-empty stderr line carries "line N: <problem>".
std::string last_line(const std::string& text) {
    std::istringstream in(text);
    std::string line, last;
    while (std::getline(in, line))
        if (line.find_first_not_of(" \t") != std::string::npos) last = line.substr(line.find_first_not_of(" \t"));
    return last;
}

void run_gnuplot(const ChartBackend& backend, const std::string& script, const std::string& vars) {
    const TemporaryFile log_file(script);
    const std::string& log = log_file.path();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> args{backend.gnuplot, "-e", vars, script};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, backend.gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        throw BackendError(fmt::format("gnuplot: cannot run '{}': {} (install gnuplot-nox)", backend.gnuplot, std::strerror(rc)));
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::ifstream in(log);
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw BackendError(fmt::format("gnuplot failed on {} (status {}): {}", script,
                                       WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), last_line(err)));
}

// Writes the four files: each to a temporary path, gnuplot run on the temporaries, then renamed.
ChartFiles write_files(const std::string& stem, const std::string& data, const std::string& script,
                       const ChartBackend& backend) {
    const ChartFiles files{stem + ".svg", stem + ".png", stem + ".dat", stem + ".gp"};
    OutputBatch batch;
    const std::string tmp_data = batch.add_text(files.data, data);
    const std::string tmp_script = batch.add_text(files.script, script);
    const std::string tmp_svg = batch.add(files.svg);
    const std::string tmp_png = batch.add(files.png);
    run_gnuplot(backend, tmp_script,
                fmt::format("data_file={}; svg_file={}; png_file={}", gp_quote(tmp_data), gp_quote(tmp_svg),
                            gp_quote(tmp_png)));
    for (const auto& out : {tmp_svg, tmp_png}) {
        std::error_code ec;
        if (fs::file_size(out, ec) == 0 || ec) throw BackendError("gnuplot wrote no output for " + files.script);
    }
    batch.commit();
    return files;
}

// Bar labels live in the data file as double-quoted strings, which cannot escape a double quote.
std::string bar_label(const std::string& label) {
    std::string out = label;
    std::replace(out.begin(), out.end(), '"', '\'');
    std::replace(out.begin(), out.end(), '\n', ' ');
    return "\"" + out + "\"";
}

}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<ChartPoint>& points) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (std::isfinite(points[i].x) && std::isfinite(points[i].y)) order.push_back(i);
    // Sorted by x, then y, then index: a point is on the front iff its y is strictly below every y
    // seen before it (those have x <= its x), which also drops later copies of identical points.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (points[a].x != points[b].x) return points[a].x < points[b].x;
        return points[a].y < points[b].y;
    });
    std::vector<std::size_t> front;
    for (std::size_t i : order)
        if (front.empty() || points[i].y < points[front.back()].y) front.push_back(i);
    return front;
}

ChartFiles write_chart(const Chart& chart, const std::string& stem, const ChartBackend& backend) {
    validate(chart, stem);
    const std::vector<Block> blocks = chart_blocks(chart, stem);
    return write_files(stem, data_text(blocks), chart_script(chart, blocks, stem), backend);
}

ChartFiles write_bar_chart(const BarChart& chart, const std::string& stem, const ChartBackend& backend) {
    if (chart.bars.empty()) throw InputError("chart " + stem + ": has no bars");
    std::string data = "# label value\n";
    for (const Bar& b : chart.bars) {
        if (!std::isfinite(b.value)) throw InputError(fmt::format("chart {}: bar '{}': value is not finite", stem, b.label));
        data += bar_label(b.label) + " " + number(b.value) + "\n";
    }
    std::string script = script_header(stem, chart.title);
    script += "set ylabel " + gp_quote(chart.y_label) + "\n"
              "set style data histograms\nset style histogram clustered gap 0.5\nset boxwidth 0.7 relative\nset style fill solid 0.85 border -1\n"
              "set xtics rotate by -25 nomirror\nset xzeroaxis\nunset key\n"
              "set offsets 0, 0, graph 0.1, 0\n";  // headroom for the value labels
    // Shares are compared against zero: an axis starting at the smallest bar would hide it.
    if (std::all_of(chart.bars.begin(), chart.bars.end(), [](const Bar& b) { return b.value >= 0; }))
        script += "set yrange [0:*]\n";
    const std::string plot =
        "plot data_file using 2:xtic(1) lc rgb '#4c72b0', \\\n"
        "     '' using 0:2:(sprintf('%.3g', $2)) with labels offset 0,0.8 notitle";
    return write_files(stem, data, script + script_outputs(chart.width, chart.height, plot), backend);
}

std::vector<ChartSeries> series_from_rows(const nlohmann::json& rows, const std::string& x, const std::string& y,
                                          const std::string& group) {
    using Pointer = nlohmann::json::json_pointer;
    const auto pointer = [](const std::string& text) {
        try {
            return Pointer(text);
        } catch (const nlohmann::json::exception&) {
            throw InputError("'" + text + "': not a JSON pointer (write /timings/raster_ms)");
        }
    };
    const Pointer px = pointer(x), py = pointer(y), pg = pointer(group);
    std::vector<ChartSeries> series;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& row = rows[k];
        if (!row.contains(px) || !row.contains(py)) continue;
        const auto number_at = [&](const Pointer& p, const std::string& name) {
            if (!row[p].is_number()) throw InputError(fmt::format("rows[{}]{}: must be a number, got {}", k, name, describe_json(row[p])));
            return row[p].get<double>();
        };
        const std::string name = row.contains(pg) && row[pg].is_string() ? row[pg].get<std::string>() : "";
        auto it = std::find_if(series.begin(), series.end(), [&](const ChartSeries& s) { return s.title == name; });
        if (it == series.end()) it = series.insert(series.end(), ChartSeries{name, {}, true});
        it->points.push_back({number_at(px, x), number_at(py, y)});
    }
    for (auto& s : series)
        std::stable_sort(s.points.begin(), s.points.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.x < b.x; });
    return series;
}

std::vector<ShadedRange> failure_ranges(std::vector<std::pair<double, bool>> samples, const std::string& label, bool log_x) {
    std::stable_sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto between = [&](double a, double b) { return log_x ? std::sqrt(a * b) : 0.5 * (a + b); };
    std::vector<ShadedRange> ranges;
    for (std::size_t i = 0; i < samples.size();) {
        if (!samples[i].second) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < samples.size() && samples[j + 1].second) ++j;
        const double lo = i > 0 ? between(samples[i - 1].first, samples[i].first) : samples[i].first;
        const double hi = j + 1 < samples.size() ? between(samples[j].first, samples[j + 1].first) : samples[j].first;
        if (lo < hi) ranges.push_back({lo, hi, label});
        i = j + 1;
    }
    return ranges;
}

namespace {

Chart preset(const char* title, const char* x_label, const std::string& error_label, bool log_x,
             std::vector<ChartSeries> series) {
    Chart c;
    c.options.title = title;
    c.options.x_label = x_label;
    c.options.y_label = error_label;
    c.options.log_x = log_x;
    c.options.log_y = true;  // errors span orders of magnitude across methods and parameters
    c.series = std::move(series);
    return c;
}

}  // namespace

std::string timing_device_label(const std::string& opengl_version) {
    if (opengl_version.empty()) return "device not recorded";
    // GL_RENDERER follows the first ", " outside parentheses (GL_VERSION has none there).
    std::string renderer = opengl_version;
    int depth = 0;
    for (std::size_t i = 0; i + 1 < opengl_version.size(); ++i) {
        depth += opengl_version[i] == '(' ? 1 : opengl_version[i] == ')' ? -1 : 0;
        if (depth == 0 && opengl_version.compare(i, 2, ", ") == 0) {
            renderer = opengl_version.substr(i + 2);
            break;
        }
    }
    bool cpu = false;
    for (const char* software : {"llvmpipe", "softpipe", "swrast"}) cpu = cpu || renderer.find(software) != std::string::npos;
    return "raster on " + renderer + (cpu ? ", on the CPU" : "");
}

Chart speed_accuracy_chart(std::vector<ChartSeries> methods, const std::string& error_label, const std::string& device) {
    Chart c = preset("Speed vs accuracy", "", error_label, true, std::move(methods));
    c.options.x_label = "time per frame (ms); " + device;
    c.options.pareto_front = true;
    return c;
}

Chart error_vs_ior_chart(std::vector<ChartSeries> methods, std::vector<ShadedRange> failures,
                         const std::string& error_label) {
    Chart c = preset("Error vs IOR", "relative index of refraction (ior / ior_outside)", error_label, false,
                     std::move(methods));
    c.options.shaded = std::move(failures);
    return c;
}

Chart convergence_chart(std::vector<ChartSeries> series, const ReferenceSlope& expected,
                        const std::string& error_label) {
    Chart c = preset("Reference convergence", "samples per pixel", error_label, true, std::move(series));
    c.options.reference_slope = expected;
    return c;
}

Chart tessellation_chart(std::vector<ChartSeries> series, const std::string& error_label) {
    return preset("Error vs tessellation", "triangles", error_label, true, std::move(series));
}

Chart error_vs_distance_chart(std::vector<ChartSeries> series, const std::string& error_label) {
    return preset("Error vs environment distance", "environment distance (scene units)", error_label, true, std::move(series));
}

Chart error_vs_gap_chart(std::vector<ChartSeries> series, const std::string& error_label) {
    return preset("Error vs neighbour gap", "gap to the chrome neighbour (sphere radii)", error_label, true, std::move(series));
}

Chart error_vs_abbe_chart(std::vector<ChartSeries> series, const std::string& error_label) {
    return preset("Error vs Abbe number", "Abbe number V_d of material.glass", error_label, false, std::move(series));
}

Chart spectral_convergence_chart(std::vector<ChartSeries> series, const std::string& error_label) {
    return preset("Spectral reference convergence", "wavelengths per sample N (reference.spectral)", error_label, true,
                  std::move(series));
}

Chart time_to_accuracy_chart(std::vector<ChartSeries> series, const std::string& error_label) {
    return preset("Reference time to accuracy", "render time (s)", error_label, true, std::move(series));
}

namespace {

BarChart share_bars(const char* title, std::vector<Bar> bars) {
    BarChart c;
    c.title = title;
    c.y_label = "share of the seed program's error (%)";
    c.bars = std::move(bars);
    return c;
}

}  // namespace

BarChart error_budget_chart(std::vector<Bar> steps) { return share_bars("Error budget", std::move(steps)); }

BarChart error_budget_fixes_chart(std::vector<Bar> fixes) {
    return share_bars("Fixes beside the ladder: what each removes beyond the rung it builds on", std::move(fixes));
}

}  // namespace glassbench
