#include "report_fixture.h"

#include "glassbench/compare/heatmap.h"
#include "glassbench/compare/report.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "glassbench/core/atomic_file.h"
#include "glassbench/experiments/charts.h"
#include "glassbench/core/image.h"

namespace glassbench::test {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kSize = 48;

// A sky gradient with a bright disc: enough structure that a blank canvas or screenshot shows.
Image reference_image(double ior) {
    Image im(kSize, kSize, {"R", "G", "B", "coverage"});
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double dx = (x + 0.5) / kSize - 0.5, dy = (y + 0.5) / kSize - 0.5;
            const bool inside = dx * dx + dy * dy < 0.1;
            const double t = static_cast<double>(y) / kSize;
            im.at(x, y, 0) = static_cast<float>(inside ? 2.0 * ior * (0.5 + dx) : 0.2 + 0.6 * t);
            im.at(x, y, 1) = static_cast<float>(inside ? 1.5 * (0.5 - dy) : 0.3 + 0.5 * t);
            im.at(x, y, 2) = static_cast<float>(inside ? 0.5 : 0.9 - 0.4 * t);
            im.at(x, y, 3) = inside ? 1.0f : 0.0f;
        }
    return im;
}

// The "approximation": the reference with a method-dependent error on the sphere.
Image approx_image(const Image& ref, int method) {
    Image im = ref;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (im.at(x, y, 3) > 0.5f)
                for (int c = 0; c < 3; ++c) im.at(x, y, c) *= 1.0f + 0.1f * (method + 1) * std::sin(0.3f * (x + c));
    return im;
}

// Mean absolute error over the sphere's pixels and a heatmap image of it (red = large).
double heatmap(const Image& ref, const Image& approx, Image& out) {
    out = Image(kSize, kSize, {"R", "G", "B"});
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            double e = 0.0;
            for (int c = 0; c < 3; ++c) e += std::abs(approx.at(x, y, c) - ref.at(x, y, c)) / 3.0;
            if (ref.at(x, y, 3) > 0.5f) sum += e, ++n;
            out.at(x, y, 0) = static_cast<float>(std::min(1.0, 4.0 * e));
            out.at(x, y, 1) = 0.1f;
            out.at(x, y, 2) = static_cast<float>(1.0 - std::min(1.0, 4.0 * e));
        }
    return sum / n;
}

json point_row(ReportFixture& f, int index, int method, double ior) {
    const std::string key = fmt::format("ior{:.2f}", ior);
    const std::string point = fmt::format("points/{:05d}", index);
    fs::create_directories(f.dir + "/" + point);
    const Image ref = reference_image(ior);
    const std::string ref_path = "ref/" + key + ".exr";
    if (!fs::exists(f.dir + "/" + ref_path)) {
        write_exr(f.dir + "/" + ref_path, ref);
        f.images.push_back(ref_path), ++f.hdr_images;
    }
    const Image approx = approx_image(ref, method);
    Image heat;
    const double mae = heatmap(ref, approx, heat);
    // The heatmap as the sweep writes it: the map beside its legend, and the legend as data.
    std::vector<float> error(static_cast<std::size_t>(kSize) * kSize);
    for (std::size_t i = 0; i < error.size(); ++i) error[i] = heat.pixels[3 * i];
    HeatmapOptions ho;
    label_heatmap(ho, "abs", true);
    const HeatRange range = heatmap_range(error, {}, "abs", ho);
    heat = render_heatmap(error, kSize, kSize, {}, range, ho);
    const json legend = json::parse(heat_legend_json(heat_legend(range, ho, false), kSize, kSize).dump());
    json images = {{"reference", ref_path}, {"approx", point + "/approx.exr"}, {"heatmap", point + "/heatmap.png"},
                   {"sheet", point + "/sheet.png"}};
    write_exr(f.dir + "/" + point + "/approx.exr", approx);
    write_png(f.dir + "/" + point + "/heatmap.png", heat);
    write_png(f.dir + "/" + point + "/sheet.png", approx);
    for (const char* k : {"approx", "heatmap", "sheet"}) f.images.push_back(images[k]);
    ++f.hdr_images;
    json stats = {{"all", {{"abs", {{"mean", mae / 3}, {"max", 4 * mae}}}, {"ssim", {{"mean", 1 - mae}}}}},
                  {"object", {{"abs", {{"mean", mae}, {"p95", 2 * mae}}}, {"flip", {{"mean", 0.5 * mae}}}}}};
    return {{"index", index}, {"params", {{"raster.method", f.methods[method]}, {"material.ior", ior}}},
            {"method", f.methods[method]},
            {"timings", {{"raster_ms", 2.0 + method}, {"raster_first_frame_ms", 150.0}, {"reference_ms", 900.0}}},
            {"counts", {{"nan", 0}, {"inf", 0}, {"undefined", method}}},
            {"stats", stats}, {"images", images}, {"heatmap_legend", legend}};
}

