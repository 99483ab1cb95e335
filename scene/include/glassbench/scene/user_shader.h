// The user's own raster shader (raster.shader, method "shader"; docs/raster.md "Your own shader"):
// the GLSL file read once by the caller, like the other assets, and handed to the raster, which
// splices it into its programs. Depends on the standard library.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace glassbench {

struct Scene;

// A GLSL file holding the user's `vec3 user_shade(Surface s)` and whatever it calls.
struct UserShader {
    std::string path;  // as resolved against the scene's directory: compile errors name it
    std::string text;  // the file's bytes: non-empty UTF-8 without NUL bytes
};

// A shader is a page of GLSL, not data: 1 MiB is ample and keeps a stray binary out of the compiler.
inline constexpr std::uint64_t kMaxUserShaderBytes = 1u << 20;

// Reads `path` with the input opener's rules and cap (a missing, empty, non-regular or larger file
// is refused) and refuses bytes that are not text: a NUL byte or invalid UTF-8 ("path: not a GLSL
// text file: ..."). Throws InputError naming the path.
UserShader read_user_shader(const std::string& path);

// The scene's raster.shader resolved against its directory and read; nullopt when it names none.
std::optional<UserShader> load_user_shader(const Scene& scene);

}  // namespace glassbench
