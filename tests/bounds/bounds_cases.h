// The cases of the error-bound regression suite (tests/bounds/cases.json: a scene and raster
// arguments per case, bounds in expected/NAME.json) and how the real glassbench binary renders
// them. Shared by the suite's test, which only reads the bounds, and by bounds_regenerate, which
// rewrites them on purpose. Depends on the foundation's JSON reader and tests/cli/run_binary.h.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glassbench::test {

struct BoundsCase {
    std::string name;                 // the bounds file is expected/NAME.json
    std::string scene;                // the scene file is scenes/SCENE.json
    std::vector<std::string> raster;  // arguments after `glassbench raster --scene S -o OUT`
};

// GoogleTest prints a case (and CTest names its test) by the case's name.
void PrintTo(const BoundsCase& c, std::ostream* out);

// The suite's directory in the source tree (GLASSBENCH_SOURCE_DIR/tests/bounds).
std::string bounds_suite_dir();

// Reads cases.json strictly (unknown keys, duplicate names, missing scene files are errors).
std::vector<BoundsCase> load_bounds_cases(const std::string& suite_dir);

std::string scene_file(const std::string& suite_dir, const BoundsCase& c);
std::string bounds_file(const std::string& suite_dir, const BoundsCase& c);

// `glassbench reference` of a scene file, rendered into cache_dir unless already there. The file
// is named by the scene and a hash of its text and of the binary's size and modification time, so
// an edited scene or a rebuilt glassbench renders afresh. It is rendered under a unique name and
// renamed, so tests running in parallel never read half a file; older renders of the scene are
// removed. Throws std::runtime_error with
// the binary's stderr when rendering fails.
std::string cached_reference(const std::string& scene_path, const std::string& cache_dir);

// Writes the scene file with `patch` merged into it (RFC 7386 merge patch) to out_path; the
// environment's file paths are made absolute so the copy still finds them from anywhere.
void write_scene_variant(const std::string& scene_path, const nlohmann::json& patch, const std::string& out_path);

// `glassbench raster --scene SCENE -o OUT` plus the case's arguments; throws like above.
void render_raster(const std::string& scene_path, const std::vector<std::string>& raster_args,
                   const std::string& out);

}  // namespace glassbench::test
