#pragma once
// Loads a GLSL file and resolves `#include "file"` (relative to the including file, then to the
// shader root), each file once. `#line` directives number every file, so a compile error can be
// mapped back to file:line (see ShaderSource::describeLog).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace lucent::gl {

class ShaderError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

class ShaderSource
{
public:
    /// Throws ShaderError when a file or an include is missing.
    static ShaderSource load(const std::filesystem::path& root, const std::string& relativePath,
                             const std::string& defines = {});

    const std::string& text() const { return m_text; }
    /// files()[n] is the file behind GLSL source-string number n.
    const std::vector<std::string>& files() const { return m_files; }
    /// Rewrites a driver's info log so "0:12(3): error" reads "shaders/x.frag:12: error".
    std::string describeLog(const std::string& log) const;

private:
    void append(const std::filesystem::path& root, const std::filesystem::path& file, int depth);

    std::string m_text;
    std::vector<std::string> m_files;
    std::vector<std::filesystem::path> m_included;
};

} // namespace lucent::gl
