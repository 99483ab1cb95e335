#include "glassbench/core/json_file.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"

namespace glassbench {

namespace {

// Nesting depth of a JSON text, counting brackets outside strings; done before parsing so that a
// hostile file cannot exhaust memory or stack in the parser.
int nesting_depth(const std::string& text) {
    int depth = 0, max_depth = 0;
    bool in_string = false, escaped = false;
    for (char c : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            max_depth = std::max(max_depth, ++depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return max_depth;
}

std::string line_column(const std::string& text, std::size_t byte) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    return fmt::format("line {}, column {}", line, col);
}

}  // namespace

namespace {

// The objects and arrays being parsed, innermost last: a key already in its object is refused
// (nlohmann keeps the last copy silently, so a duplicated "ior" would hide the first), named by
// its JSON path ("bounds[0].fail_above").
class DuplicateKeyCheck {
public:
    explicit DuplicateKeyCheck(std::string path) : m_path(std::move(path)) {}
    bool operator()(int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        if (event == Event::object_start || event == Event::array_start) {
            m_frames.emplace_back();
            m_frames.back().array = event == Event::array_start;
        }
        if (event == Event::object_end || event == Event::array_end) m_frames.pop_back();
        if (event == Event::key) {
            Frame& object = m_frames.back();
            object.current = parsed.get<std::string>();
            if (!object.keys.insert(object.current).second)
                throw InputError(m_path + ": " + where() + ": duplicate key (each key may appear once in an object)");
        }
        // A finished element moves its array on to the next index.
        if ((event == Event::value || event == Event::object_end || event == Event::array_end) && !m_frames.empty() &&
            m_frames.back().array)
            ++m_frames.back().index;
        return true;
    }

private:
    struct Frame {
        bool array = false;
        std::size_t index = 0;       // arrays: the element being parsed
        std::set<std::string> keys;  // objects: the keys seen
        std::string current;         // objects: the key being parsed
    };
    std::string where() const {
        std::string w;
        for (const auto& f : m_frames) w += f.array ? "[" + std::to_string(f.index) + "]" : (w.empty() ? "" : ".") + f.current;
        return w;
    }
    std::string m_path;
    std::vector<Frame> m_frames;
};

}  // namespace

nlohmann::json read_json_file(const std::string& path, const JsonLimits& limits) {
    return parse_json_text(read_input_file(path, "a JSON file", limits.max_bytes), path, limits);
}

nlohmann::json parse_json_text(const std::string& text, const std::string& path, const JsonLimits& limits) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": file is empty");
    if (nesting_depth(text) > limits.max_depth)
        throw InputError(fmt::format("{}: JSON nested deeper than {} levels", path, limits.max_depth));
    try {
        return nlohmann::json::parse(text, DuplicateKeyCheck(path));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(fmt::format("{}: malformed JSON at {}", path, line_column(text, e.byte > 0 ? e.byte - 1 : 0)));
    } catch (const nlohmann::json::out_of_range& e) {
        // A number literal beyond the double range (1e400) is a bad file, not an internal error.
        const std::string what = e.what();
        throw InputError(path + ": malformed JSON: " + what.substr(what.find(']') + 2));
    }
}

std::string describe_json(const nlohmann::json& v) {
    if (v.is_string()) {
        std::string s = v.get<std::string>();
        if (s.size() > 40) s = s.substr(0, 37) + "...";
        return "string \"" + s + "\"";
    }
    if (v.is_number() || v.is_boolean() || v.is_null()) return v.dump();
    return v.is_array() ? "an array" : "an object";
}

JsonReader::JsonReader(const nlohmann::json& object, std::string source, std::string path)
    : m_object(&object), m_source(std::move(source)), m_path(std::move(path)) {
    if (!object.is_object()) {
        const std::string where = m_path.empty() ? "top level" : m_path;
        throw InputError(m_source + ": " + where + ": expected an object, got " + describe_json(object));
    }
}

std::string JsonReader::path_of(const std::string& key) const {
    if (key.empty()) return m_path.empty() ? "top level" : m_path;
    return m_path.empty() ? key : m_path + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& problem) const {
    throw InputError(m_source + ": " + path_of(key) + ": " + problem);
}

bool JsonReader::has(const std::string& key) const { return m_object->contains(key); }

const nlohmann::json& JsonReader::raw(const std::string& key) const {
    m_read.insert(key);
    return m_object->at(key);
}

double JsonReader::number(const std::string& key, double fallback) const {
    if (!has(key)) return fallback;
    const auto& v = raw(key);
    if (!v.is_number()) fail(key, "expected a number, got " + describe_json(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
}

double JsonReader::number(const std::string& key, double fallback, const std::function<bool(double)>& ok,
                          const std::string& rule) const {
    const double d = number(key, fallback);
    if (has(key) && !ok(d)) fail(key, fmt::format("{}, got {}", rule, raw(key).dump()));
    return d;
}

long long JsonReader::integer(const std::string& key, long long fallback, long long lo, long long hi) const {
    if (!has(key)) return fallback;
    const auto& v = raw(key);
    if (!v.is_number_integer()) {
        if (v.is_number_float()) {
            const double d = v.get<double>();
            if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15) {
                const auto i = static_cast<long long>(d);
                if (i < lo || i > hi) fail(key, fmt::format("must be in [{}, {}], got {}", lo, hi, v.dump()));
                return i;
            }
        }
        fail(key, "expected an integer, got " + describe_json(v));
    }
    const bool negative = v.is_number_integer() && !v.is_number_unsigned() && v.get<long long>() < 0;
    if (!negative && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
        fail(key, fmt::format("must be in [{}, {}], got {}", lo, hi, v.dump()));
    const long long i = v.get<long long>();
    if (i < lo || i > hi) fail(key, fmt::format("must be in [{}, {}], got {}", lo, hi, i));
    return i;
}

bool JsonReader::boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = raw(key);
    if (!v.is_boolean()) fail(key, "expected true or false, got " + describe_json(v));
    return v.get<bool>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    const auto& v = raw(key);
    if (!v.is_string()) fail(key, "expected a string, got " + describe_json(v));
    return v.get<std::string>();
}

std::string JsonReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) const {
    const std::string s = string(key, fallback);
    if (std::find(choices.begin(), choices.end(), s) == choices.end())
        fail(key, fmt::format("must be one of {}, got \"{}\"", fmt::join(choices, ", "), s));
    return s;
}

glm::dvec3 JsonReader::vec3(const std::string& key, const glm::dvec3& fallback) const {
    if (!has(key)) return fallback;
    const auto& v = raw(key);
    if (!v.is_array() || v.size() != 3) fail(key, "expected an array of 3 numbers, got " + describe_json(v));
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!v[i].is_number()) fail(key, fmt::format("element {}: expected a number, got {}", i, describe_json(v[i])));
        out[i] = v[i].get<double>();
    }
    return out;
}

JsonReader JsonReader::object(const std::string& key) const {
    static const nlohmann::json empty = nlohmann::json::object();
    if (!has(key)) return JsonReader(empty, m_source, path_of(key));
    const auto& v = raw(key);
    if (!v.is_object()) fail(key, "expected an object, got " + describe_json(v));
    return JsonReader(v, m_source, path_of(key));
}

void JsonReader::finish() const {
    for (const auto& item : m_object->items())
        if (!m_read.count(item.key())) fail(item.key(), "unknown key");
}

}  // namespace glassbench
