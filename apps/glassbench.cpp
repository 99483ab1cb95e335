// glassbench: renders a glass or chrome sphere under a distant environment two ways and measures
// how far the real-time approximation is from the ground truth. This program runs --help, check
// and compare itself, linked without the renderers, so that they start in milliseconds; a command
// line naming any other command is handed, unchanged, to glassbench-full beside this program,
// which maps OSMesa/LLVM, Embree and the experiments (docs/cli.md, start-up time).
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include "command_list.h"
#include "commands.h"
#include "glassbench/core/error.h"
#include "run_cli.h"

namespace {

using glassbench::app::command_list;

// The command a command line names: its first argument that is not an option (the root app takes
// no positional argument and no option with a value), "version" for --version, or nullptr.
const char* named_command(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--") == 0) return nullptr;
        if (std::strcmp(argv[i], "--version") == 0) return "version";  // printed by glassbench-full
        if (argv[i][0] == '-') continue;
        for (const auto& c : command_list())
            if (std::strcmp(argv[i], c.name) == 0) return c.name;
        return nullptr;
    }
    return nullptr;
}

// Runs glassbench-full from this program's directory with the same arguments (argv[0] included,
// so usage lines read the same); returns only if that fails.
int hand_over(char** argv) {
    char self[PATH_MAX] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    std::string full = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string();
    full = full.substr(0, full.rfind('/') + 1) + "glassbench-full";
    execv(full.c_str(), argv);
    fmt::print(stderr, "glassbench: error: cannot run {}: {}\n", full, std::strerror(errno));
    return static_cast<int>(glassbench::ExitCode::internal);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace glassbench::app;
    const std::vector<std::pair<std::string, AddCommand>> here{{"check", add_check_command},
                                                               {"compare", add_compare_command}};
    const char* command = named_command(argc, argv);
    if (command && std::none_of(here.begin(), here.end(), [&](const auto& c) { return c.first == command; }))
        return hand_over(argv);
    // The other commands are listed for --help; a line that reaches one is handed over all the same.
    const auto app = make_root_app(here,
                                   [argv](CLI::App& root, const char* name, const char* description) {
                                       root.add_subcommand(name, description)->prefix_command()->callback(
                                           [argv] { std::exit(hand_over(argv)); });
                                   });
    return run_cli(*app, argc, argv);
}
