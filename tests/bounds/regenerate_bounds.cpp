// bounds_regenerate [SUITE_DIR]: rewrites SUITE_DIR/expected/*.json (default: the source tree's
// tests/bounds) from fresh renders — on purpose, never from the test suite. For every case of
// cases.json it renders the scene's reference and the case's raster image with the real
// glassbench, measures the bounded quantities with `glassbench compare --json`, writes warn and
// fail limits around them, and prints an old -> new table with the verdict the old limits give.
// Run through scripts/regenerate-bounds.sh (`make bounds`); margins: docs/testing.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bounds_cases.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/core/json_file.h"
#include "run_binary.h"

namespace fs = std::filesystem;
using namespace glassbench;
using namespace glassbench::test;

namespace {

// What every case bounds: FLIP (perceptual) and mean |d| on the sphere's interior, mean |d| on the
// silhouette band (tessellation and coverage), mean |d| on the background (the background pass and
// the shared camera) and RMSE over the whole image. Means, not maxima: a mean over ~10^3 pixels
// moves by at most 1/count of a pixel's change when one pixel's arithmetic differs on another machine.
const std::vector<std::pair<std::string, std::string>> k_quantities = {
    {"object", "flip.mean"}, {"object", "abs.mean"}, {"silhouette", "abs.mean"},
    {"background", "abs.mean"}, {"image", "rmse"}};

// Margins (docs/testing.md, "Margins"). The renderers are deterministic, so on one machine the
// measured value v comes back bit for bit; the margins only absorb what another CPU, compiler or
// Mesa version may change in the last bits. Their proxy, measured per quantity: d = the largest
// |v' - v| over renders of the same case with the camera's eye moved by 1e-6 of its distance (two
// directions), which perturbs every ray by more than an ulp and so also flips the chaotic pixels
// (total internal reflection, bumpy interiors) a different machine may flip. Warn beyond
// max(0.5% v, 3 d), fail beyond max(1% v, 6 d), never closer than 1e-6 / 2e-6 (float resolution
// near 1). A lower limit that would be <= 0 is left out (these quantities cannot be negative).
constexpr double k_warn_relative = 0.005, k_fail_relative = 0.01;
constexpr double k_warn_spread = 3, k_fail_spread = 6;
constexpr double k_warn_floor = 1e-6, k_fail_floor = 2e-6;
constexpr double k_eye_shift = 1e-6;
const std::vector<std::array<double, 3>> k_eye_directions = {{1, 2, 1}, {-2, 1, -1}};

double measured(const nlohmann::json& comparison, const std::string& region, const std::string& quantity) {
    const nlohmann::json& r = comparison.at("regions").at(region);
    if (r.at("quantities").contains(quantity)) return r.at("quantities").at(quantity).get<double>();
    const std::size_t dot = quantity.rfind('.');
    return r.at("maps").at(quantity.substr(0, dot)).at(quantity.substr(dot + 1)).get<double>();
}

double rounded(double v) { return std::stod(fmt::format("{:.6g}", v)); }

nlohmann::ordered_json make_bound(const std::string& region, const std::string& quantity, double v, double spread) {
    nlohmann::ordered_json b{{"region", region}, {"quantity", quantity}};
    const double warn = std::max({k_warn_relative * v, k_warn_spread * spread, k_warn_floor});
    const double fail = std::max({k_fail_relative * v, k_fail_spread * spread, k_fail_floor});
    if (v - fail > 0) b["fail_below"] = rounded(v - fail);
    if (v - warn > 0) b["warn_below"] = rounded(v - warn);
    b["warn_above"] = rounded(v + warn);
    b["fail_above"] = rounded(v + fail);
    b["note"] = fmt::format("measured {:.9g}; moved by up to {:.3g} when the eye moved by {:g} of its distance", v, spread, k_eye_shift);
    return b;
}

struct OldBound {
    std::optional<double> value;  // from the note "measured V"
    nlohmann::json limits;
};

std::map<std::string, OldBound> old_bounds(const std::string& path) {
    std::map<std::string, OldBound> old;
    if (!fs::exists(path)) return old;
    const nlohmann::json doc = read_json_file(path);
    for (const auto& b : doc.at("bounds")) {
        OldBound o{std::nullopt, b};
        const std::string note = b.value("note", "");
        if (note.rfind("measured ", 0) == 0) o.value = std::stod(note.substr(9));
        old[b.at("region").get<std::string>() + " " + b.at("quantity").get<std::string>()] = o;
    }
    return old;
}

std::string verdict_under(const nlohmann::json& limits, double v) {
    auto crossed = [&](const char* key, bool above) {
        return limits.contains(key) && (above ? v > limits[key].get<double>() : v < limits[key].get<double>());
    };
    if (crossed("fail_above", true) || crossed("fail_below", false)) return "FAIL";
    if (crossed("warn_above", true) || crossed("warn_below", false)) return "WARN";
    return "PASS";
}

std::vector<double> measure(const std::string& ref, const std::string& test, const std::string& dir) {
    const std::string json = dir + "/compare.json";
    const RunResult r = run_glassbench({"compare", ref, test, "--json", json});
    if (r.exit_code != 0) throw std::runtime_error("glassbench compare: " + r.err);
    const nlohmann::json comparison = read_json_file(json);
    std::vector<double> values;
    for (const auto& [region, quantity] : k_quantities) values.push_back(measured(comparison, region, quantity));
    return values;
}

// The case's quantities measured on its scene as is (first) and on each eye-shifted variant.
std::vector<std::vector<double>> measure_case(const std::string& suite, const BoundsCase& c, const std::string& work) {
    const std::string scene = scene_file(suite, c), test = work + "/" + c.name + ".exr";
    std::vector<std::string> scenes{scene};
    nlohmann::json eye = read_json_file(scene).value("camera", nlohmann::json::object()).value("eye", nlohmann::json::array({0, 0, 4}));
    const double distance = std::hypot(eye[0].get<double>(), eye[1].get<double>(), eye[2].get<double>());
    for (std::size_t k = 0; k < k_eye_directions.size(); ++k) {
        nlohmann::json shifted = nlohmann::json::array();
        for (int i = 0; i < 3; ++i) shifted.push_back(eye[i].get<double>() + k_eye_shift * distance * k_eye_directions[k][i]);
        scenes.push_back(fmt::format("{}/{}-eye{}.json", work, c.scene, k));
        write_scene_variant(scene, {{"camera", {{"eye", shifted}}}}, scenes.back());
    }
    std::vector<std::vector<double>> values;
    for (const auto& s : scenes) {
        render_raster(s, c.raster, test);
        values.push_back(measure(cached_reference(s, work + "/references"), test, work));
    }
    return values;
}

// "+1.25%"; a change below 0.005% (the note's 9 digits round the old value) prints as "+0.00%".
std::string percent_change(double old_value, double v) {
    return fmt::format("{:+.2f}%", std::round(10000 * (v / old_value - 1)) / 100 + 0.0);
}

// One case's new bounds file; prints its table rows.
nlohmann::ordered_json regenerate(const std::string& suite, const BoundsCase& c, const std::string& work) {
    const auto values = measure_case(suite, c, work);
    const auto old = old_bounds(bounds_file(suite, c));
    nlohmann::ordered_json doc;
    doc["description"] = fmt::format(
        "{}: glassbench raster {} on scenes/{}.json against glassbench reference of that scene. "
        "Written by scripts/regenerate-bounds.sh; margins in docs/testing.md.",
        c.name, fmt::join(c.raster, " "), c.scene);
    doc["bounds"] = nlohmann::ordered_json::array();
    for (std::size_t q = 0; q < k_quantities.size(); ++q) {
        const auto& [region, quantity] = k_quantities[q];
        const double v = values[0][q];
        double spread = 0;
        for (std::size_t k = 1; k < values.size(); ++k) spread = std::max(spread, std::abs(values[k][q] - v));
        doc["bounds"].push_back(make_bound(region, quantity, v, spread));
        const auto o = old.find(region + " " + quantity);
        const bool known = o != old.end() && o->second.value;
        fmt::print("{:<32} {:<10} {:<10} {:>12} {:>12} {:>9} {:>9} {}\n", c.name, region, quantity,
                   known ? fmt::format("{:.6g}", *o->second.value) : "-", fmt::format("{:.6g}", v),
                   known && *o->second.value != 0 ? percent_change(*o->second.value, v) : "-",
                   v != 0 ? fmt::format("{:.3f}%", 100 * spread / v) : "-",
                   o != old.end() ? verdict_under(o->second.limits, v) : "new");
    }
    return doc;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string suite = argc > 1 ? argv[1] : bounds_suite_dir();
        const auto cases = load_bounds_cases(suite);
        const std::string work = make_temp_dir("bounds-regenerate");
        fmt::print("{:<32} {:<10} {:<10} {:>12} {:>12} {:>9} {:>9} {}\n", "case", "region", "quantity", "old", "new",
                   "change", "spread", "under old limits");
        // Every case is measured before any file is written: a failed render leaves the old bounds.
        std::vector<nlohmann::ordered_json> docs;
        for (const auto& c : cases) docs.push_back(regenerate(suite, c, work));
        std::vector<std::string> kept;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            write_text_file(bounds_file(suite, cases[i]), docs[i].dump(2) + "\n");
            kept.push_back(fs::path(bounds_file(suite, cases[i])).filename().string());
        }
        for (const auto& entry : fs::directory_iterator(suite + "/expected"))
            if (std::find(kept.begin(), kept.end(), entry.path().filename().string()) == kept.end()) {
                fmt::print("removed {} (no case in cases.json)\n", entry.path().string());
                fs::remove(entry.path());
            }
        fs::remove_all(work);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bounds_regenerate: error: %s\n", e.what());
        return 1;
    }
}
