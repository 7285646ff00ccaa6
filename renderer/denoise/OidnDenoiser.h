#pragma once
// OIDN wherever it can be had: the library through dlopen first, else the oidnDenoise tool on
// PATH. Neither is linked or required; available() says whether either was found.
#include "DenoiseImage.h"
#include "OidnExecutable.h"
#include "OidnLibrary.h"

#include <memory>
#include <string>
#include <vector>

namespace lucent {

struct OidnOptions
{
    bool useLibrary = true;
    bool useExecutable = true;
    std::vector<std::string> libraryNames = OidnLibrary::defaultNames();
    double executableTimeoutSeconds = 300.0;
};

class OidnDenoiser
{
public:
    explicit OidnDenoiser(OidnOptions options = {});

    bool available() const { return (m_library && m_library->available()) || m_executable.available(); }
    /// Which OIDN is used ("OIDN library ..." or "OIDN tool /path/oidnDenoise"), or why none is.
    std::string description() const;

    /// The library when loaded, the tool when the library is missing or its call fails; throws
    /// std::runtime_error with every failure's message when no route gives an image.
    DenoiseImage denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal);

private:
    OidnOptions m_options;
    std::unique_ptr<OidnLibrary> m_library;
    OidnExecutable m_executable;
};

} // namespace lucent
