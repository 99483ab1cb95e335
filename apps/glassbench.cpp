// glassbench: renders a glass or chrome sphere under a distant environment two ways and measures
// how far the real-time approximation is from the ground truth. This file only dispatches.
#include <cstdio>
#include <new>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.h"
#include "glassbench/core/error.h"

int main(int argc, char** argv) {
    using glassbench::ExitCode;
    CLI::App app{"glassbench: how wrong is environment-mapped glass, where, and what does being right cost?"};
    app.require_subcommand(1);
    app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()) + "\n"; });
    glassbench::app::add_env_command(app);
    glassbench::app::add_raster_command(app);
    glassbench::app::add_compare_command(app);
    glassbench::app::add_reference_command(app);
    glassbench::app::add_check_command(app);
    glassbench::app::add_report_command(app);
    glassbench::app::add_sweep_command(app);
    glassbench::app::add_budget_command(app);
    glassbench::app::add_fit_command(app);
    glassbench::app::add_stability_command(app);
    glassbench::app::add_live_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        fmt::print(stderr, "glassbench: usage error: {} (see glassbench --help)\n", glassbench::printable_message(e.what()));
        return static_cast<int>(ExitCode::usage);
    } catch (const glassbench::Error& e) {
        fmt::print(stderr, "glassbench: error: {}\n", e.what());
        return static_cast<int>(e.code());
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "glassbench: error: out of memory\n");
        return static_cast<int>(ExitCode::internal);
    } catch (const std::exception& e) {
        fmt::print(stderr, "glassbench: internal error: {}\n", glassbench::printable_message(e.what()));
        return static_cast<int>(ExitCode::internal);
    }
    return static_cast<int>(ExitCode::ok);
}
