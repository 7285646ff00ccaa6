#pragma once
// Intel Open Image Denoise loaded at run time: Debian does not package it, so Lucent never links
// it; where a user has installed it, dlopen finds it and its C API is resolved by name. Both API
// generations work: OIDN 2 through its buffers (which also serve GPU devices), OIDN 1 through
// shared host images.
#include "DenoiseImage.h"

#include <memory>
#include <string>
#include <vector>

namespace lucent {

class OidnLibrary
{
public:
    /// libOpenImageDenoise.so.2, .so.1, .so: newest first.
    static std::vector<std::string> defaultNames();

    /// Tries each name (a file name for the loader's search path, or a path) until one loads, has
    /// the functions needed and makes a working device.
    explicit OidnLibrary(const std::vector<std::string>& names = defaultNames());
    ~OidnLibrary();
    OidnLibrary(const OidnLibrary&) = delete;
    OidnLibrary& operator=(const OidnLibrary&) = delete;

    bool available() const { return m_api != nullptr; }
    /// Which library and version, e.g. "libOpenImageDenoise.so.2 (OIDN 2.3.0)"; or why it is
    /// unavailable.
    const std::string& description() const { return m_description; }

    /// Runs the "RT" filter in HDR mode with whichever guides match the colour's size (OIDN takes
    /// normals only together with albedo). Throws std::runtime_error with OIDN's message on failure.
    /// Not for concurrent use on one instance.
    DenoiseImage denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal);

private:
    struct Api;
    std::unique_ptr<Api> m_api;
    void* m_device = nullptr;
    std::string m_description;
};

} // namespace lucent
