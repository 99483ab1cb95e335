// `glassbench env`: converts a scene's environment to six cube faces and/or an equirect image,
// exactly the texels both renderers sample.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app_common.h"
#include "commands.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/core/memory_budget.h"
#include "glassbench/scene/scene_file.h"

namespace glassbench::app {

namespace {

struct EnvOptions {
    std::string scene;
    std::string faces;     // e.g. out/env.exr -> out/env_px.exr ... out/env_nz.exr
    std::string equirect;  // e.g. out/env_equirect.exr
    int width = 2048;
};

std::string face_path(const std::string& pattern, const char* suffix) {
    const auto dot = pattern.find_last_of('.');
    const auto slash = pattern.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        throw InputError("--faces " + pattern + ": needs a file extension (.exr, .hdr or .png)");
    return pattern.substr(0, dot) + "_" + suffix + pattern.substr(dot);
}

void run_env(const EnvOptions& o) {
    if (o.faces.empty() && o.equirect.empty()) throw InputError("env: give --faces and/or --equirect");
    if (o.width < 2 || o.width > 32768) throw InputError(fmt::format("--width: must be in [2, 32768], got {}", o.width));
    if (!o.faces.empty())
        for (const char* s : face_suffixes()) check_image_output_path(face_path(o.faces, s));
    if (!o.equirect.empty()) {
        check_image_output_path(o.equirect);
        check_memory_budget(static_cast<std::uint64_t>(o.width) * (o.width / 2), 3 * sizeof(float),
                            fmt::format("--equirect: an export of {}x{} pixels", o.width, o.width / 2));
    }
    const Scene scene = load_scene(o.scene);
    const Environment env = load_environment_noted(scene);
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
            stage_image(batch, written.back(), faces[f]);
            if (progress) progress(static_cast<int>(written.size()), outputs);
        }
    }
    if (!o.equirect.empty()) {
        const Image equirect = cube_to_equirect(env.cube(), o.width);
        require_finite(equirect, "env: equirect " + o.equirect);
        stage_image(batch, o.equirect, equirect);
        written.push_back(o.equirect);
        if (progress) progress(outputs, outputs);
    }
    batch.commit();
    for (const auto& path : written) fmt::print("{}\n", path);
}

}  // namespace

void add_env_command(CLI::App& root) {
    auto o = std::make_shared<EnvOptions>();
    CLI::App* cmd = root.add_subcommand("env", "Export a scene's environment as cube faces and/or an equirect image");
    cmd->add_option("--scene", o->scene, "Scene file (JSON)")->required();
    cmd->add_option("--faces", o->faces, "Write six faces: PATH.ext becomes PATH_px.ext ... PATH_nz.ext");
    cmd->add_option("--equirect", o->equirect, "Write the cube map resampled to an equirect image");
    cmd->add_option("--width", o->width, "Width of the equirect export, pixels (height = width/2)");
    cmd->callback([o] { run_env(*o); });
}

}  // namespace glassbench::app
