// Atomic output files: write to a temporary file in the target's directory, then rename, so a
// failed run never leaves a half-written output behind. Depends on the standard library only.
#pragma once

#include <functional>
#include <string>

namespace glassbench {

// Throws OutputError if the directory of `path` does not exist, is not a directory or is not
// writable, or if `path` itself is a directory. Call before doing expensive work.
void check_output_path(const std::string& path);

// A temporary path beside `path` with the same extension (so format-by-extension still works).
std::string temporary_path_for(const std::string& path);

// Calls write(tmp) and renames tmp onto path; removes tmp and rethrows if write throws.
void write_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// Writes a text file atomically.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace glassbench
