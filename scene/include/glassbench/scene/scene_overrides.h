// Command-line overrides of a scene file (--set PATH=VALUE, --size WxH, --spp N) and the scene read
// from standard input (--scene -). An override patches the parsed JSON document before the scene is
// built from it, so its value is checked by exactly the rules and messages of a value in the file
// ("scene.json: material.ior: expected a number, got string \"abc\""). Depends on nlohmann-json.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/core/json_file.h"

namespace glassbench {

struct SceneOverride {
    std::string path;      // dotted JSON path: "material.ior", "camera.eye", "environment.faces.2"
    nlohmann::json value;  // replaces (or adds) the value at path
    std::string origin;    // the option it came from, for messages: "--set material.ior=1.6"
};

// "PATH=VALUE" as --set gives it: VALUE is parsed as JSON ("1.6", "[0,0,5]", "true", "null"), and
// text that is not JSON is a string ("fresnel"). Throws InputError without '=' or with an empty
// path or path segment.
SceneOverride parse_set_override(const std::string& text);

// "WxH" or "N" (N x N) as --size gives it: camera.width and camera.height. Throws InputError for
// other text; the sizes themselves are checked as the file's camera fields are.
std::vector<SceneOverride> size_overrides(const std::string& text);

// Sets each override's value in `document`, in order (a later one wins). Missing objects along a
// path are created; a segment that is all digits indexes an existing array. In a document with an
// "objects" list, paths under "material" and "sphere" name the subject, objects[0] ("material.ior"
// is "objects.0.material.ior", "sphere.radius" is "objects.0.radius"). Throws InputError naming
// the override when the path runs through a value that is neither, or past an array's end.
void apply_scene_overrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides);

// The scene document: the JSON file at `path`, or standard input for "-".
nlohmann::json read_scene_document(const std::string& path, const JsonLimits& limits);

// What messages call the scene: its path, or "stdin" for "-".
std::string scene_source_name(const std::string& path);

}  // namespace glassbench
