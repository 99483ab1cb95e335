// The charts of a sweep, chosen from what its rows vary: speed vs accuracy always; error vs IOR
// when the index varies; reference convergence when the reference's spp varies; error vs triangle
// count when the tessellation varies. The error is the object region's mean absolute difference
// of linear radiance ("/stats/object/abs/mean"). Depends on charts.h and nlohmann-json.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/experiments/charts.h"

namespace glassbench {

// The error every sweep chart plots, as a JSON pointer into a row.
inline const char* sweep_error_pointer() { return "/stats/object/abs/mean"; }

// The charts the results call for, by file stem ("01_speed_accuracy", "02_error_vs_ior",
// "03_convergence", "04_tessellation"). The failure threshold is the spec's largest threshold.
std::vector<std::pair<std::string, Chart>> sweep_charts(const nlohmann::ordered_json& results);

// Writes sweep_charts(results) into dir/charts/ (created); returns the SVG paths written.
std::vector<std::string> write_sweep_charts(const nlohmann::ordered_json& results, const std::string& dir,
                                            const ChartBackend& backend = {});

}  // namespace glassbench
