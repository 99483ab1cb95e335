// Bounds for regression tests: warn and fail limits (upper, and optionally lower: an approximation
// that suddenly becomes exact is as suspicious as one that gets worse) on comparison quantities
// per region, read from a strict JSON file (format in docs/compare.md), and their evaluation into
// a verdict and an exit code. Depends on the foundation's JSON reader and error codes.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/compare/comparison.h"
#include "glassbench/core/error.h"

namespace glassbench {

struct Bound {
    std::string where;                 // position in the file, e.g. "bounds[2]", for messages
    std::string region;                // a name is_region_name() accepts, e.g. "object" or "object.1"
    std::string quantity;              // a name accepted by is_quantity_name(), e.g. "flip.mean"
    std::optional<double> warn_above;  // warn when value > warn_above
    std::optional<double> fail_above;  // fail when value > fail_above
    std::optional<double> warn_below;  // warn when value < warn_below
    std::optional<double> fail_below;  // fail when value < fail_below
    // Set for an idiff-style threshold (check --fail/--warn): `quantity` is then a map name and the
    // value is the percentage of the region's pixels whose map value exceeds `over`.
    std::optional<double> over;
};

struct Bounds {
    std::string path;  // the bounds file; empty for thresholds given on the command line only
    std::vector<Bound> bounds;
};

// idiff's thresholds (-fail, -failpercent, -warn, -warnpercent) on one map of one region: a pixel
// fails when its value exceeds `fail`, the pair fails when more than fail_percent % of the
// region's pixels do; likewise for warn.
struct InlineThresholds {
    std::string region = "image";  // a name is_region_name() accepts
    std::string map = "abs";       // one of map_names()
    std::optional<double> fail, warn;
    double fail_percent = 0, warn_percent = 0;
};

// The bounds standing for the thresholds (none if neither fail nor warn is set). Throws InputError
// naming the option for an unknown map or region, a negative or non-finite threshold, or a
// percentage outside [0, 100].
std::vector<Bound> inline_bounds(const InlineThresholds& thresholds);

// Adds every threshold the bounds' `over` values need to the statistics' thresholds, so that
// check_bounds finds their fractions.
void add_bound_thresholds(const Bounds& bounds, CompareOptions& options);

// What a bound measures, as reports print it: "abs.mean", or "abs > 0.01 (% of pixels)".
std::string bound_label(const Bound& bound);
// Its limits, e.g. "warn_above 0.005, fail_above 0.05".
std::string bound_limits(const Bound& bound);

// Reads a bounds file; throws InputError "path: bounds[i].key: problem" for anything malformed,
// unknown (keys, regions, quantities) or inconsistent (warn beyond fail, lower above upper).
Bounds load_bounds(const std::string& path);

enum class Verdict { pass, warn, fail };

const char* verdict_name(Verdict v);  // "PASS", "WARN", "FAIL"
ExitCode exit_code(Verdict v);        // ok, check_warn, check_fail
Verdict worst(Verdict a, Verdict b);

struct BoundResult {
    Bound bound;
    double value = 0;
    Verdict verdict = Verdict::pass;
    std::string limit;  // the limit crossed, e.g. "fail_above 0.2"; empty on pass
};

struct CheckResult {
    std::string reference;
    std::string test;
    std::vector<BoundResult> results;
    Verdict verdict = Verdict::pass;  // the worst result
};

// Evaluates every bound on the comparison. A bound on a region the comparison lacks (no coverage
// or mask, or an object the reference does not show) or that has no pixels is bad input
// (InputError naming the bound's file and field), not a pass.
CheckResult check_bounds(const Bounds& bounds, const Comparison& comparison);

// One line per bound, each with its value and limits, and a summary line.
std::string check_report(const CheckResult& result);
nlohmann::ordered_json check_json(const std::vector<CheckResult>& results, const Bounds& bounds);

// A JUnit XML report (the format CI servers read): a testsuite per pair, a testcase per bound; a
// FAIL or WARN bound is a <failure> of type "FAIL" or "WARN" (a warning is not a pass).
std::string check_junit(const std::vector<CheckResult>& results);

// The pairs of `glassbench check --dir DIR`: DIR/reference/NAME with DIR/test/NAME for every
// regular, non-hidden file NAME, sorted by name. Throws InputError if either directory is missing,
// a file has no partner, or there is no pair.
std::vector<std::pair<std::string, std::string>> pairs_in_directory(const std::string& dir);

}  // namespace glassbench
