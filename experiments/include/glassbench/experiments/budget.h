// The error budget: first the floor every cube-map method shares (the truth read through the
// raster's cube map: environment resampling), then a ladder of raster methods from the seed's
// `fresnel` program to the exact sphere, each rung adding one piece of physics (analytic
// silhouette, exact Fresnel, the second refraction, internal bounces, per-channel dispersion, and for
// a glass with a formula the step from three wavelengths to the spectral truth),
// evaluated against the reference like sweep points; each part is a share of the seed's error.
// Depends on sweep.h (evaluation), charts.h and the scene library.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/scene/scene.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/experiments/sweep_spec.h"

namespace glassbench {

struct BudgetOptions {
    std::string out_dir;   // must exist; budget.json, charts/, orders/ and budget/ (the rungs) go here
    int bounces = 4;       // internal bounces of the sphere-exact rung, [1, 16]
    int truth_spp = 16;    // samples per pixel of the reference (a perfect square)
    int raster_frames = 3; // timed frames per rung (median), >= 1
    int size = 0;          // image width and height, pixels, [0, 4096] (0: the scene's)
    int spectral = 32;     // wavelengths of the spectral truth of the rung "three wavelengths -> spectrum"
                           // (a glass with a formula), [0, 64]; 0 leaves the rung out
    NoteSink note;         // the environment's notes (sweep.h), once it is loaded
    EvaluationProgress progress;  // the conversions and the rungs as they go (sweep.h)
};

// The rungs, in order (index = rung): 0 the resampling floor, 1 the seed's fresnel, then the
// physics steps, each a point with params {"step": label} and its truth: the
// scene (at `size`) with the analytic reference at truth_spp. Throws InputError for a mirror (nothing
// refracts), bounces outside [1, 16] or a size outside [0, 4096].
std::vector<SweepPoint> budget_ladder(const Scene& scene, const BudgetOptions& options);

// The points beside `ladder` (budget_ladder of the same scene), indexed on from its end: the
// field's fixes and the user's shader, each the rung it builds on (params "based_on") with its method swapped in: parallax (fresnel-exact
// with the corrected lookup) and sphere-exact with raster.parallax on a finite environment,
// two-sided (the estimated exit refraction) always, dynamic-cube on several objects, and
// "shader" when the scene names raster.shader (in place of the seed's program).
std::vector<SweepPoint> budget_fixes(const Scene& scene, const std::vector<SweepPoint>& ladder);

// Shares (percent) of the seed's error E_1 from the rung errors E_0..E_n (E_0 the resampling floor,
// E_1 the seed's program, E_2..E_n the physics steps); the three parts sum to 100.
struct BudgetShares {
    double resampling = 0.0;     // E_0 / E_1: the cube map's own share
    std::vector<double> steps;   // step k = 2..n removes E_{k-1} - E_k (negative: it made it worse)
    double residual = 0.0;       // (E_n - E_0) / E_1: what the best rung misses beyond the cube map
};

// Throws InputError with fewer than two rungs or a seed error that is not > 0.
BudgetShares budget_shares(const std::vector<double>& errors);

// Evaluates the ladder as a sweep in out_dir/budget/ (results.json, points/, ref/: `glassbench
// report out_dir/budget` shows the rungs), then writes out_dir/budget.json, the bar chart
// out_dir/charts/05_error_budget.*, and the reference's per-order images
// out_dir/orders/{R,TT,TRT,3plus,total}.png at one shared exposure, so a sweep's directory can
// hold its budget. The fixes (budget_fixes) are evaluated with the rungs; budget.json's "fixes" lists
// each with its error and what it removes beyond its base rung, charted in
// out_dir/charts/05_error_budget_fixes.* when there is one. Returns the budget document.
nlohmann::ordered_json run_budget(const Scene& scene, const BudgetOptions& options);

}  // namespace glassbench
