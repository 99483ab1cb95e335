#include "glassbench/scene/scene_overrides.h"

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"

namespace glassbench {

namespace {

std::vector<std::string> path_segments(const std::string& path, const std::string& origin) {
    std::vector<std::string> segments;
    std::size_t start = 0;
    for (;;) {
        const std::size_t dot = path.find('.', start);
        segments.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (segments.back().empty()) throw InputError(origin + ": the path has an empty segment (expected a.b.c)");
        if (dot == std::string::npos) return segments;
        start = dot + 1;
    }
}

bool all_digits(const std::string& s) { return s.find_first_not_of("0123456789") == std::string::npos && s.size() < 10; }

// The value the next segment selects inside `node`, created if `node` is an object without it.
nlohmann::json& step(nlohmann::json& node, const std::string& segment, const std::string& walked, const SceneOverride& o) {
    if (node.is_null()) node = nlohmann::json::object();
    if (node.is_object()) return node[segment];
    if (node.is_array() && all_digits(segment)) {
        const std::size_t i = std::stoul(segment);
        if (i >= node.size())
            throw InputError(fmt::format("{}: {} has {} element(s), no element {}", o.origin, walked, node.size(), i));
        return node[i];
    }
    throw InputError(fmt::format("{}: {} is {}, not an object{}", o.origin, walked, describe_json(node),
                                 node.is_array() ? " (index an array by number: a.0)" : ""));
}

// In a scene with an objects list, "material.…" and "sphere.…" name the subject, objects[0]: its
// material, and its sphere fields, which sit in the object itself ("sphere.radius" is
// "objects.0.radius"). A one-sphere scene keeps them at the top level.
std::vector<std::string> subject_segments(const nlohmann::json& document, std::vector<std::string> segments) {
    if (!document.is_object() || !document.contains("objects") || segments.empty()) return segments;
    if (segments.front() == "material") segments.insert(segments.begin(), {"objects", "0"});
    else if (segments.front() == "sphere") segments.front() = "0", segments.insert(segments.begin(), "objects");
    return segments;
}

}  // namespace

SceneOverride parse_set_override(const std::string& text) {
    const std::string origin = "--set " + text;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) throw InputError(origin + ": expected PATH=VALUE (material.ior=1.6)");
    SceneOverride o{text.substr(0, eq), nullptr, origin};
    if (o.path.empty()) throw InputError(origin + ": the path before '=' is empty");
    path_segments(o.path, origin);
    const std::string value = text.substr(eq + 1);
    // Bare words are strings, so --set raster.method=fresnel needs no JSON quotes.
    o.value = nlohmann::json::accept(value) ? nlohmann::json::parse(value) : nlohmann::json(value);
    return o;
}

std::vector<SceneOverride> size_overrides(const std::string& text) {
    const std::string origin = "--size " + text;
    const std::size_t x = text.find('x');
    const std::string w = text.substr(0, x), h = x == std::string::npos ? w : text.substr(x + 1);
    if (w.empty() || h.empty() || !all_digits(w) || !all_digits(h))
        throw InputError(origin + ": expected WIDTHxHEIGHT or N (N x N pixels), e.g. 640x480");
    return {{"camera.width", std::stoll(w), origin}, {"camera.height", std::stoll(h), origin}};
}

void apply_scene_overrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides) {
    for (const SceneOverride& o : overrides) {
        nlohmann::json* node = &document;
        std::string walked = "the top level";
        for (const std::string& segment : subject_segments(document, path_segments(o.path, o.origin))) {
            node = &step(*node, segment, walked, o);
            walked = walked == "the top level" ? segment : walked + "." + segment;
        }
        *node = o.value;
    }
}

nlohmann::json read_scene_document(const std::string& path, const JsonLimits& limits) {
    if (path != "-") return read_json_file(path, limits);
    return parse_json_text(read_standard_input("a JSON scene", limits.max_bytes), scene_source_name(path), limits);
}

std::string scene_source_name(const std::string& path) { return path == "-" ? "stdin" : path; }

}  // namespace glassbench
