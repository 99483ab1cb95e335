// `glassbench env`: converts a scene's environment to six cube faces and/or an equirect image,
// exactly the texels the raster samples, and measures the cube map's resampling error against the
// source the reference samples.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app_common.h"
#include "command_list.h"
#include "commands.h"
#include "output_options.h"
#include "scene_options.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/core/memory_budget.h"
#include "glassbench/scene/camera.h"

namespace glassbench::app {

namespace {

struct EnvOptions {
    SceneCli scene;
    std::string faces;     // e.g. out/env.exr -> out/env_px.exr ... out/env_nz.exr
    std::string equirect;  // e.g. out/env_equirect.exr
    std::string json;      // resampling report
    bool error = false;    // print the resampling error on stdout
    int width = 2048;
    int directions = 1 << 20;
    ImageOutputCli out;    // --exposure/--tonemap of PNG/JPEG exports, --half/--compression of EXR
};

std::string face_path(const std::string& pattern, const char* suffix) {
    const auto dot = pattern.find_last_of('.');
    const auto slash = pattern.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        throw InputError("--faces " + pattern + ": needs a file extension (.exr, .hdr or .png)");
    return pattern.substr(0, dot) + "_" + suffix + pattern.substr(dot);
}

const char* kind_name(EnvironmentKind kind) {
    switch (kind) {
    case EnvironmentKind::equirect: return "equirect";
    case EnvironmentKind::faces: return "faces";
    case EnvironmentKind::procedural: return "procedural";
    default: return "constant";
    }
}

nlohmann::ordered_json error_json(const ResamplingError& e) {
    return {{"directions", e.directions}, {"mean", e.mean}, {"p99", e.p99}, {"max", e.max}, {"max_relative", e.max_relative}};
}

// The resampling report: what the cube map is, what it costs, and how far it is from the source
// over the whole sphere and over the scene camera's background pixels.
nlohmann::ordered_json resampling_report(const Scene& scene, const Environment& env, int directions) {
    const ResamplingError sphere = resampling_error(env, static_cast<std::size_t>(directions));
    const ResamplingError view = resampling_error(env, background_directions(scene));
    return {{"scene", scene.source},
            {"environment", {{"kind", kind_name(env.kind())},
                             {"face_size", env.face_size()},
                             {"face_size_rule", scene.environment.face_size == 0 ? "automatic" : "scene"},
                             {"cube_bytes", env.cube_bytes()},
                             {"source_bytes", env.source_bytes()}}},
            {"resampling_error", {{"sphere", error_json(sphere)}, {"view_background", error_json(view)}}}};
}

void print_report(std::FILE* out, const nlohmann::ordered_json& r) {
    const auto& e = r["environment"];
    fmt::print(out, "environment: {}, cube face size {} ({}), cube {:.1f} MB, source {:.1f} MB\n", e["kind"].get<std::string>(),
               e["face_size"].get<int>(), e["face_size_rule"].get<std::string>(), e["cube_bytes"].get<double>() / 1e6,
               e["source_bytes"].get<double>() / 1e6);
    for (const char* where : {"sphere", "view_background"}) {
        const auto& x = r["resampling_error"][where];
        fmt::print(out, "resampling error over {} ({} directions): mean {:.3g}, p99 {:.3g}, max {:.3g}, max relative {:.3g}\n", where,
                   x["directions"].get<std::size_t>(), x["mean"].get<double>(), x["p99"].get<double>(),
                   x["max"].get<double>(), x["max_relative"].get<double>());
    }
}

void run_env(const EnvOptions& o) {
    if (o.faces.empty() && o.equirect.empty() && o.json.empty() && !o.error)
        throw InputError("env: give --faces, --equirect, --error and/or --json");
    if (!o.json.empty()) check_output_path(o.json);
    if (o.width < 2 || o.width > 32768) throw InputError(fmt::format("--width: must be in [2, 32768], got {}", o.width));
    if (!o.faces.empty())
        for (const char* s : face_suffixes()) check_image_output_path(face_path(o.faces, s));
    // The encoding of each export, checked against its format before any work (exit 3).
    const ImageWriteOptions face_write = o.faces.empty() ? ImageWriteOptions{} : image_write_options(o.out, face_path(o.faces, "px"));
    const ImageWriteOptions equirect_write = o.equirect.empty() ? ImageWriteOptions{} : image_write_options(o.out, o.equirect);
    if (!o.equirect.empty()) {
        check_image_output_path(o.equirect);
        check_memory_budget(static_cast<std::uint64_t>(o.width) * (o.width / 2), 3 * sizeof(float),
                            fmt::format("--equirect: an export of {}x{} pixels", o.width, o.width / 2));
    }
    const Scene scene = load_scene_cli(o.scene);
    const Environment env = load_environment_noted(scene);
    build_cube_shown(env);
    // Every output is staged before any lands, so a failure leaves none of them.
    OutputBatch batch;
    std::vector<std::string> written;
    const auto progress = progress_bar("writing");
    const int outputs = (o.faces.empty() ? 0 : 6) + (o.equirect.empty() ? 0 : 1);
    if (!o.faces.empty()) {
        const auto faces = cube_to_face_images(env.cube());
        for (int f = 0; f < 6; ++f) {
            written.push_back(face_path(o.faces, face_suffixes()[f]));
            require_finite(faces[f], "env: face " + written.back());
            stage_image(batch, written.back(), faces[f], face_write.display, face_write.exr);
            if (progress) progress(static_cast<int>(written.size()), outputs);
        }
    }
    if (!o.equirect.empty()) {
        const Image equirect = cube_to_equirect(env.cube(), o.width);
        require_finite(equirect, "env: equirect " + o.equirect);
        stage_image(batch, o.equirect, equirect, equirect_write.display, equirect_write.exr);
        written.push_back(o.equirect);
        if (progress) progress(outputs, outputs);
    }
    // The report is computed before anything lands and staged with the images.
    nlohmann::ordered_json report;
    if (!o.json.empty() || o.error) report = resampling_report(scene, env, o.directions);
    if (!o.json.empty()) batch.add_text(o.json, report.dump(2) + "\n");
    batch.commit();
    std::FILE* out = result_stream({o.json});
    for (const auto& path : written) fmt::print(out, "{}\n", path);
    if (o.error) print_report(out, report);
    if (!o.json.empty() && !is_standard_output(o.json)) fmt::print(out, "{}\n", o.json);
}

}  // namespace

void add_env_command(CLI::App& root) {
    auto o = std::make_shared<EnvOptions>();
    CLI::App* cmd = root.add_subcommand("env", command_description("env"));
    add_scene_options(cmd, o->scene, "Scene file (JSON)");
    cmd->add_option("--faces", o->faces, "Write six faces: PATH.ext becomes PATH_px.ext ... PATH_nz.ext");
    cmd->add_option("--equirect", o->equirect, "Write the cube map resampled to an equirect image");
    cmd->add_option("--width", o->width, "Width of the equirect export, pixels (height = width/2)");
    cmd->add_flag("--error", o->error, "Print the cube map's resampling error against the source on stdout");
    cmd->add_option("--json", o->json, "Write the resampling report (face size, memory, error) as JSON (- for stdout)");
    cmd->add_option("--directions", o->directions, "Directions over the sphere for the error, [1024, 2^26]")
        ->check(CLI::Range(1024, 1 << 26));
    add_image_output_options(cmd, o->out);
    cmd->callback([o] { run_env(*o); });
}

}  // namespace glassbench::app
