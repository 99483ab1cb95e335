#include "glassbench/scene/user_shader.h"

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/scene_file.h"

namespace glassbench {

namespace {

// Length of the UTF-8 sequence starting at text[i] (RFC 3629: no overlong forms, no surrogates,
// nothing above U+10FFFF), or 0 if it is not a valid one.
std::size_t utf8_sequence(const std::string& text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
    const unsigned c = byte(i);
    if (c < 0x80) return 1;
    const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xbf) { return byte(k) >= lo && byte(k) <= hi; };
    if (c >= 0xc2 && c <= 0xdf) return cont(i + 1) ? 2 : 0;
    if (c >= 0xe0 && c <= 0xef) {
        const unsigned lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
        return cont(i + 1, lo, hi) && cont(i + 2) ? 3 : 0;
    }
    if (c >= 0xf0 && c <= 0xf4) {
        const unsigned lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
        return cont(i + 1, lo, hi) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    }
    return 0;
}

// A NUL would end the text the GL driver sees early and invalid UTF-8 is not GLSL source: either
// means the file is not the shader the user meant (a binary, a wrong path).
void check_text(const std::string& path, const std::string& text) {
    for (std::size_t i = 0; i < text.size();) {
        if (text[i] == '\0') throw InputError(fmt::format("{}: not a GLSL text file: NUL byte at offset {}", path, i));
        const std::size_t n = utf8_sequence(text, i);
        if (n == 0) throw InputError(fmt::format("{}: not a GLSL text file: invalid UTF-8 at offset {}", path, i));
        i += n;
    }
}

}  // namespace

UserShader read_user_shader(const std::string& path) {
    UserShader shader{path, read_input_file(path, "a GLSL shader", kMaxUserShaderBytes)};
    check_text(path, shader.text);
    return shader;
}

std::optional<UserShader> load_user_shader(const Scene& scene) {
    if (scene.raster.shader.empty()) return std::nullopt;
    return read_user_shader(resolve_path(scene, scene.raster.shader));
}

}  // namespace glassbench
