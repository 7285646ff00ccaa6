#include "ShaderSource.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

namespace lucent::gl {

namespace fs = std::filesystem;

namespace {
std::string readFile(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    if (!in)
        throw ShaderError("cannot read shader file " + p.string());
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
} // namespace

ShaderSource ShaderSource::load(const fs::path& root, const std::string& relativePath,
                                const std::string& defines)
{
    ShaderSource s;
    fs::path file = root / relativePath;
    std::string text = readFile(file);
    // The #version line must come first; defines and the numbered body follow it.
    std::istringstream in(text);
    std::string first;
    std::getline(in, first);
    if (first.rfind("#version", 0) != 0)
        throw ShaderError(relativePath + ":1: the first line must be #version");
    s.m_text = first + "\n" + defines + "\n";
    s.append(root, file, 0);
    return s;
}

void ShaderSource::append(const fs::path& root, const fs::path& file, int depth)
{
    if (depth > 32)
        throw ShaderError("include nesting too deep at " + file.string());
    fs::path canonical = fs::weakly_canonical(file);
    if (std::find(m_included.begin(), m_included.end(), canonical) != m_included.end())
        return;
    m_included.push_back(canonical);

    const int index = int(m_files.size());
    std::error_code ec;
    fs::path shown = fs::relative(canonical, fs::weakly_canonical(root), ec);
    m_files.push_back((ec || shown.empty() ? canonical : fs::path("shaders") / shown).string());

    std::istringstream in(readFile(file));
    static const std::regex includeRe(R"(^\s*#\s*include\s*"([^"]+)\"\s*$)");
    std::string line;
    int lineNo = 0;
    bool skipVersion = depth == 0;
    // Line numbers restart after each include so errors in this file still map correctly.
    m_text += "#line 1 " + std::to_string(index) + "\n";
    while (std::getline(in, line)) {
        ++lineNo;
        if (skipVersion && line.rfind("#version", 0) == 0) {
            skipVersion = false;
            m_text += "\n";
            continue;
        }
        std::smatch m;
        if (std::regex_match(line, m, includeRe)) {
            fs::path local = file.parent_path() / m[1].str();
            fs::path target = fs::exists(local) ? local : root / m[1].str();
            if (!fs::exists(target))
                throw ShaderError(m_files[index] + ":" + std::to_string(lineNo) +
                                  ": cannot find include \"" + m[1].str() + "\"");
            append(root, target, depth + 1);
            m_text += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(index) + "\n";
            continue;
        }
        m_text += line;
        m_text += '\n';
    }
}

std::string ShaderSource::describeLog(const std::string& log) const
{
    // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ...".
    static const std::regex mesaRe(R"((\d+):(\d+)\((\d+)\):)");
    static const std::regex nvRe(R"((\d+)\((\d+)\) :)");
    // glslangValidator: "ERROR: 0:12: ..."
    static const std::regex glslangRe(R"(((?:ERROR|WARNING): )(\d+):(\d+):)");
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        std::smatch m;
        std::string rewritten = line;
        auto fileName = [&](const std::string& n) {
            std::size_t i = std::stoul(n);
            return i < m_files.size() ? m_files[i] : "source " + n;
        };
        if (std::regex_search(line, m, glslangRe))
            rewritten = m.prefix().str() + m[1].str() + fileName(m[2]) + ":" + m[3].str() + ":" + m.suffix().str();
        else if (std::regex_search(line, m, mesaRe))
            rewritten = m.prefix().str() + fileName(m[1]) + ":" + m[2].str() + ":" + m[3].str() + ":" + m.suffix().str();
        else if (std::regex_search(line, m, nvRe))
            rewritten = m.prefix().str() + fileName(m[1]) + ":" + m[2].str() + ":" + m.suffix().str();
        out += rewritten + "\n";
    }
    return out;
}

} // namespace lucent::gl
