#pragma once
// OIDN's command-line tool as a denoiser: where only the `oidnDenoise` program is installed (as
// IDKEngine uses it), the inputs go to it as PFM files in a private temporary folder and the
// result is read back.
#include "DenoiseImage.h"

#include <string>

namespace lucent {

class OidnExecutable
{
public:
    /// Looks `oidnDenoise` up in the PATH the process has now.
    OidnExecutable();
    /// Uses the given program; an empty string means unavailable.
    explicit OidnExecutable(std::string program);

    /// The first directory of `path` (colon-separated, as PATH) holding an executable regular file
    /// `name`, joined with it; "" when none does. Empty entries (the current directory) are skipped.
    static std::string findInPath(const std::string& name, const std::string& path);

    bool available() const { return !m_program.empty(); }
    const std::string& program() const { return m_program; }

    /// Runs `oidnDenoise --hdr colour.pfm [--alb albedo.pfm [--nrm normal.pfm]] -o output.pfm`
    /// (OIDN takes normals only together with albedo), killing it after `timeoutSeconds`. Throws
    /// std::runtime_error with the tool's last output on any failure.
    DenoiseImage denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal,
                         double timeoutSeconds = 300.0) const;

private:
    std::string m_program;
};

} // namespace lucent
