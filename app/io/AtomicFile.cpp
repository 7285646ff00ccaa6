#include "AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace lucent {

namespace {
/// Writes a flushed temporary beside `path`; returns its name, or empty with *error set.
std::string writeTemporary(const std::string& path, std::string_view data, std::string* error)
{
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    int fd = mkstemp(tmpl.data());
    if (fd < 0) {
        *error = "cannot create a file in " + dir.string() + ": " + std::strerror(errno);
        return {};
    }
    const char* p = data.data();
    std::size_t left = data.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            *error = "cannot write " + path + ": " + std::strerror(errno);
            ::close(fd);
            ::unlink(tmpl.c_str());
            return {};
        }
        p += n;
        left -= std::size_t(n);
    }
    // The data must be on disk before a rename makes it visible under the real name.
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        ::unlink(tmpl.c_str());
        return {};
    }
    ::chmod(tmpl.c_str(), 0644);
    return tmpl;
}
} // namespace

std::string writeFileAtomically(const std::string& path, std::string_view data)
{
    StagedFiles files;
    std::string error = files.stage(path, data);
    return error.empty() ? files.commit() : error;
}

StagedFiles::~StagedFiles()
{
    for (const auto& [tmp, final] : m_staged)
        ::unlink(tmp.c_str());
}

std::string StagedFiles::stage(const std::string& path, std::string_view data)
{
    std::string error;
    std::string tmp = writeTemporary(path, data, &error);
    if (tmp.empty())
        return error;
    m_staged.emplace_back(tmp, path);
    return {};
}

std::string StagedFiles::commit()
{
    std::string error;
    std::size_t i = 0;
    for (; i < m_staged.size(); ++i) {
        if (std::rename(m_staged[i].first.c_str(), m_staged[i].second.c_str()) != 0) {
            error = "cannot replace " + m_staged[i].second + ": " + std::strerror(errno);
            break;
        }
    }
    m_staged.erase(m_staged.begin(), m_staged.begin() + std::ptrdiff_t(i));
    return error;
}

} // namespace lucent
