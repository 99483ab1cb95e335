// `glassbench version` (and `glassbench --version`): glassbench's version and git description, and
// the versions of the libraries whose behaviour decides the pixels: Embree and OpenImageIO as built
// against, Mesa as the OSMesa context reports it (llvmpipe's rasterisation and LLVM version
// change raster images, so a bug report needs it). Run by glassbench-full, which links them.
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "build_info.h"
#include "command_list.h"
#include "commands.h"
#include "glassbench/core/error.h"
#include "glassbench/raster/raster.h"

namespace glassbench::app {

namespace {

void run_version() {
    std::string mesa;
    try {
        mesa = opengl_version();
    } catch (const BackendError& e) {
        mesa = std::string("unavailable: ") + e.what();
    }
    fmt::print("glassbench {} (git {})\n", GLASSBENCH_BUILD_VERSION, GLASSBENCH_GIT_DESCRIBE);
    fmt::print("Embree {}\n", GLASSBENCH_BUILD_EMBREE_VERSION);
    fmt::print("OpenImageIO {}\n", GLASSBENCH_BUILD_OIIO_VERSION);
    fmt::print("OpenGL {}\n", mesa);
}

}  // namespace

void add_version_command(CLI::App& root) {
    CLI::App* cmd = root.add_subcommand("version", command_description("version"));
    cmd->callback(run_version);
}

}  // namespace glassbench::app
