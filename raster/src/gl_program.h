// A linked GLSL program built from embedded shader files, and uniform setters by name. Private to
// the raster library. Depends on GL (hidden in the .cpp) and GLM.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glassbench/scene/user_shader.h"

namespace glassbench::raster_detail {

// One shader stage: the target's prelude file (#version, precision), the #define switches, then
// the embedded files in order, with the user's shader (if any) spliced in before files[user_at].
struct StageSource {
    std::string prelude;               // name of an embedded prelude file
    std::string defines;               // "#define NAME\n" lines
    std::vector<std::string> files;    // names of embedded shader files
    const UserShader* user = nullptr;  // the caller's; null for a built-in program
    std::size_t user_at = 0;
};

// The GLSL source-string numbers that #line gives the parts of a stage, so that a compiler message
// tells the user's lines from the embedded ones: the user's text is string 1 with its own line
// numbers, the embedded files after it string 2, numbered on from the user's last line (those
// before it keep string 0; they compile without the user's text).
constexpr int kUserSourceString = 1;
constexpr int kAfterUserSourceString = 2;

// Lines of the user's text (a last line without a newline counts).
std::size_t user_line_count(const UserShader& user);

// The stage's full text: prelude, defines, then each file under a "// ---- name" line; the user's
// text between "#line 1 1" and "#line <its lines + 1> 2".
std::string assemble(const StageSource& stage);

class GlProgram {
public:
    // Compiles and links; throws BackendError with the compiler log and `name` on failure, or for a
    // fragment stage holding the user's shader, InputErrors with one "FILE:LINE: message" per error.
    GlProgram(const std::string& name, const StageSource& vertex, const StageSource& fragment);
    // The same from the stages' full text; `user`: the shader spliced into `fragment`, if any.
    GlProgram(const std::string& name, const std::string& vertex, const std::string& fragment,
              const UserShader* user = nullptr);
    ~GlProgram();
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    void use() const;
    // Uniforms the program does not use (optimised away) are ignored, as GL does.
    void set(const char* uniform, int value) const;
    void set(const char* uniform, float value) const;
    void set(const char* uniform, const glm::vec3& value) const;
    void set(const char* uniform, const glm::mat3& value) const;
    void set(const char* uniform, const glm::mat4& value) const;
    void set(const char* uniform, double value) const;
    void set(const char* uniform, const glm::dvec3& value) const;
    void set(const char* uniform, const glm::ivec2& value) const;

private:
    int location(const char* uniform) const;
    unsigned m_id = 0;
};

}  // namespace glassbench::raster_detail
