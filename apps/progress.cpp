#include "progress.h"

#include <cstdio>

#include <fmt/format.h>
#include <unistd.h>

#include "diagnostics.h"

namespace glassbench::app {

std::function<void(int, int)> progress_bar(const std::string& label) {
    if (!isatty(STDERR_FILENO) || verbosity() == Verbosity::quiet) return {};
    return [label, shown = -1](int done, int total) mutable {
        const int percent = total > 0 ? done * 100 / total : 100;
        if (percent == shown) return;
        shown = percent;
        const int filled = percent * 30 / 100;
        fmt::print(stderr, "\r{} [{:<30}] {:3d}%{}", label, std::string(filled, '#'), percent, done >= total ? "\n" : "");
        std::fflush(stderr);
    };
}

}  // namespace glassbench::app
