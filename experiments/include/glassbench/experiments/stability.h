// The stability sweep: where each raster method breaks. Built-in axes, each varied alone from the
// base scene: the index of refraction over [0.5, 3] (below ior_outside too: a bubble, where
// refraction meets total internal reflection), grazing views (the camera zoomed onto the
// silhouette rim), the mesh tessellation, and where environment mapping fails (the seed's §1.2):
// the environment's distance, the object moved off its centre, a chrome neighbour, a non-convex
// shape. Per point: pixel counts (undefined directions, TIR,
// NaN/Inf, Fresnel clamp saturation), the error, a failure map; per method and axis the values
// where it fails. Depends on sweep.h (evaluation) and the scene library.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/scene/scene.h"
#include "glassbench/experiments/failure_scenes.h"  // nearby_environment_placement, the failure axes
#include "glassbench/experiments/sweep.h"
#include "glassbench/experiments/sweep_spec.h"

namespace glassbench {

struct StabilityOptions {
    std::string out_dir;               // must exist; results.json, stability.json, failures/, points/, ref/ go here
    std::vector<std::string> methods;  // raster methods; empty = every method but "background"
    std::vector<double> iors{0.5, 0.67, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.33, 1.52, 2.0, 2.5, 3.0};  // material.ior values
    bool grazing = true;               // add the rim views ("rim 20deg", "rim 8deg" fields of view)
    std::vector<int> segments{6, 12, 24, 48, 128};  // mesh tessellations (rings = segments / 2)
    // environment.distance in sphere radii ("distance" axis, after an infinitely distant baseline:
    // the environment painted on a sphere that near; nearby_environment_placement), each > 1
    std::vector<double> distances{100, 20, 10, 5, 3};
    // "offset" axis: the sphere and camera moved together off the centre of an environment of
    // offset_distance radii, by these many radii (after a baseline at 0: what moving does)
    std::vector<double> offsets{1, 2, 4};
    double offset_distance = 8.0;
    // "neighbour" axis: a chrome sphere of the same radius beside the glass (to the camera's right
    // and 45 degrees behind), this many radii between their surfaces (after a baseline without
    // it, "none": inter-object reflection)
    std::vector<double> gaps{2, 1, 0.5, 0.25};
    bool shapes = true;                // "shape" axis: the glass as the sphere (baseline), the torus
                                       // and the trefoil of assets/meshes at the sphere's size
                                       // (self-reflection; not for sphere-exact)
    int size = 96;                     // image width and height, pixels (0: the scene's)
    int truth_spp = 4;                 // reference samples per pixel (a perfect square)
    double error_threshold = 0.1;      // a point fails when its object mean |error| exceeds this
    double clamp_fraction = 0.01;      // ... or when more than this fraction of object pixels clamp
    double facet_factor = 2.0;         // ... or (tessellation) its error exceeds this x the finest mesh's
    NoteSink note;                     // the environment's notes (sweep.h), once it is loaded
    EvaluationProgress progress;       // the conversions and the points as they go (sweep.h)
};

// The points, in order: for each method, the IOR axis, the grazing views, the tessellations, the
// environment distances, the offsets, the neighbour gaps, the shapes. Each point's params hold
// "axis" ("ior", "view", "tessellation", "distance", "offset", "neighbour", "shape"),
// "raster.method" and the axis value. The shape axis's mesh objects name out_dir/meshes/*.obj,
// which run_stability writes.
std::vector<SweepPoint> stability_points(const Scene& scene, const StabilityOptions& options);

// Runs the points, writes results.json, one failure map per point (failures/NNNNN.png: red =
// undefined direction, magenta = NaN/Inf, cyan = TIR, blue = Fresnel clamped, orange = |error|
// over the threshold, grey = object), and stability.json (per point the counts and failure
// reasons, per method and axis the failing values). On the distance, offset, neighbour and shape
// axes a point also fails with its cause (parallax, moved object, inter-object, harder shape)
// when its error grows over the axis's baseline by more than the threshold. Every point's
// "interaction" splits the subject's pixels by the truth's met layers (self, inter, direct: count
// and mean |error|); a point fails with "self-reflection" ("inter-object") when its self (inter)
// error exceeds its direct error by more than the threshold. Returns stability.json's document.
nlohmann::ordered_json run_stability(const Scene& scene, const StabilityOptions& options);

// The summary as a text table: method, axis, failing values with their reasons.
std::string stability_table(const nlohmann::ordered_json& stability);

}  // namespace glassbench
