#include "programs.h"

#include <algorithm>

#include <fmt/format.h>

#include "glassbench/error.h"
#include "glassbench/raster.h"

namespace glassbench {

const std::vector<std::string>& raster_methods() {
    static const std::vector<std::string> names = {"background", "normal", "reflect", "refract", "fresnel",
                                                   "dispersion", "fresnel-exact", "sphere-exact"};
    return names;
}

void check_raster_method(const std::string& method, const std::string& where) {
    const auto& names = raster_methods();
    if (std::find(names.begin(), names.end(), method) == names.end())
        throw InputError(fmt::format("{}: unknown raster method \"{}\" (valid: {})", where, method, fmt::join(names, ", ")));
}

ShaderProgramSource raster_program_source_es300(const Scene& scene) {
    using namespace raster_detail;
    if (scene.raster.method == "background")
        return {assemble(background_vertex(ShaderTarget::es300)), assemble(background_fragment(ShaderTarget::es300))};
    return {assemble(sphere_vertex(ShaderTarget::es300)), assemble(sphere_fragment(scene, ShaderTarget::es300))};
}

}  // namespace glassbench

namespace glassbench::raster_detail {

namespace {

StageSource stage(ShaderTarget target, std::string defines, std::vector<std::string> files) {
    return StageSource{target == ShaderTarget::gl45 ? "prelude_gl45.glsl" : "prelude_es300.glsl", std::move(defines),
                       std::move(files)};
}

std::string defines(const Scene& scene) {
    std::string d;
    const auto add = [&](bool on, const char* name) { if (on) d += fmt::format("#define {}\n", name); };
    add(scene.material.normal_map.enabled(), "GB_NORMAL_MAP");
    add(scene.raster.geometry == GeometryMode::analytic, "GB_ANALYTIC");
    add(scene.raster.guard_tir, "GB_GUARD_TIR");
    add(scene.material.dispersion.has_value(), "GB_DISPERSION");
    add(scene.material.polarization == Polarization::average, "GB_POLARIZATION_AVERAGE");
    return d;
}

}  // namespace

StageSource background_vertex(ShaderTarget target) { return stage(target, "", {"background.vert"}); }

StageSource background_fragment(ShaderTarget target) { return stage(target, "", {"background.frag"}); }

StageSource sphere_vertex(ShaderTarget target) { return stage(target, "", {"sphere.vert"}); }

StageSource sphere_fragment(const Scene& scene, ShaderTarget target) {
    check_raster_method(scene.raster.method, "raster.method");
    if (scene.raster.method == "background") throw Error("raster: the background method has no sphere program");
    std::string method = "method_" + scene.raster.method + ".glsl";
    std::replace(method.begin(), method.end(), '-', '_');
    return stage(target, defines(scene),
                 {"sphere_common.glsl", "normal_map.glsl", "fresnel.glsl", "surface.glsl", method, "sphere_main.glsl"});
}

}  // namespace glassbench::raster_detail
