#include "gl_program.h"

#include <algorithm>
#include <regex>
#include <sstream>

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "gl_context.h"
#include "glassbench/core/error.h"
#include "shader_sources.h"

namespace glassbench::raster_detail {

std::size_t user_line_count(const UserShader& user) {
    const auto newlines = static_cast<std::size_t>(std::count(user.text.begin(), user.text.end(), '\n'));
    return newlines + (!user.text.empty() && user.text.back() != '\n' ? 1 : 0);
}

std::string assemble(const StageSource& stage) {
    std::string text(shader_source(stage.prelude));
    text += stage.defines;
    for (std::size_t i = 0; i < stage.files.size(); ++i) {
        if (stage.user && i == stage.user_at) {
            // #line N S: the next line is line N of source string S (GLSL 4.50 and ES 3.00,
            // section 3.4), so the compiler numbers the user's lines as their file does.
            text += fmt::format("// ---- {}\n#line 1 {}\n", stage.user->path, kUserSourceString);
            text += stage.user->text;
            if (stage.user->text.back() != '\n') text += '\n';
            text += fmt::format("#line {} {}\n", user_line_count(*stage.user) + 1, kAfterUserSourceString);
        }
        text += "// ---- " + stage.files[i] + "\n";
        text += shader_source(stage.files[i]);
    }
    return text;
}

namespace {

// The info log of a shader or program (glGetShaderInfoLog / glGetProgramInfoLog).
template <typename GetLog>
std::string info_log(GLuint id, GetLog get) {
    char log[4096] = {};
    get(id, sizeof log, nullptr, log);
    return log;
}

// One line of a Mesa info log, "S:L(C): error: message" (S the source string, L the line).
const std::regex& log_line_pattern() {
    static const std::regex pattern(R"(^(\d+):(\d+)\(\d+\): (error|warning): (.*)$)");
    return pattern;
}

// The user's view of a failed build of their shader: one "FILE:LINE: message" per error in their
// text; an error in the embedded code after it means their function does not fit the interface
// (a wrong signature); a log line of another form (a link error) is kept, named by the file.
InputErrors user_shader_errors(const UserShader& user, const std::string& log) {
    std::vector<std::string> lines;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        std::smatch m;
        if (!std::regex_match(line, m, log_line_pattern())) {
            lines.push_back(fmt::format("{}: {}", user.path, line));
            continue;
        }
        if (m[3] != "error") continue;
        // Mesa keeps source string 0 on semantic errors (only its parser's errors carry the #line
        // string), so the line number decides: the embedded code after the user's text continues
        // past their last line.
        const int source = std::stoi(m[1]);
        const auto line_number = std::stoull(m[2]);
        if (source != kAfterUserSourceString && line_number >= 1 && line_number <= user_line_count(user))
            lines.push_back(fmt::format("{}:{}: {}", user.path, line_number, m[4].str()));
        else
            lines.push_back(fmt::format("{}: does not fit the interface vec3 user_shade(Surface s): {}", user.path, m[4].str()));
    }
    if (lines.empty()) lines.push_back(user.path + ": does not compile (the GL driver gave no message)");
    return InputErrors(std::move(lines));
}

unsigned compile(const std::string& program, GLenum type, const std::string& text, const UserShader* user) {
    const GLuint shader = glCreateShader(type);
    const char* src = text.c_str();
    glShaderSource(shader, 1, &src, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(shader, glGetShaderInfoLog);
        glDeleteShader(shader);
        if (user) throw user_shader_errors(*user, log);
        throw BackendError(fmt::format("raster: program {}: {} shader does not compile: {}", program,
                                       type == GL_VERTEX_SHADER ? "vertex" : "fragment", log));
    }
    return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const StageSource& vertex, const StageSource& fragment)
    : GlProgram(name, assemble(vertex), assemble(fragment), fragment.user) {}

GlProgram::GlProgram(const std::string& name, const std::string& vertex, const std::string& fragment, const UserShader* user) {
    const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex, nullptr);
    const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment, user);
    m_id = glCreateProgram();
    glAttachShader(m_id, vs);
    glAttachShader(m_id, fs);
    glLinkProgram(m_id);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(m_id, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(m_id, glGetProgramInfoLog);
        glDeleteProgram(m_id);
        if (user) throw user_shader_errors(*user, log);
        throw BackendError(fmt::format("raster: program {}: does not link: {}", name, log));
    }
    check_gl(("building program " + name).c_str());
}

GlProgram::~GlProgram() { glDeleteProgram(m_id); }

void GlProgram::use() const { glUseProgram(m_id); }

int GlProgram::location(const char* uniform) const { return glGetUniformLocation(m_id, uniform); }

void GlProgram::set(const char* uniform, int value) const { glProgramUniform1i(m_id, location(uniform), value); }

void GlProgram::set(const char* uniform, float value) const { glProgramUniform1f(m_id, location(uniform), value); }

void GlProgram::set(const char* uniform, const glm::vec3& value) const {
    glProgramUniform3fv(m_id, location(uniform), 1, glm::value_ptr(value));
}

void GlProgram::set(const char* uniform, const glm::mat3& value) const {
    glProgramUniformMatrix3fv(m_id, location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

namespace {

// libOSMesa exports the GL entry points up to the float uniforms; the double ones (GL 4.1,
// ARB_gpu_shader_fp64) are reached through OSMesaGetProcAddress.
template <class Function>
Function gl_function(const char* name) {
    const auto f = reinterpret_cast<Function>(OSMesaGetProcAddress(name));
    if (!f) throw Error(fmt::format("OSMesa: {} is not available", name));
    return f;
}

}  // namespace

void GlProgram::set(const char* uniform, double value) const {
    static const auto uniform_1d = gl_function<PFNGLPROGRAMUNIFORM1DPROC>("glProgramUniform1d");
    uniform_1d(m_id, location(uniform), value);
}

void GlProgram::set(const char* uniform, const glm::dvec3& value) const {
    static const auto uniform_3dv = gl_function<PFNGLPROGRAMUNIFORM3DVPROC>("glProgramUniform3dv");
    uniform_3dv(m_id, location(uniform), 1, glm::value_ptr(value));
}

void GlProgram::set(const char* uniform, const glm::ivec2& value) const {
    glProgramUniform2iv(m_id, location(uniform), 1, glm::value_ptr(value));
}

void GlProgram::set(const char* uniform, const glm::mat4& value) const {
    glProgramUniformMatrix4fv(m_id, location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace glassbench::raster_detail
