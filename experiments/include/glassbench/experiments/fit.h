// Fitting the seed's empirical Fresnel, coefficient = clamp(bias + scale·(1 + I·N)^power, 0, 1):
// for each index of refraction, the parameters that minimise the `fresnel` method's error against
// the reference (Nelder–Mead on rendered frames of one renderer), beside the seed's defaults
// (0, 1, 5) and Schlick's choice (R0, 1 − R0, 5). Depends on minimize.h, sweep.h's evaluation
// internals and the scene library.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/scene/assets.h"
#include "glassbench/core/image.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/scene/scene.h"

namespace glassbench {

struct FitOptions {
    std::string out_dir;        // must exist; fit.json, charts/06_fresnel_fit.* and fit/ref/ go here
    std::vector<double> iors{1.1, 1.2, 1.33, 1.45, 1.52, 1.6, 1.8, 2.0, 2.2, 2.4};  // sphere indices fitted
    int truth_spp = 16;         // reference samples per pixel (a perfect square)
    int max_evaluations = 120;  // Nelder–Mead objective calls per IOR (each renders one frame)
    NoteSink note;              // the environment's notes (sweep.h), once it is loaded
    EvaluationProgress progress;  // the conversions, and the IORs as each is fitted (sweep.h)
};

// Schlick's approximation (Schlick, Computer Graphics Forum 13(3), 1994): R0 = ((n1 − n2)/(n1 + n2))²,
// coefficient R0 + (1 − R0)(1 − cos θ)^5, i.e. bias R0, scale 1 − R0, power 5.
FresnelApprox schlick_fresnel(double ior, double ior_outside);

struct FresnelFit {
    FresnelApprox params;       // the best parameters found
    double error = 0.0;         // object-region mean |error| there
    int evaluations = 0;        // frames rendered
};

// Minimises the object-region mean |error| of scene's `fresnel` method against `target` (an image
// with R, G, B and coverage) over bias, scale and power >= 0, starting from `start`.
FresnelFit fit_fresnel_approx(const Scene& scene, const RenderAssets& assets, const Image& target,
                              const FresnelApprox& start, int max_evaluations);

// For each IOR: the reference (cached in out_dir/fit/ref), then the seed's, Schlick's and the
// fitted parameters' errors; writes out_dir/fit.json and the chart out_dir/charts/06_fresnel_fit.*
// (error against IOR for the three choices), so a sweep's directory can hold its fit. Returns the
// fit document.
nlohmann::ordered_json run_fit(const Scene& scene, const FitOptions& options);

}  // namespace glassbench
