#include "diagnostics.h"

#include <algorithm>
#include <mutex>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"

namespace glassbench::app {

namespace {

Verbosity g_verbosity = Verbosity::normal;

}  // namespace

void set_verbosity(Verbosity v) { g_verbosity = v; }

Verbosity verbosity() { return g_verbosity; }

void note(const std::string& text) {
    if (g_verbosity != Verbosity::quiet) fmt::print(stderr, "glassbench: note: {}\n", text);
}

// Keyed on the file and the text: two different notes about one file are both printed.
void note_once(const std::string& input, const std::string& text) {
    static std::mutex mutex;
    static std::set<std::pair<std::string, std::string>> printed;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!printed.emplace(input, text).second) return;
    }
    note(text);
}

void detail(const std::string& text) {
    if (g_verbosity == Verbosity::verbose) fmt::print(stderr, "glassbench: note: {}\n", text);
}

void warning(const std::string& text) { fmt::print(stderr, "glassbench: warning: {}\n", text); }

std::FILE* result_stream(const std::vector<std::string>& outputs) {
    return std::any_of(outputs.begin(), outputs.end(), is_standard_output) ? stderr : stdout;
}

}  // namespace glassbench::app