void write_charts(const std::string& dir, const json& rows) {
    fs::create_directories(dir + "/charts");
    std::vector<ChartSeries> series(2);
    for (const auto& row : rows) {
        const int m = row["method"] == "fresnel" ? 1 : 0;
        series[m].title = row["method"];
        series[m].points.push_back({row["timings"]["raster_ms"], row["stats"]["object"]["abs"]["mean"]});
    }
    write_chart(speed_accuracy_chart(series, "mean absolute error (object)"), dir + "/charts/01_speed_accuracy");
    write_bar_chart(error_budget_chart({{"seed Fresnel", 55.0}, {"second refraction", 30.0}, {"internal bounces", 15.0}}),
                    dir + "/charts/02_error_budget");
}

}  // namespace

ReportFixture write_report_fixture(const std::string& dir) {
    ReportFixture f;
    f.dir = dir;
    f.size = kSize;
    f.methods = {"reflect", "fresnel"};
    fs::create_directories(dir + "/ref");
    json rows = json::array();
    int index = 0;
    for (int m = 0; m < 2; ++m)
        for (double ior : {1.33, 1.52}) rows.push_back(point_row(f, index++, m, ior));
    f.rows = index;
    const json spec = {{"axes", {{{"path", "raster.method"}, {"values", f.methods}},
                                 {{"path", "material.ior"}, {"values", {1.33, 1.52}}}}}};
    write_text_file(dir + "/results.json", json({{"spec", spec}, {"rows", rows}}).dump(2));
    write_charts(dir, rows);
    write_text_file(dir + "/budget.json", json({{"total", 0.042},
                                                {"steps", {{{"step", "seed Fresnel"}, {"share_percent", 55.0}},
                                                           {{"step", "second refraction"}, {"share_percent", 30.0}}}}})
                                              .dump(2));
    write_text_file(dir + "/fit.json", json({{"rows", {{{"ior", 1.33}, {"bias", 0.02}, {"scale", 0.98}, {"power", 4.7}},
                                                       {{"ior", 1.52}, {"bias", 0.04}, {"scale", 0.96}, {"power", 5.1}}}}})
                                           .dump(2));
    return f;
}

