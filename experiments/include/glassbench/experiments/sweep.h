// Sweeps: renders, times and compares every point of a sweep spec and records one row per point
// (parameters, timings, statistics per region, NaN/Inf/undefined counts), keeping every image.
// The reference is rendered once per distinct physical scene and cached on disk by its key, so
// shards running as separate processes share it. Depends on the raytrace, raster and compare
// libraries; the output layout is documented in docs/experiments.md.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/experiments/sweep_spec.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

// Where the experiments hand what their inputs' loading found (environment_notes): the app prints
// each once per file; null drops them.
using NoteSink = std::function<void(const std::string& file, const std::string& message)>;

// What a long evaluation reports as it goes (each null: nothing). `environment` hands out the
// callback that follows one environment's conversion to its cube map, a fresh one for each cube
// a renderer is about to sample (it is called only if the conversion runs: a cube already built,
// or one given as six faces, reports nothing). `points` is called after each point with (points
// done, points in all, the point's params).
struct EvaluationProgress {
    std::function<CubeProgress()> environment;
    std::function<void(std::size_t done, std::size_t total, const std::string& params)> points;
};

struct SweepOptions {
    std::string out_dir;   // results, images and the reference cache go here; must exist
    int shard = 0;         // this process runs the points with index % shards == shard
    int shards = 1;        // number of shards, >= 1
    EvaluationProgress progress;  // the conversions and the points of this shard as they go
    NoteSink note;                // each loaded environment's notes (EvaluationSettings::note)
};

// Name of the pseudo-method that measures the reference itself (at the point's reference settings)
// against the truth (the point's scene with the spec's "truth" reference settings).
inline const char* reference_method() { return kReferenceMethod; }

// Matched footprints: the truth samples the n x n sub-pixel centres (reference.sampling "grid") and
// a raster approximation draws at raster.ssaa n, where n * n is the truth's spp, with its
// background's directions computed as the reference's camera computes them (raster.background
// "exact"), so that a background error is the cube map's and nothing else (docs/experiments.md).
// A raster frame that would exceed kImageSideRange keeps its ssaa.
void match_footprints(Scene& truth, Scene& approx);

// What an evaluation measures besides the images.
struct EvaluationSettings {
    int raster_frames = 5;                            // timed frames per raster point (median), >= 1
    std::vector<double> thresholds{0.01, 0.05, 0.1};  // error thresholds for "% pixels over"
    NoteSink note;                                    // each loaded environment's notes
    EvaluationProgress progress;                      // the conversions and the points as they go
};

// Renders, times and compares each point as a sweep does and returns one row per point (the row
// schema of results.json); images go to out_dir/points/<index>/, the truth cache to out_dir/ref/.
// The built-in experiments (budget, stability) evaluate their own lists of labelled scenes with it.
nlohmann::ordered_json evaluate_points(const std::vector<SweepPoint>& points, const std::string& out_dir,
                                       const EvaluationSettings& settings);

// Runs the shard's points and writes out_dir/results.json and results.csv (or, with shards > 1,
// results.shard-<i>-of-<n>.json/.csv). Returns the results document.
nlohmann::ordered_json run_sweep(const SweepSpec& spec, const SweepOptions& options);

// Joins the shard result files of one sweep (same spec hash, every index exactly once) into
// out_dir/results.json and results.csv. Throws InputError naming the offending file.
nlohmann::ordered_json merge_sweep_results(const std::vector<std::string>& shard_files, const std::string& out_dir);

// The CSV rendering of a results document: one line per row and region.
std::string results_csv(const nlohmann::ordered_json& results);

}  // namespace glassbench
