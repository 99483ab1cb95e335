// Strict JSON reading shared by every file format glassbench accepts (scenes, bounds, sweeps):
// size and nesting limits, and a field reader that names the JSON path in every error and rejects
// unknown keys. Depends on nlohmann-json.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <glm/vec3.hpp>

namespace glassbench {

struct JsonLimits {
    std::size_t max_bytes = 16u << 20;  // larger files are rejected before parsing
    int max_depth = 64;                 // deeper nesting is rejected before parsing
};

// Reads and parses a JSON file; throws InputError "path: problem" (missing, a directory, empty,
// too large, too deep, malformed with line and column).
nlohmann::json read_json_file(const std::string& path, const JsonLimits& limits = {});

// Parses JSON text read from elsewhere (standard input) under the same rules; `source` names it.
nlohmann::json parse_json_text(const std::string& text, const std::string& source, const JsonLimits& limits = {});

// Reads the fields of one JSON object, building error messages "source: a.b.c: problem".
// Call finish() after reading every known field: it rejects the keys that were not read.
class JsonReader {
public:
    JsonReader(const nlohmann::json& object, std::string source, std::string path);

    bool has(const std::string& key) const;
    double number(const std::string& key, double fallback) const;
    // A number that must satisfy `ok`; `rule` is the message, e.g. "must be > 0".
    double number(const std::string& key, double fallback, const std::function<bool(double)>& ok,
                  const std::string& rule) const;
    long long integer(const std::string& key, long long fallback, long long lo, long long hi) const;
    bool boolean(const std::string& key, bool fallback) const;
    std::string string(const std::string& key, const std::string& fallback) const;
    // A string that must be one of `choices`.
    std::string choice(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& choices) const;
    glm::dvec3 vec3(const std::string& key, const glm::dvec3& fallback) const;
    JsonReader object(const std::string& key) const;  // a nested object (empty if absent)
    const nlohmann::json& raw(const std::string& key) const;
    std::string path_of(const std::string& key) const;

    // Throws InputError "source: path.key: <problem>".
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
    void finish() const;

private:
    const nlohmann::json* m_object;
    std::string m_source;
    std::string m_path;
    mutable std::set<std::string> m_read;
};

// Short description of a JSON value for messages: "string \"abc\"", "-1", "array".
std::string describe_json(const nlohmann::json& value);

}  // namespace glassbench
