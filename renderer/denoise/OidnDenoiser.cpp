#include "OidnDenoiser.h"

#include <stdexcept>

namespace lucent {

OidnDenoiser::OidnDenoiser(OidnOptions options)
    : m_options(std::move(options)), m_executable(m_options.useExecutable ? OidnExecutable() : OidnExecutable(std::string()))
{
    if (m_options.useLibrary)
        m_library = std::make_unique<OidnLibrary>(m_options.libraryNames);
}

std::string OidnDenoiser::description() const
{
    if (m_library && m_library->available())
        return "OIDN library " + m_library->description();
    if (m_executable.available())
        return "OIDN tool " + m_executable.program();
    std::string why = "OIDN unavailable: ";
    why += m_library ? m_library->description() : std::string("library not tried");
    why += m_options.useExecutable ? "; oidnDenoise not on PATH" : "; tool not tried";
    return why;
}

DenoiseImage OidnDenoiser::denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal)
{
    std::string failures;
    if (m_library && m_library->available()) {
        try {
            return m_library->denoise(colour, albedo, normal);
        } catch (const std::exception& e) {
            failures = e.what();
        }
    }
    if (m_executable.available()) {
        try {
            return m_executable.denoise(colour, albedo, normal, m_options.executableTimeoutSeconds);
        } catch (const std::exception& e) {
            failures += (failures.empty() ? "" : "; ") + std::string(e.what());
        }
    }
    throw std::runtime_error(failures.empty() ? description() : failures);
}

} // namespace lucent
