#include "run_cli.h"

#include <cstdio>
#include <new>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "command_list.h"
#include "glassbench/core/error.h"

namespace glassbench::app {

std::unique_ptr<CLI::App> make_root_app(const std::vector<std::pair<std::string, AddCommand>>& commands,
                                        const std::function<void(CLI::App&, const char*, const char*)>& add_other) {
    auto app = std::make_unique<CLI::App>(
        "glassbench: how wrong is environment-mapped glass, where, and what does being right cost?");
    app->require_subcommand(1);
    app->failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()) + "\n"; });
    for (const CommandInfo& c : command_list()) {
        bool added = false;
        for (const auto& [name, add] : commands)
            if (name == c.name) {
                add(*app);
                added = true;
            }
        if (!added) add_other(*app, c.name, c.description);
    }
    return app;
}

int run_cli(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        fmt::print(stderr, "glassbench: usage error: {} (see glassbench --help)\n", printable_message(e.what()));
        return static_cast<int>(ExitCode::usage);
    } catch (const Error& e) {
        fmt::print(stderr, "glassbench: error: {}\n", e.what());
        return static_cast<int>(e.code());
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "glassbench: error: out of memory\n");
        return static_cast<int>(ExitCode::internal);
    } catch (const std::exception& e) {
        fmt::print(stderr, "glassbench: internal error: {}\n", printable_message(e.what()));
        return static_cast<int>(ExitCode::internal);
    }
    return static_cast<int>(ExitCode::ok);
}

}  // namespace glassbench::app
