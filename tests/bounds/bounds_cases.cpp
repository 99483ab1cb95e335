#include "bounds_cases.h"

#include <filesystem>
#include <functional>
#include <set>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>

#include "glassbench/core/json_file.h"
#include "run_binary.h"

namespace fs = std::filesystem;

namespace glassbench::test {

namespace {

void run_or_throw(const std::vector<std::string>& args) {
    const RunResult r = run_glassbench(args);
    if (r.exit_code != 0)
        throw std::runtime_error(fmt::format("glassbench {} exited {}: {}", args.front(), r.exit_code, r.err));
}

std::string binary_identity() {
    const fs::path binary = GLASSBENCH_BINARY;
    return fmt::format("{}:{}", fs::file_size(binary), fs::last_write_time(binary).time_since_epoch().count());
}

}  // namespace

void PrintTo(const BoundsCase& c, std::ostream* out) { *out << c.name; }

std::string bounds_suite_dir() { return std::string(GLASSBENCH_SOURCE_DIR) + "/tests/bounds"; }

std::vector<BoundsCase> load_bounds_cases(const std::string& suite_dir) {
    const std::string path = suite_dir + "/cases.json";
    const nlohmann::json doc = read_json_file(path);
    JsonReader top(doc, path, "");
    top.string("description", "");
    if (!top.has("cases")) top.fail("cases", "missing");
    const nlohmann::json& list = top.raw("cases");
    top.finish();
    if (!list.is_array() || list.empty()) top.fail("cases", "must be a non-empty array");
    std::vector<BoundsCase> cases;
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        JsonReader r(list[i], path, fmt::format("cases[{}]", i));
        BoundsCase c{r.string("name", ""), r.string("scene", ""), {}};
        if (!r.has("raster") || !r.raw("raster").is_array()) r.fail("raster", "must be an array of arguments");
        for (const auto& a : r.raw("raster")) {
            if (!a.is_string()) r.fail("raster", "every argument must be a string");
            c.raster.push_back(a.get<std::string>());
        }
        r.finish();
        if (c.name.empty() || !names.insert(c.name).second) r.fail("name", "must be a unique, non-empty name");
        if (!fs::is_regular_file(scene_file(suite_dir, c))) r.fail("scene", "no file scenes/" + c.scene + ".json");
        cases.push_back(std::move(c));
    }
    return cases;
}

std::string scene_file(const std::string& suite_dir, const BoundsCase& c) { return suite_dir + "/scenes/" + c.scene + ".json"; }
std::string bounds_file(const std::string& suite_dir, const BoundsCase& c) { return suite_dir + "/expected/" + c.name + ".json"; }

std::string cached_reference(const std::string& scene_path, const std::string& cache_dir) {
    const std::size_t key = std::hash<std::string>{}(read_file(scene_path) + binary_identity());
    const std::string path = fmt::format("{}/{}@{:016x}.exr", cache_dir, fs::path(scene_path).stem().string(), key);
    if (fs::exists(path)) return path;
    fs::create_directories(cache_dir);
    const std::string fresh = fmt::format("{}/.fresh-{}-{:016x}.exr", cache_dir, getpid(), key);
    run_or_throw({"reference", "--scene", scene_path, "-o", fresh});
    fs::rename(fresh, path);
    // Renders of this scene by an older binary or from an older scene text are never read again.
    const std::string stale_prefix = fs::path(scene_path).stem().string() + "@";
    for (const auto& entry : fs::directory_iterator(cache_dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(stale_prefix, 0) == 0 && entry.path() != fs::path(path)) fs::remove(entry.path());
    }
    return path;
}

void write_scene_variant(const std::string& scene_path, const nlohmann::json& patch, const std::string& out_path) {
    nlohmann::json scene = read_json_file(scene_path);
    const fs::path dir = fs::path(scene_path).parent_path();
    nlohmann::json& env = scene["environment"];
    if (env.contains("equirect")) env["equirect"] = fs::absolute(dir / env["equirect"].get<std::string>()).lexically_normal().string();
    if (env.contains("faces"))
        for (auto& face : env["faces"]) face = fs::absolute(dir / face.get<std::string>()).lexically_normal().string();
    scene.merge_patch(patch);
    write_file(out_path, scene.dump(2));
}

void render_raster(const std::string& scene_path, const std::vector<std::string>& raster_args, const std::string& out) {
    std::vector<std::string> args{"raster", "--scene", scene_path, "-o", out};
    args.insert(args.end(), raster_args.begin(), raster_args.end());
    run_or_throw(args);
}

}  // namespace glassbench::test
