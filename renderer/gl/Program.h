#pragma once
#include "GlHandle.h"
#include "ShaderSource.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <unordered_map>

namespace lucent::gl {

/// A linked GL program built from files under the shader root. Compile and link errors throw
/// ShaderError with messages in file:line form.
class Program
{
public:
    static Program graphics(const std::filesystem::path& root, const std::string& vertex,
                            const std::string& fragment, const std::string& defines = {});
    static Program compute(const std::filesystem::path& root, const std::string& file,
                           const std::string& defines = {});

    GLuint id() const { return m_handle.id(); }
    void use() const { glUseProgram(m_handle.id()); }
    GLint location(const char* name) const;
    void set(const char* name, int v) const;
    void set(const char* name, float v) const;
    void set(const char* name, const glm::vec2& v) const;
    void set(const char* name, const glm::vec3& v) const;
    void set(const char* name, const glm::vec4& v) const;
    void set(const char* name, const glm::mat4& v) const;

private:
    static GLuint compileStage(GLenum stage, const ShaderSource& src);
    static Program link(std::initializer_list<GLuint> shaders, const std::string& what);

    GlHandle<deleteProgram> m_handle;
    mutable std::unordered_map<std::string, GLint> m_locations;
};

} // namespace lucent::gl
