// Input files, one opener for every reader (JSON files, images, CSV tables): only regular files are
// read, so a FIFO cannot block a run and /dev/zero cannot fill memory; a directory, a device, a
// socket, a missing or empty file is refused with its path named. Depends on the standard library.
#pragma once

#include <cstdint>
#include <string>

namespace glassbench {

// Throws InputError "path: problem" unless `path` (after symbolic links) is a readable, non-empty
// regular file. `kind` names what was expected ("an image", "a JSON file"). Returns its size in bytes.
std::uint64_t check_input_file(const std::string& path, const std::string& kind);

// The bytes of the regular file at `path` (check_input_file's rules), refused before reading if
// larger than `max_bytes`.
std::string read_input_file(const std::string& path, const std::string& kind, std::uint64_t max_bytes);

// The bytes of standard input (an input given as "-"), read to its end; throws InputError "-: problem"
// if it is a terminal (reading would wait for typing), empty, or larger than `max_bytes`.
std::string read_standard_input(const std::string& kind, std::uint64_t max_bytes);

// FNV-1a (64-bit) of the regular file's bytes, read in blocks: what a cache keyed on a file's
// contents needs (a replaced file with the same name and size gets a new key).
std::uint64_t hash_input_file(const std::string& path, const std::string& kind);

}  // namespace glassbench
