// bounds_regenerate [SUITE_DIR]: rewrites SUITE_DIR/expected/*.json (default: the source tree's
// tests/bounds) from fresh renders — on purpose, never from the test suite. For every case of
// cases.json it renders the scene's reference and the case's raster image with the real
// glassbench, measures the bounded quantities with `glassbench compare --json`, writes warn and
// fail limits around them, and prints an old -> new table with the verdict the old limits give.
// Run through scripts/regenerate-bounds.sh (`make bounds`); margins: docs/testing.md.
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
#include "glassbench/atomic_file.h"
#include "glassbench/json_file.h"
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

// Margins around the measured value v (docs/testing.md, "Margins"): warn outside v·(1 ± 2%), fail
// outside v·(1 ± 5%); the margin is never below 1e-6 (float resolution of radiances near 1), and
// a lower limit that would be <= 0 is left out (these quantities cannot be negative).
constexpr double k_warn = 0.02, k_fail = 0.05, k_floor = 1e-6;

double measured(const nlohmann::json& comparison, const std::string& region, const std::string& quantity) {
    const nlohmann::json& r = comparison.at("regions").at(region);
    if (r.at("quantities").contains(quantity)) return r.at("quantities").at(quantity).get<double>();
    const std::size_t dot = quantity.rfind('.');
    return r.at("maps").at(quantity.substr(0, dot)).at(quantity.substr(dot + 1)).get<double>();
}

double rounded(double v) { return std::stod(fmt::format("{:.6g}", v)); }

nlohmann::ordered_json make_bound(const std::string& region, const std::string& quantity, double v) {
    nlohmann::ordered_json b{{"region", region}, {"quantity", quantity}};
    const double warn = std::max(k_warn * v, k_floor), fail = std::max(k_fail * v, k_floor);
    if (v - fail > 0) b["fail_below"] = rounded(v - fail);
    if (v - warn > 0) b["warn_below"] = rounded(v - warn);
    b["warn_above"] = rounded(v + warn);
    b["fail_above"] = rounded(v + fail);
    b["note"] = fmt::format("measured {:.9g}", v);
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

nlohmann::json compare_json(const std::string& ref, const std::string& test, const std::string& dir) {
    const std::string json = dir + "/compare.json";
    const RunResult r = run_glassbench({"compare", ref, test, "--json", json});
    if (r.exit_code != 0) throw std::runtime_error("glassbench compare: " + r.err);
    return read_json_file(json);
}

// Writes one case's bounds file and prints its table rows.
void regenerate(const std::string& suite, const BoundsCase& c, const std::string& work) {
    const std::string ref = cached_reference(scene_file(suite, c), work + "/references");
    const std::string test = work + "/" + c.name + ".exr";
    render_raster(scene_file(suite, c), c.raster, test);
    const nlohmann::json comparison = compare_json(ref, test, work);
    const std::string path = bounds_file(suite, c);
    const auto old = old_bounds(path);
    nlohmann::ordered_json doc;
    doc["description"] = fmt::format(
        "{}: glassbench raster {} on scenes/{}.json against glassbench reference of that scene. "
        "Written by scripts/regenerate-bounds.sh; warn/fail at ±{}%/±{}% of the measured value (docs/testing.md).",
        c.name, fmt::join(c.raster, " "), c.scene, k_warn * 100, k_fail * 100);
    doc["bounds"] = nlohmann::ordered_json::array();
    for (const auto& [region, quantity] : k_quantities) {
        const double v = measured(comparison, region, quantity);
        doc["bounds"].push_back(make_bound(region, quantity, v));
        const auto o = old.find(region + " " + quantity);
        const bool known = o != old.end() && o->second.value;
        fmt::print("{:<32} {:<10} {:<10} {:>12} {:>12} {:>9} {}\n", c.name, region, quantity,
                   known ? fmt::format("{:.6g}", *o->second.value) : "-", fmt::format("{:.6g}", v),
                   known && *o->second.value != 0 ? fmt::format("{:+.2f}%", 100 * (v / *o->second.value - 1)) : "-",
                   o != old.end() ? verdict_under(o->second.limits, v) : "new");
    }
    write_text_file(path, doc.dump(2) + "\n");
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string suite = argc > 1 ? argv[1] : bounds_suite_dir();
        const auto cases = load_bounds_cases(suite);
        const std::string work = make_temp_dir("bounds-regenerate");
        fmt::print("{:<32} {:<10} {:<10} {:>12} {:>12} {:>9} {}\n", "case", "region", "quantity", "old", "new",
                   "change", "under old limits");
        std::vector<std::string> kept;
        for (const auto& c : cases) {
            regenerate(suite, c, work);
            kept.push_back(fs::path(bounds_file(suite, c)).filename().string());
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