namespace {

// The last two rungs of a dispersive glass's ladder as run_budget writes them: per-channel paths
// against the three-wavelength truth, then the same approximation against a spectral truth of
// `wavelengths`, each with its truth and its images (EXR, under DIR/budget/).
json spectral_steps(const std::string& dir, int wavelengths) {
    fs::create_directories(dir + "/budget/ref");
    fs::create_directories(dir + "/budget/points/00007");
    const Image rgb = reference_image(1.52), approx = approx_image(rgb, 1);
    // The spectral truth: the three-wavelength one with its channels' fringes smoothed (a blur
    // across the channels stands for what the spectrum does; the report does not look).
    Image spectral = rgb;
    for (std::size_t p = 0; p < spectral.pixels.size(); p += 4) {
        const float mean = (rgb.pixels[p] + rgb.pixels[p + 1] + rgb.pixels[p + 2]) / 3;
        for (int c = 0; c < 3; ++c) spectral.pixels[p + c] = 0.5f * (rgb.pixels[p + c] + mean);
    }
    write_exr(dir + "/budget/ref/rgb.exr", rgb);
    write_exr(dir + "/budget/ref/spectral.exr", spectral);
    write_exr(dir + "/budget/points/00007/approx.exr", approx);
    const json images_rgb = {{"reference", "budget/ref/rgb.exr"}, {"approx", "budget/points/00007/approx.exr"}};
    const json images_spectral = {{"reference", "budget/ref/spectral.exr"}, {"approx", "budget/points/00007/approx.exr"}};
    return {{{"step", "per-channel paths"}, {"method", "sphere-exact"}, {"error", 0.012}, {"removed", 0.018},
             {"share_percent", 36.0}, {"truth", {{"spp", 16}, {"spectral", 0}}}, {"images", images_rgb}},
            {{"step", fmt::format("three wavelengths -> spectrum ({} wavelengths)", wavelengths)}, {"method", "sphere-exact"},
             {"error", 0.02}, {"removed", -0.008}, {"share_percent", -16.0}, {"truth", {{"spp", 16}, {"spectral", wavelengths}}},
             {"images", images_spectral}}};
}

}  // namespace

std::string write_budget_fixture(const std::string& dir, int spectral) {
    fs::create_directories(dir + "/charts");
    fs::create_directories(dir + "/orders");
    // Errors E0 (floor) = 0.01, E1 (seed) = 0.05, E2 = 0.03: shares 20 %, 40 % and a residual of 40 %.
    json steps = {{{"step", "environment resampling (face_size 32)"}, {"method", "reference"}, {"error", 0.01},
                   {"removed", nullptr}, {"share_percent", 20.0}},
                  {{"step", "seed fresnel (mesh)"}, {"method", "fresnel"}, {"error", 0.05}, {"removed", nullptr},
                   {"share_percent", nullptr}},
                  {{"step", "exact Fresnel"}, {"method", "fresnel-exact"}, {"error", 0.03}, {"removed", 0.02},
                   {"share_percent", 40.0}}};
    if (spectral > 0)
        for (const auto& step : spectral_steps(dir, spectral)) steps.push_back(step);
    const json fixes = {{{"step", "estimated second refraction (two-sided)"}, {"method", "two-sided"},
                         {"based_on", "exact Fresnel"}, {"error", 0.025}, {"removed", 0.005}, {"share_percent", 10.0}}};
    json orders = json::object();
    int k = 0;
    for (const char* name : {"R", "TT", "TRT", "3plus", "total"}) {
        const Image image = reference_image(1.2 + 0.1 * k++).select({"R", "G", "B"});
        orders[name] = std::string("orders/") + name + ".png";
        write_png(dir + "/" + orders[name].get<std::string>(), image);
    }
    const json budget = {{"scene", "assets/scenes/default.json"}, {"metric", "object region mean |error|"}, {"truth_spp", 16},
                         {"total_error", 0.05},
                         {"residual", {{"error", 0.02}, {"share_percent", 40.0}, {"cause", "beyond the cube map (best rung)"}}},
                         {"steps", steps}, {"fixes", fixes}, {"orders", orders}};
    write_bar_chart(error_budget_chart({{"environment resampling", 20.0}, {"exact Fresnel", 40.0}, {"residual", 40.0}}),
                    dir + "/charts/05_error_budget");
    write_bar_chart(error_budget_fixes_chart({{"estimated second refraction vs exact Fresnel", 10.0}}),
                    dir + "/charts/05_error_budget_fixes");
    write_text_file(dir + "/budget.json", budget.dump(2));
    return budget.dump(2);
}

}  // namespace glassbench::test
