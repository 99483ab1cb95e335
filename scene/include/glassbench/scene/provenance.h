// Provenance: what decides the meaning of a renderer's pixels — renderer, method, the pixel
// footprint (where in the pixel it samples), the environment lookup, the scene — as the text
// attributes both renderers write into their EXR headers, and the check compare makes before it
// reports a difference that the plumbing, not the physics, would explain. Depends on scene.h.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "glassbench/scene/scene.h"

namespace glassbench {

using Attributes = std::vector<std::pair<std::string, std::string>>;

// The reference's settings: renderer "reference", spp, sampling, footprint ("grid 4x4",
// "stratified 4x4"; spp 1 is "grid 1x1"), environment ("source equirect", "cube 512"), face_size,
// max_depth, min_weight, scene_hash, version.
Attributes reference_provenance(const Scene& scene, int face_size);
// The raster's: renderer "raster", method, msaa, ssaa, footprint ("grid 4x4", with ", msaa 4" when
// coverage is multisampled), environment ("cube 512"), face_size, scene_hash, version.
Attributes raster_provenance(const Scene& scene, int face_size);

// What pages say beside a reference image traced at `wavelengths` per camera sample
// (reference.spectral): "spectral reference, N wavelengths", or "RGB reference" for 0 (R, G, B as
// three channels). The report and the live page both take their captions from here.
std::string reference_kind_label(int wavelengths);

// The wavelengths of a reference image from its provenance (reference_provenance's "spectral"
// attribute, "N wavelengths, 380-780 nm"): N, or 0 when it has none (an RGB reference, or no provenance).
int spectral_wavelengths(const Attributes& attributes);

// The value of `key`, or empty.
std::string attribute(const Attributes& attributes, const std::string& key);

// What differs between two images' footprints and environments, as phrases for one warning line
// ("footprints differ: stratified 4x4 vs grid 1x1"); empty if both match or either lacks provenance.
std::vector<std::string> provenance_mismatches(const Attributes& reference, const Attributes& test);

}  // namespace glassbench
