// What every command prints on stderr besides its errors: notes (what a run did to its inputs),
// details shown only with --verbose, and warnings; the global --quiet and --verbose flags decide
// which appear. Also where a command's usual stdout lines go when an output takes stdout.
// Shared by both programs (the front links it for check and compare). Depends on fmt only.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace glassbench::app {

enum class Verbosity { quiet, normal, verbose };

// Set once by the root app from --quiet / --verbose, before any command runs.
void set_verbosity(Verbosity v);
Verbosity verbosity();

// "glassbench: note: <text>" on stderr, unless --quiet.
void note(const std::string& text);
// As note(), but printed once per input file however many times the run uses it (a sweep loads
// one environment for many points); `input` names the file the note is about.
void note_once(const std::string& input, const std::string& text);
// "glassbench: note: <text>" only with --verbose.
void detail(const std::string& text);
// "glassbench: warning: <text>", always (a warning says a result may mislead).
void warning(const std::string& text);

// stderr if any of `outputs` is standard output ("-"), else stdout: the stream for a command's
// usual result lines, so that stdout then holds only the requested output.
std::FILE* result_stream(const std::vector<std::string>& outputs);

}  // namespace glassbench::app
