// Fuzz target: bounds files (load_bounds) on arbitrary bytes. A file that loads must hold only
// known regions and quantities and consistent finite limits (the contract of bounds.h), and its
// verdicts on a fixed comparison must follow from the limits it crosses.
#include <algorithm>
#include <cmath>
#include <optional>

#include "fuzz_support.h"
#include "glassbench/compare/bounds.h"
#include "glassbench/compare/comparison.h"

namespace {

using namespace glassbench;

// Reference and test 8x8 with a centred 4x4 object (coverage 1) and an error in R that grows with x,
// so every region exists and every quantity has a finite, non-trivial value.
const Comparison& fixed_comparison() {
    static const Comparison c = [] {
        Image ref(8, 8, {"R", "G", "B", "coverage"});
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                const bool inside = x >= 2 && x < 6 && y >= 2 && y < 6;
                const float v[4] = {0.5f, 0.4f, 0.3f, inside ? 1.0f : 0.0f};
                for (int ch = 0; ch < 4; ++ch) ref.at(x, y, ch) = v[ch];
            }
        Image test = ref;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) test.at(x, y, 0) += 0.05f * static_cast<float>(x);
        return compare_images(ref, test, describe_input("ref", ref), describe_input("test", test), {});
    }();
    return c;
}

bool finite_or_absent(const std::optional<double>& v) { return !v || std::isfinite(*v); }

void check_loaded(const Bound& b) {
    if (!is_region_name(b.region)) fuzz::finding("unknown region loaded", b.region);
    if (!is_quantity_name(b.quantity)) fuzz::finding("unknown quantity loaded", b.quantity);
    if (!b.warn_above && !b.fail_above && !b.warn_below && !b.fail_below) fuzz::finding("a bound without limits loaded", b.where);
    for (const auto* v : {&b.warn_above, &b.fail_above, &b.warn_below, &b.fail_below})
        if (!finite_or_absent(*v)) fuzz::finding("a non-finite limit loaded", b.where);
    if (b.warn_above && b.fail_above && *b.warn_above > *b.fail_above) fuzz::finding("warn_above > fail_above loaded", b.where);
    if (b.warn_below && b.fail_below && *b.warn_below < *b.fail_below) fuzz::finding("warn_below < fail_below loaded", b.where);
    for (const auto* lo : {&b.warn_below, &b.fail_below})
        for (const auto* hi : {&b.warn_above, &b.fail_above})
            if (*lo && *hi && **lo >= **hi) fuzz::finding("a lower limit at or above an upper one loaded", b.where);
}

bool crosses(const std::optional<double>& above, const std::optional<double>& below, double v) {
    return (above && v > *above) || (below && v < *below);
}

void check_verdicts(const CheckResult& r) {
    for (const BoundResult& br : r.results) {
        const Bound& b = br.bound;
        const Verdict expected = crosses(b.fail_above, b.fail_below, br.value)   ? Verdict::fail
                                 : crosses(b.warn_above, b.warn_below, br.value) ? Verdict::warn
                                                                                 : Verdict::pass;
        if (br.verdict != expected) fuzz::finding("verdict does not follow from the limits", b.where + " " + b.quantity);
        if (worst(r.verdict, br.verdict) != r.verdict) fuzz::finding("overall verdict is not the worst", b.where);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz::write_input(data, size, ".json");
    fuzz::expect_clean_error([&] {
        const Bounds bounds = load_bounds(path);
        if (bounds.bounds.empty()) fuzz::finding("an empty bounds list loaded", path);
        for (const Bound& b : bounds.bounds) check_loaded(b);
        const CheckResult r = check_bounds(bounds, fixed_comparison());
        if (r.results.size() != bounds.bounds.size()) fuzz::finding("check_bounds skipped a bound", path);
        check_verdicts(r);
        check_report(r);
        check_json({r}, bounds).dump();
    });
    return 0;
}
