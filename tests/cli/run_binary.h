// Test helper: runs the real glassbench binary with arguments and captures its exit code, stdout
// and stderr, so CLI tests check exactly what a user sees. Depends on POSIX.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace glassbench::test {

struct RunResult {
    int exit_code = -1;   // the process's exit status, or 128 + signal if it was killed
    std::string out;      // everything written to stdout
    std::string err;      // everything written to stderr
};

// Changes to the child's environment over this process's: a variable set to a value, or unset (nullopt).
using EnvironmentChanges = std::vector<std::pair<std::string, std::optional<std::string>>>;

// Runs GLASSBENCH_BINARY (or `binary`, an absolute path) with `args`, in the current directory, no
// shell involved. Standard input is /dev/null unless `stdin_path` names a file to read it from
// (--scene -); the environment is this process's with `env` applied.
RunResult run_glassbench(const std::vector<std::string>& args, const std::string& stdin_path = "/dev/null",
                         const EnvironmentChanges& env = {});
RunResult run_program(const std::string& binary, const std::vector<std::string>& args,
                      const std::string& stdin_path = "/dev/null", const EnvironmentChanges& env = {});

// As run_glassbench, with stderr a pseudo-terminal (what a user at a terminal sees there: progress
// bars, in the terminal's line endings "\r\n"); stdout stays a file, captured in `out`.
RunResult run_glassbench_on_terminal(const std::vector<std::string>& args);

// A fresh empty directory under the system temp dir, removed by the caller (or left for debugging).
std::string make_temp_dir(const std::string& tag);

// Writes text to a file (creating it), for test inputs.
void write_file(const std::string& path, const std::string& text);

// The whole content of a file (empty if it cannot be read), for checking outputs.
std::string read_file(const std::string& path);

}  // namespace glassbench::test
