// Scene files: JSON <-> Scene, with every field validated and every error naming the JSON path
// ("scene.json: material.ior: must be > 0, got -1"). Unknown keys are rejected. Depends on
// nlohmann-json; the format is documented in docs/scene-format.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/scene/scene.h"
#include "glassbench/scene/scene_overrides.h"

namespace glassbench {

// Reads and validates a scene file ("-": standard input), with `overrides` applied to its JSON
// first (scene_overrides.h). Relative paths inside resolve against the file's directory (for
// standard input, the working directory).
Scene load_scene(const std::string& path, const std::vector<SceneOverride>& overrides = {});

// Validates a parsed JSON document; `source` names it in messages, `base_dir` resolves paths.
Scene parse_scene(const nlohmann::json& document, const std::string& source, const std::string& base_dir);

// The complete scene (every field, defaults included) as JSON; parse_scene(scene_to_json(s)) == s.
nlohmann::json scene_to_json(const Scene& scene);

// Resolves a path from the scene file against its directory (absolute paths are kept).
std::string resolve_path(const Scene& scene, const std::string& path);

}  // namespace glassbench
