// What glassbench and glassbench-full share around their commands: the root CLI11 app, and running
// it with every error turned into one line on stderr and its exit code (core/error.h).
// Depends on CLI11.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace glassbench::app {

using AddCommand = void (*)(CLI::App& root);

// The root app with the commands of command_list(), in its order: those found in `commands` are
// added by their function; any other is added by `add_other(root, name, description)`.
std::unique_ptr<CLI::App> make_root_app(const std::vector<std::pair<std::string, AddCommand>>& commands,
                                        const std::function<void(CLI::App&, const char*, const char*)>& add_other);

// Parses and runs; returns the process exit code.
int run_cli(CLI::App& app, int argc, char** argv);

}  // namespace glassbench::app
