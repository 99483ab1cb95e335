// Scene overrides (--set, --size, --spp) and the scene read from standard input: an override gives
// the scene and the error message the same value written into the file would give.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/scene_overrides.h"

using namespace glassbench;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string write_scene(const std::string& name, const json& doc) {
    const fs::path dir = fs::temp_directory_path() / ("glassbench-overrides-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << doc.dump();
    return path;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Runs f with standard input read from `path`, restoring the process's stdin afterwards.
template <class F>
auto with_stdin(const std::string& path, F f) {
    const int saved = dup(STDIN_FILENO);
    const int fd = open(path.c_str(), O_RDONLY);
    dup2(fd, STDIN_FILENO);
    close(fd);
    struct Restore {
        int saved;
        ~Restore() { dup2(saved, STDIN_FILENO), close(saved); }
    } restore{saved};
    return f();
}

const json base = {{"environment", {{"procedural", "sky"}, {"face_size", 8}}}, {"material", {{"ior", 1.5}}}};

}  // namespace

TEST(SceneOverrides, SetValuesAreTypedAsJsonAndBareWordsAsStrings) {
    EXPECT_EQ(parse_set_override("material.ior=1.6").value, json(1.6));
    EXPECT_EQ(parse_set_override("camera.eye=[0,0,5]").value, json::array({0, 0, 5}));
    EXPECT_EQ(parse_set_override("raster.guard_tir=true").value, json(true));
    EXPECT_EQ(parse_set_override("raster.method=fresnel").value, json("fresnel"));
    EXPECT_EQ(parse_set_override("material.dispersion=null").value, json(nullptr));
    EXPECT_EQ(parse_set_override("a.b=x=y").value, json("x=y")) << "the first '=' ends the path";
    EXPECT_NE(error_of([] { parse_set_override("material..ior=1"); }).find("empty segment"), std::string::npos);
    EXPECT_NE(error_of([] { parse_set_override("=1"); }).find("path before '=' is empty"), std::string::npos);
}

TEST(SceneOverrides, OverriddenSceneEqualsTheSceneWithTheValuesInTheFile) {
    json edited = base;
    edited["material"]["ior"] = 1.6;
    edited["camera"] = {{"eye", {0, 0, 5}}, {"width", 40}, {"height", 30}};
    edited["reference"] = {{"spp", 4}};
    const Scene expected = load_scene(write_scene("edited.json", edited));
    std::vector<SceneOverride> o = size_overrides("40x30");
    o.push_back({"reference.spp", 4, "--spp 4"});
    o.push_back(parse_set_override("material.ior=1.6"));
    o.push_back(parse_set_override("camera.eye=[0,0,5]"));
    const Scene overridden = load_scene(write_scene("base.json", base), o);
    EXPECT_EQ(scene_to_json(overridden), scene_to_json(expected));
}

TEST(SceneOverrides, ABadValueGetsTheMessageOfTheSameValueInTheFile) {
    json bad = base;
    bad["material"]["ior"] = "abc";
    const std::string path = write_scene("same.json", bad);
    const std::string from_file = error_of([&] { load_scene(path); });
    std::ofstream(path) << base.dump();
    const std::string from_set = error_of([&] { load_scene(path, {parse_set_override("material.ior=abc")}); });
    EXPECT_EQ(from_set, from_file);
    EXPECT_NE(from_set.find("material.ior"), std::string::npos) << from_set;
}

TEST(SceneOverrides, ArrayElementsAreIndexedAndLaterOverridesWin) {
    json doc = base;
    apply_scene_overrides(doc, {parse_set_override("camera.eye=[1,2,3]"), parse_set_override("camera.eye.2=9"),
                                parse_set_override("material.ior=2"), parse_set_override("material.ior=1.7")});
    EXPECT_EQ(doc["camera"]["eye"], json::array({1, 2, 9}));
    EXPECT_EQ(doc["material"]["ior"], json(1.7));
}

// With an objects list the top-level material and sphere do not exist: their paths name the
// subject, objects[0], as the one-object tools (sweeps, stability) vary it.
TEST(SceneOverrides, MaterialAndSpherePathsNameTheSubjectOfAnObjectsList) {
    json doc = json::parse(R"({"objects": [{"shape": "sphere", "material": {"ior": 1.5}}, {"shape": "sphere", "center": [3, 0, 0]}]})");
    apply_scene_overrides(doc, {parse_set_override("material.ior=1.7"), parse_set_override("sphere.radius=0.5"),
                                parse_set_override("objects.1.material.kind=mirror")});
    EXPECT_EQ(doc["objects"][0]["material"]["ior"], json(1.7));
    EXPECT_EQ(doc["objects"][0]["radius"], json(0.5));
    EXPECT_EQ(doc["objects"][1]["material"]["kind"], json("mirror"));
    EXPECT_FALSE(doc.contains("material"));
    EXPECT_FALSE(doc.contains("sphere"));
}

TEST(SceneOverrides, SizeIsWidthByHeightOrSquare) {
    const auto square = size_overrides("64");
    ASSERT_EQ(square.size(), 2u);
    EXPECT_EQ(square[0].value, json(64));
    EXPECT_EQ(square[1].value, json(64));
    EXPECT_EQ(size_overrides("640x480")[1].value, json(480));
    for (const char* bad : {"", "x", "64x", "x48", "-4", "6.5x4", "64x48x2"})
        EXPECT_NE(error_of([bad] { size_overrides(bad); }).find("expected WIDTHxHEIGHT"), std::string::npos) << bad;
}

TEST(SceneOverrides, StdinSceneResolvesRelativePathsAgainstTheWorkingDirectory) {
    json doc = base;
    doc["environment"] = {{"equirect", "envs/sky.exr"}};
    const std::string path = write_scene("stdin.json", doc);
    const Scene scene = with_stdin(path, [] { return load_scene("-"); });
    EXPECT_EQ(scene.source, "stdin");
    EXPECT_EQ(resolve_path(scene, scene.environment.equirect), "envs/sky.exr")
        << "relative to the working directory, not to /dev or the file the shell redirected";
}

TEST(SceneOverrides, StdinErrorsNameStdin) {
    json bad = base;
    bad["material"]["ior"] = -1;
    const std::string path = write_scene("stdin-bad.json", bad);
    const std::string message = error_of([&] { with_stdin(path, [] { return load_scene("-"); }); });
    EXPECT_EQ(message.rfind("stdin: material.ior:", 0), 0u) << message;
    EXPECT_EQ(error_of([] { with_stdin("/dev/null", [] { return load_scene("-"); }); }).rfind("-: standard input is empty", 0), 0u);
}
