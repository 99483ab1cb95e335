// The charts of a sweep, chosen from what its rows vary: speed vs accuracy always; error vs IOR
// when the index varies; reference convergence when the reference's spp varies; error vs triangle
// count when the tessellation varies. The error is the subject's mean absolute difference of
// linear radiance (sweep_error_pointer). Depends on charts.h, the compare library's region names
// and nlohmann-json.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/experiments/charts.h"

namespace glassbench {

// The region a row's error is read in: the subject's ("object.0") when the row's stats have it
// (a scene of several objects, whose "object" region mixes the subject with its neighbours), else
// "object", which on a scene of one object is the subject's.
std::string sweep_error_region(const nlohmann::ordered_json& row);
// The error every sweep chart plots and stability judges, as a JSON pointer into a row: the mean
// absolute difference of linear radiance in sweep_error_region ("/stats/object/abs/mean").
std::string sweep_error_pointer(const nlohmann::ordered_json& row);
// The number at sweep_error_pointer(row); NaN when the row has none (no pixels in the region).
double sweep_error(const nlohmann::ordered_json& row);
// The charts' axis label for that error over `rows`: "object mean |error|<qualifier> (linear
// radiance)", or "subject (object.0) ..." when some row reads the subject's region.
std::string sweep_error_label(const nlohmann::ordered_json& rows, const std::string& qualifier = "");

// The charts the results call for, by file stem ("01_speed_accuracy", "02_error_vs_ior",
// "03_convergence", "04_tessellation"). The failure threshold is the spec's largest threshold.
std::vector<std::pair<std::string, Chart>> sweep_charts(const nlohmann::ordered_json& results);

// Writes sweep_charts(results) into dir/charts/ (created); returns the SVG paths written.
std::vector<std::string> write_sweep_charts(const nlohmann::ordered_json& results, const std::string& dir,
                                            const ChartBackend& backend = {});

}  // namespace glassbench
