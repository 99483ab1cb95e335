// Errors: the exception types every glassbench library throws, and the exit codes apps map them to.
// Library code never prints or exits; it throws one of these with the input and the problem named.
// Depends on the standard library only.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace glassbench {

// Process exit codes, documented in docs/cli.md. Distinct so scripts and CI can tell them apart.
enum class ExitCode : int {
    ok = 0,          // success, or `check` passed
    check_fail = 1,  // `check`: a fail bound was crossed
    check_warn = 2,  // `check`: a warn bound was crossed (a warning is not a pass)
    usage = 3,       // bad command line
    bad_input = 4,   // an input file or value is missing, unreadable, malformed or out of range
    output = 5,      // an output could not be written
    backend = 6,     // a renderer backend (OSMesa context, Embree device) is unavailable
    internal = 70,   // a bug: an invariant was broken
};

// Messages carry file names and file bytes: a control character would split the one-line error
// and a NUL would cut it short, so each is written as an escape (\n, \0, \x1b). Every Error's
// message goes through this, so no reader has to clean what it quotes.
inline std::string printable_message(const std::string& message) {
    static const char hex[] = "0123456789abcdef";
    std::string out;
    out.reserve(message.size());
    for (const char ch : message) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c != 0x7f) out += ch;
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c == '\r') out += "\\r";
        else if (c == 0) out += "\\0";
        else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
    return out;
}

// Base of every glassbench exception; carries the exit code an app should return.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, ExitCode code = ExitCode::internal)
        : std::runtime_error(printable_message(message)), m_code(code) {}
    ExitCode code() const noexcept { return m_code; }

private:
    ExitCode m_code;
};

// Bad input: the message names the file and/or field ("scene.json: material.ior: must be > 0, got -1").
class InputError : public Error {
public:
    explicit InputError(const std::string& message) : Error(message, ExitCode::bad_input) {}
};

// Several errors of one input, one line each (a shader's compiler log): what() joins them with "; "
// for callers that keep one line; apps print one line per error.
class InputErrors : public InputError {
public:
    explicit InputErrors(std::vector<std::string> lines) : InputError(joined(lines)), m_lines(std::move(lines)) {
        for (auto& line : m_lines) line = printable_message(line);
    }
    const std::vector<std::string>& lines() const noexcept { return m_lines; }

private:
    static std::string joined(const std::vector<std::string>& lines) {
        std::string text;
        for (const auto& line : lines) text += (text.empty() ? "" : "; ") + line;
        return text;
    }
    std::vector<std::string> m_lines;
};

// An output file or directory could not be written.
class OutputError : public Error {
public:
    explicit OutputError(const std::string& message) : Error(message, ExitCode::output) {}
};

// A rendering backend could not be initialised (no OSMesa context, no Embree device, ...).
class BackendError : public Error {
public:
    explicit BackendError(const std::string& message) : Error(message, ExitCode::backend) {}
};

}  // namespace glassbench
