// Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp): hands the fuzzer's bytes to file-based
// loaders and enforces the error contract. A target either succeeds or throws glassbench::Error
// with a non-empty one-line message; anything else (another exception, a crash) is a finding.
// Depends on the standard library and glassbench/core/error.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "glassbench/core/error.h"

namespace glassbench::fuzz {

// Writes the bytes to this process's scratch file with the given extension (".json", ".exr", ...)
// and returns its path; the file is rewritten on every call.
std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension);

// The extension an image loader should see: chosen by the file's magic bytes (OpenEXR, PNG,
// Radiance HDR, TIFF, JPEG: every format glassbench reads), ".exr" otherwise, so that seeds and their mutations reach the intended reader.
std::string image_extension(const std::uint8_t* data, std::size_t size);

// Reports a finding on stderr and aborts, which libFuzzer records as a crash.
[[noreturn]] void finding(const std::string& what, const std::string& detail);

// Runs `body`; returns if it succeeded or threw glassbench::Error with a one-line message, and
// reports a finding on any other exception or on an empty or multi-line message.
template <typename Body>
void expect_clean_error(Body&& body) {
    try {
        body();
    } catch (const Error& e) {
        const std::string m = e.what();
        if (m.empty() || m.find('\n') != std::string::npos) finding("glassbench::Error message is not one line", m);
    } catch (const std::exception& e) {
        finding("an exception that is not a glassbench::Error escaped", e.what());
    }
}

}  // namespace glassbench::fuzz
