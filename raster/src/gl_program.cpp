#include "gl_program.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "gl_context.h"
#include "glassbench/core/error.h"
#include "shader_sources.h"

namespace glassbench::raster_detail {

std::string assemble(const StageSource& stage) {
    std::string text(shader_source(stage.prelude));
    text += stage.defines;
    for (const auto& file : stage.files) {
        text += "// ---- " + file + "\n";
        text += shader_source(file);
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

unsigned compile(const std::string& program, GLenum type, const std::string& text) {
    const GLuint shader = glCreateShader(type);
    const char* src = text.c_str();
    glShaderSource(shader, 1, &src, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(shader, glGetShaderInfoLog);
        glDeleteShader(shader);
        throw BackendError(fmt::format("raster: program {}: {} shader does not compile: {}", program,
                                       type == GL_VERTEX_SHADER ? "vertex" : "fragment", log));
    }
    return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const StageSource& vertex, const StageSource& fragment)
    : GlProgram(name, assemble(vertex), assemble(fragment)) {}

GlProgram::GlProgram(const std::string& name, const std::string& vertex, const std::string& fragment) {
    const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex);
    const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment);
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

void GlProgram::set(const char* uniform, const glm::mat4& value) const {
    glProgramUniformMatrix4fv(m_id, location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace glassbench::raster_detail
