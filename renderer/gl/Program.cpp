#include "Program.h"

#include <glm/gtc/type_ptr.hpp>

namespace lucent::gl {

GLuint Program::compileStage(GLenum stage, const ShaderSource& src)
{
    GLuint s = glCreateShader(stage);
    const char* text = src.text().c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
        std::string log(std::size_t(std::max(len, 1)), '\0');
        glGetShaderInfoLog(s, len, nullptr, log.data());
        glDeleteShader(s);
        throw ShaderError("shader compile failed:\n" + src.describeLog(log.c_str()));
    }
    return s;
}

Program Program::link(std::initializer_list<GLuint> shaders, const std::string& what)
{
    GLuint p = glCreateProgram();
    for (GLuint s : shaders)
        glAttachShader(p, s);
    glLinkProgram(p);
    for (GLuint s : shaders)
        glDeleteShader(s);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
        std::string log(std::size_t(std::max(len, 1)), '\0');
        glGetProgramInfoLog(p, len, nullptr, log.data());
        glDeleteProgram(p);
        throw ShaderError("program link failed (" + what + "):\n" + log.c_str());
    }
    Program prog;
    prog.m_handle = GlHandle<deleteProgram>(p);
    return prog;
}

Program Program::graphics(const std::filesystem::path& root, const std::string& vertex,
                          const std::string& fragment, const std::string& defines)
{
    ShaderSource vs = ShaderSource::load(root, vertex, defines);
    ShaderSource fs = ShaderSource::load(root, fragment, defines);
    GLuint v = compileStage(GL_VERTEX_SHADER, vs);
    GLuint f = 0;
    try {
        f = compileStage(GL_FRAGMENT_SHADER, fs);
    } catch (...) {
        glDeleteShader(v);
        throw;
    }
    return link({v, f}, vertex + " + " + fragment);
}

Program Program::compute(const std::filesystem::path& root, const std::string& file,
                         const std::string& defines)
{
    ShaderSource cs = ShaderSource::load(root, file, defines);
    return link({compileStage(GL_COMPUTE_SHADER, cs)}, file);
}

GLint Program::location(const char* name) const
{
    auto it = m_locations.find(name);
    if (it != m_locations.end())
        return it->second;
    GLint loc = glGetUniformLocation(m_handle.id(), name);
    m_locations.emplace(name, loc);
    return loc;
}

void Program::set(const char* n, int v) const { glProgramUniform1i(id(), location(n), v); }
void Program::set(const char* n, float v) const { glProgramUniform1f(id(), location(n), v); }
void Program::set(const char* n, const glm::vec2& v) const { glProgramUniform2fv(id(), location(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::vec3& v) const { glProgramUniform3fv(id(), location(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::vec4& v) const { glProgramUniform4fv(id(), location(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::mat4& v) const { glProgramUniformMatrix4fv(id(), location(n), 1, GL_FALSE, glm::value_ptr(v)); }

} // namespace lucent::gl
