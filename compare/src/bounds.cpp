#include "glassbench/compare/bounds.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "glassbench/core/json_file.h"
#include "glassbench/core/markup.h"

namespace fs = std::filesystem;

namespace glassbench {

namespace {

std::optional<double> limit(const JsonReader& r, const std::string& key) {
    if (!r.has(key)) return std::nullopt;
    return r.number(key, 0);
}

void check_consistent(const JsonReader& r, const Bound& b) {
    if (!b.warn_above && !b.fail_above && !b.warn_below && !b.fail_below)
        r.fail("", "needs at least one of warn_above, fail_above, warn_below, fail_below");
    if (b.warn_above && b.fail_above && *b.warn_above > *b.fail_above)
        r.fail("warn_above", fmt::format("must be <= fail_above ({}), got {}", *b.fail_above, *b.warn_above));
    if (b.warn_below && b.fail_below && *b.warn_below < *b.fail_below)
        r.fail("warn_below", fmt::format("must be >= fail_below ({}), got {}", *b.fail_below, *b.warn_below));
    for (const auto& [lo_name, lo] : {std::pair{"warn_below", b.warn_below}, {"fail_below", b.fail_below}})
        for (const auto& [hi_name, hi] : {std::pair{"warn_above", b.warn_above}, {"fail_above", b.fail_above}})
            if (lo && hi && *lo >= *hi) r.fail(lo_name, fmt::format("must be < {} ({}), got {}", hi_name, *hi, *lo));
}

Bound read_bound(const nlohmann::json& j, const std::string& source, const std::string& where) {
    const JsonReader r(j, source, where);
    Bound b;
    b.where = where;
    if (!r.has("region")) r.fail("region", "missing");
    if (!r.has("quantity")) r.fail("quantity", "missing");
    b.region = r.string("region", "");
    // Which objects an image has is known only once it is read: check_bounds refuses an object
    // region the image lacks.
    if (!is_region_name(b.region))
        r.fail("region", fmt::format("must be one of {}, got \"{}\"", region_name_list(), b.region));
    b.quantity = r.string("quantity", "");
    if (!is_quantity_name(b.quantity))
        r.fail("quantity", "unknown quantity \"" + b.quantity + "\" (see docs/compare.md)");
    b.warn_above = limit(r, "warn_above");
    b.fail_above = limit(r, "fail_above");
    b.warn_below = limit(r, "warn_below");
    b.fail_below = limit(r, "fail_below");
    r.string("note", "");
    r.finish();
    check_consistent(r, b);
    return b;
}

}  // namespace

Bounds load_bounds(const std::string& path) {
    const nlohmann::json j = read_json_file(path);
    const JsonReader top(j, path, "");
    if (!top.has("bounds")) top.fail("bounds", "missing");
    top.string("description", "");
    const auto& list = top.raw("bounds");
    if (!list.is_array() || list.empty()) top.fail("bounds", "expected a non-empty array, got " + describe_json(list));
    top.finish();
    Bounds b{path, {}};
    for (std::size_t i = 0; i < list.size(); ++i) b.bounds.push_back(read_bound(list[i], path, fmt::format("bounds[{}]", i)));
    return b;
}

namespace {

void check_threshold(const char* option, const std::optional<double>& t) {
    if (t && !(std::isfinite(*t) && *t >= 0)) throw InputError(fmt::format("{}: must be a finite number >= 0, got {}", option, *t));
}

void check_percent(const char* option, double p) {
    if (!(p >= 0 && p <= 100)) throw InputError(fmt::format("{}: must be a percentage in [0, 100], got {}", option, p));
}

}  // namespace

std::vector<Bound> inline_bounds(const InlineThresholds& t) {
    map_index(t.map);
    if (!is_region_name(t.region))
        throw InputError(fmt::format("--region: unknown region '{}' (one of: {})", t.region, region_name_list()));
    check_threshold("--fail", t.fail);
    check_threshold("--warn", t.warn);
    check_percent("--failpercent", t.fail_percent);
    check_percent("--warnpercent", t.warn_percent);
    if (!t.fail && t.fail_percent != 0) throw InputError("--failpercent: needs --fail, the threshold it counts pixels over");
    if (!t.warn && t.warn_percent != 0) throw InputError("--warnpercent: needs --warn, the threshold it counts pixels over");
    std::vector<Bound> out;
    if (t.fail) out.push_back(Bound{"--fail", t.region, t.map, std::nullopt, t.fail_percent, std::nullopt, std::nullopt, t.fail});
    if (t.warn) out.push_back(Bound{"--warn", t.region, t.map, t.warn_percent, std::nullopt, std::nullopt, std::nullopt, t.warn});
    return out;
}

void add_bound_thresholds(const Bounds& bounds, CompareOptions& options) {
    auto& list = options.stats.thresholds;
    for (const Bound& b : bounds.bounds)
        if (b.over && std::find(list.begin(), list.end(), *b.over) == list.end()) list.push_back(*b.over);
}

std::string bound_label(const Bound& b) {
    return b.over ? fmt::format("{} > {:g} (% of pixels)", b.quantity, *b.over) : b.quantity;
}

std::string bound_limits(const Bound& b) {
    std::vector<std::string> parts;
    for (const auto& [name, value] : {std::pair{"fail_below", b.fail_below}, {"warn_below", b.warn_below},
                                      {"warn_above", b.warn_above}, {"fail_above", b.fail_above}})
        if (value) parts.push_back(fmt::format("{} {}", name, *value));
    return fmt::format("{}", fmt::join(parts, ", "));
}

const char* verdict_name(Verdict v) { return v == Verdict::fail ? "FAIL" : v == Verdict::warn ? "WARN" : "PASS"; }

ExitCode exit_code(Verdict v) {
    return v == Verdict::fail ? ExitCode::check_fail : v == Verdict::warn ? ExitCode::check_warn : ExitCode::ok;
}

Verdict worst(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

namespace {

BoundResult evaluate(const Bound& b, double v) {
    // Fail limits first: the most severe crossing decides. The PSNR of identical images is +inf,
    // above every finite upper limit and below none.
    struct Limit {
        const std::optional<double>& value;
        const char* name;
        bool above;
        Verdict verdict;
    };
    const Limit limits[] = {{b.fail_above, "fail_above", true, Verdict::fail},
                            {b.fail_below, "fail_below", false, Verdict::fail},
                            {b.warn_above, "warn_above", true, Verdict::warn},
                            {b.warn_below, "warn_below", false, Verdict::warn}};
    for (const Limit& l : limits)
        if (l.value && (l.above ? v > *l.value : v < *l.value))
            return {b, v, l.verdict, fmt::format("{} {}", l.name, *l.value)};
    return {b, v, Verdict::pass, ""};
}

}  // namespace

namespace {

// The bound's quantity; for a threshold bound, the percentage of the region's pixels over it
// (its fraction was computed because add_bound_thresholds put it in the thresholds).
double bound_value(const Bound& b, const Comparison& c, const RegionStats& rs) {
    if (!b.over) return c.quantity(b.region, b.quantity);
    const auto& list = c.options.stats.thresholds;
    const auto at = std::find(list.begin(), list.end(), *b.over);
    if (at == list.end()) throw Error(fmt::format("{}: threshold {} was not among the statistics' thresholds", b.where, *b.over));
    return 100.0 * rs.maps[map_index(b.quantity)].fraction_over[static_cast<std::size_t>(at - list.begin())];
}

}  // namespace

CheckResult check_bounds(const Bounds& bounds, const Comparison& c) {
    CheckResult result{c.reference.path, c.test.path, {}, Verdict::pass};
    for (const Bound& b : bounds.bounds) {
        const RegionStats* rs = c.find_region(b.region);
        // A file's bound is named by its place in the file; a command-line threshold by its option.
        const std::string where = b.over ? b.where + " --region" : bounds.path + ": " + b.where + ".region";
        if (!rs) throw InputError(fmt::format("{}: \"{}\" {}", where, b.region, c.regions.absence(b.region, c.reference.path)));
        if (rs->pixels == 0) throw InputError(fmt::format("{}: \"{}\" has no pixels in {}", where, b.region, c.reference.path));
        result.results.push_back(evaluate(b, bound_value(b, c, *rs)));
        result.verdict = worst(result.verdict, result.results.back().verdict);
    }
    return result;
}

std::string check_report(const CheckResult& r) {
    std::string out = fmt::format("check {} vs {}\n", r.reference, r.test);
    int counts[3] = {0, 0, 0};
    for (const auto& b : r.results) {
        ++counts[static_cast<int>(b.verdict)];
        const std::string limits = bound_limits(b.bound);
        const std::string tail = b.limit.empty() ? "limits " + limits
                                 : b.limit == limits ? "crosses " + b.limit
                                                     : "crosses " + b.limit + " (limits " + limits + ")";
        out += fmt::format("  {}  {:<11} {:<22} = {:.6g}  {}\n", verdict_name(b.verdict), b.bound.region, bound_label(b.bound),
                           b.value, tail);
    }
    out += fmt::format("  => {} ({} pass, {} warn, {} fail)\n", verdict_name(r.verdict), counts[0], counts[1], counts[2]);
    return out;
}

nlohmann::ordered_json check_json(const std::vector<CheckResult>& results, const Bounds& bounds) {
    nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
    Verdict overall = Verdict::pass;
    for (const auto& r : results) {
        nlohmann::ordered_json items = nlohmann::ordered_json::array();
        for (const auto& b : r.results) {
            nlohmann::ordered_json item{{"region", b.bound.region}, {"quantity", b.bound.quantity}};
            if (b.bound.over) item["over"] = *b.bound.over;
            item["value"] = std::isfinite(b.value) ? nlohmann::ordered_json(b.value) : nlohmann::ordered_json(nullptr);
            item["verdict"] = verdict_name(b.verdict);
            item["limit"] = b.limit;
            item["limits"] = bound_limits(b.bound);
            items.push_back(item);
        }
        pairs.push_back({{"reference", r.reference}, {"test", r.test}, {"verdict", verdict_name(r.verdict)}, {"bounds", items}});
        overall = worst(overall, r.verdict);
    }
    return {{"tool", "glassbench check"}, {"schema_version", 1},
            {"bounds_file", bounds.path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(bounds.path)},
            {"verdict", verdict_name(overall)}, {"exit_code", static_cast<int>(exit_code(overall))}, {"pairs", pairs}};
}

std::string check_junit(const std::vector<CheckResult>& results) {
    std::size_t tests = 0, failures = 0;
    std::string suites;
    for (const auto& r : results) {
        std::size_t suite_failures = 0;
        std::string cases;
        for (const auto& b : r.results) {
            const std::string name = b.bound.region + " " + bound_label(b.bound);
            const std::string value = fmt::format("{} = {:.6g}", bound_label(b.bound), b.value);
            cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\">", markup_escape(r.test), markup_escape(name));
            if (b.verdict != Verdict::pass) {
                ++suite_failures;
                cases += fmt::format("<failure type=\"{}\" message=\"{} crosses {}\">{}</failure>", verdict_name(b.verdict),
                                     markup_escape(value), markup_escape(b.limit), markup_escape(r.reference + " vs " + r.test));
            }
            cases += "<system-out>" + markup_escape(value + "; limits " + bound_limits(b.bound)) + "</system-out></testcase>\n";
        }
        suites += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\">\n{}  </testsuite>\n",
                              markup_escape(r.reference + " vs " + r.test), r.results.size(), suite_failures, cases);
        tests += r.results.size();
        failures += suite_failures;
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"glassbench check\" tests=\"{}\" "
                       "failures=\"{}\" errors=\"0\">\n{}</testsuites>\n",
                       tests, failures, suites);
}

namespace {

std::set<std::string> file_names(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": directory does not exist");
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_regular_file() && e.path().filename().string().front() != '.') names.insert(e.path().filename().string());
    if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
    return names;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> pairs_in_directory(const std::string& dir) {
    const fs::path ref_dir = fs::path(dir) / "reference", test_dir = fs::path(dir) / "test";
    const auto refs = file_names(ref_dir), tests = file_names(test_dir);
    for (const auto& n : refs)
        if (!tests.count(n)) throw InputError((ref_dir / n).string() + ": no partner " + (test_dir / n).string());
    for (const auto& n : tests)
        if (!refs.count(n)) throw InputError((test_dir / n).string() + ": no partner " + (ref_dir / n).string());
    if (refs.empty()) throw InputError(ref_dir.string() + ": no images to check");
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const auto& n : refs) pairs.emplace_back((ref_dir / n).string(), (test_dir / n).string());
    return pairs;
}

}  // namespace glassbench
