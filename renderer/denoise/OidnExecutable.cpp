#include "OidnExecutable.h"

#include "PfmFile.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace lucent {

namespace {

namespace fs = std::filesystem;

/// A folder of our own under the system temporary directory, removed with everything in it.
class TemporaryFolder
{
public:
    TemporaryFolder()
    {
        std::string pattern = (fs::temp_directory_path() / "lucent-oidn-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw std::runtime_error("oidnDenoise: cannot create a temporary folder");
        m_path = pattern;
    }
    ~TemporaryFolder()
    {
        std::error_code ignored;
        fs::remove_all(m_path, ignored);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    std::string file(const char* name) const { return (m_path / name).string(); }

private:
    fs::path m_path;
};

/// The end of the tool's output, to say why it failed.
std::string tail(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
        text.pop_back();
    if (text.size() > 400)
        text = "..." + text.substr(text.size() - 400);
    return text.empty() ? std::string("no output") : text;
}

/// Spawns argv with stdin from /dev/null and stdout+stderr into logPath; returns the exit status
/// (or throws on spawn failure, a signal or the timeout).
int run(const std::vector<std::string>& args, const std::string& logPath, double timeoutSeconds)
{
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<char*> argv;
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0)
        throw std::runtime_error("oidnDenoise: cannot start " + args[0]);

    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    int status = 0;
    for (;;) {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid)
            break;
        if (done < 0)
            throw std::runtime_error("oidnDenoise: lost track of the process");
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            throw std::runtime_error("oidnDenoise: no result after " + std::to_string(int(timeoutSeconds)) + " s, stopped");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!WIFEXITED(status))
        throw std::runtime_error("oidnDenoise: terminated by signal " + std::to_string(WTERMSIG(status)));
    return WEXITSTATUS(status);
}

} // namespace

OidnExecutable::OidnExecutable()
{
    const char* path = std::getenv("PATH");
    m_program = findInPath("oidnDenoise", path ? path : "");
}

OidnExecutable::OidnExecutable(std::string program) : m_program(std::move(program)) {}

std::string OidnExecutable::findInPath(const std::string& name, const std::string& path)
{
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t colon = std::min(path.find(':', start), path.size());
        const std::string dir = path.substr(start, colon - start);
        start = colon + 1;
        if (dir.empty())
            continue;
        const std::string candidate = (fs::path(dir) / name).string();
        struct stat st{};
        if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
            return candidate;
    }
    return {};
}

DenoiseImage OidnExecutable::denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal,
                                     double timeoutSeconds) const
{
    if (!available())
        throw std::runtime_error("oidnDenoise: not found on PATH");
    if (colour.empty())
        return colour;
    const bool useAlbedo = !albedo.empty() && albedo.sameSize(colour);
    const bool useNormal = useAlbedo && !normal.empty() && normal.sameSize(colour);

    TemporaryFolder folder;
    std::vector<std::string> args{m_program, "--hdr", folder.file("colour.pfm")};
    writePfm(args.back(), sanitizedColour(colour));
    if (useAlbedo) {
        args.insert(args.end(), {"--alb", folder.file("albedo.pfm")});
        writePfm(args.back(), sanitizedAlbedo(albedo));
    }
    if (useNormal) {
        args.insert(args.end(), {"--nrm", folder.file("normal.pfm")});
        writePfm(args.back(), sanitizedNormal(normal));
    }
    const std::string output = folder.file("output.pfm"), log = folder.file("log.txt");
    args.insert(args.end(), {"-o", output});

    const int exitCode = run(args, log, timeoutSeconds);
    if (exitCode != 0)
        throw std::runtime_error("oidnDenoise failed (exit " + std::to_string(exitCode) + "): " + tail(log));
    DenoiseImage result = readPfm(output);
    if (!result.sameSize(colour))
        throw std::runtime_error("oidnDenoise: the output is " + std::to_string(result.width) + "x" +
                                 std::to_string(result.height) + ", not the input's size");
    // A tool is still outside code: never hand NaN or negative light on.
    return sanitizedColour(result);
}

} // namespace lucent
