#include "OidnLibrary.h"

#include <cstddef>
#include <stdexcept>

#include <dlfcn.h>

namespace lucent {

namespace {

// The few values of OIDN's C enums this uses (oidn.h, stable across 1.x and 2.x).
constexpr int kDeviceTypeDefault = 0;
constexpr int kErrorNone = 0;
constexpr int kFormatFloat3 = 3;

using Handle = void*;

template<typename F>
F resolve(void* library, const char* name)
{
    return reinterpret_cast<F>(dlsym(library, name));
}

} // namespace

/// The C API by function pointer. Handles are opaque pointers; enums are ints, bool is C's _Bool.
struct OidnLibrary::Api
{
    void* library = nullptr;
    std::string name;

    Handle (*newDevice)(int type) = nullptr;
    void (*commitDevice)(Handle device) = nullptr;
    void (*releaseDevice)(Handle device) = nullptr;
    int (*getDeviceError)(Handle device, const char** message) = nullptr;
    int (*getDeviceInt)(Handle device, const char* name) = nullptr; // oidnGetDeviceInt (2) / oidnGetDevice1i (1)
    Handle (*newFilter)(Handle device, const char* type) = nullptr;
    void (*setFilterBool)(Handle filter, const char* name, bool value) = nullptr; // ...Bool (2) / ...1b (1)
    void (*commitFilter)(Handle filter) = nullptr;
    void (*executeFilter)(Handle filter) = nullptr;
    void (*releaseFilter)(Handle filter) = nullptr;
    // OIDN 2: device buffers.
    Handle (*newBuffer)(Handle device, std::size_t bytes) = nullptr;
    void (*writeBuffer)(Handle buffer, std::size_t offset, std::size_t bytes, const void* src) = nullptr;
    void (*readBuffer)(Handle buffer, std::size_t offset, std::size_t bytes, void* dst) = nullptr;
    void (*releaseBuffer)(Handle buffer) = nullptr;
    void (*setFilterImage)(Handle filter, const char* name, Handle buffer, int format, std::size_t width,
                           std::size_t height, std::size_t byteOffset, std::size_t pixelStride, std::size_t rowStride) = nullptr;
    // OIDN 1 (and 2, for host-visible memory): images in the caller's memory.
    void (*setSharedFilterImage)(Handle filter, const char* name, void* data, int format, std::size_t width,
                                 std::size_t height, std::size_t byteOffset, std::size_t pixelStride,
                                 std::size_t rowStride) = nullptr;

    bool useBuffers() const { return newBuffer && writeBuffer && readBuffer && releaseBuffer && setFilterImage; }

    /// Empty when every function needed is there, else the first missing one.
    std::string missing() const
    {
        if (!newDevice) return "oidnNewDevice";
        if (!commitDevice) return "oidnCommitDevice";
        if (!releaseDevice) return "oidnReleaseDevice";
        if (!getDeviceError) return "oidnGetDeviceError";
        if (!newFilter) return "oidnNewFilter";
        if (!setFilterBool) return "oidnSetFilterBool";
        if (!commitFilter) return "oidnCommitFilter";
        if (!executeFilter) return "oidnExecuteFilter";
        if (!releaseFilter) return "oidnReleaseFilter";
        if (!useBuffers() && !setSharedFilterImage) return "oidnSetSharedFilterImage";
        return {};
    }

    void load(void* lib)
    {
        library = lib;
        newDevice = resolve<decltype(newDevice)>(lib, "oidnNewDevice");
        commitDevice = resolve<decltype(commitDevice)>(lib, "oidnCommitDevice");
        releaseDevice = resolve<decltype(releaseDevice)>(lib, "oidnReleaseDevice");
        getDeviceError = resolve<decltype(getDeviceError)>(lib, "oidnGetDeviceError");
        getDeviceInt = resolve<decltype(getDeviceInt)>(lib, "oidnGetDeviceInt");
        if (!getDeviceInt)
            getDeviceInt = resolve<decltype(getDeviceInt)>(lib, "oidnGetDevice1i");
        newFilter = resolve<decltype(newFilter)>(lib, "oidnNewFilter");
        setFilterBool = resolve<decltype(setFilterBool)>(lib, "oidnSetFilterBool");
        if (!setFilterBool)
            setFilterBool = resolve<decltype(setFilterBool)>(lib, "oidnSetFilter1b");
        commitFilter = resolve<decltype(commitFilter)>(lib, "oidnCommitFilter");
        executeFilter = resolve<decltype(executeFilter)>(lib, "oidnExecuteFilter");
        releaseFilter = resolve<decltype(releaseFilter)>(lib, "oidnReleaseFilter");
        newBuffer = resolve<decltype(newBuffer)>(lib, "oidnNewBuffer");
        writeBuffer = resolve<decltype(writeBuffer)>(lib, "oidnWriteBuffer");
        readBuffer = resolve<decltype(readBuffer)>(lib, "oidnReadBuffer");
        releaseBuffer = resolve<decltype(releaseBuffer)>(lib, "oidnReleaseBuffer");
        setFilterImage = resolve<decltype(setFilterImage)>(lib, "oidnSetFilterImage");
        setSharedFilterImage = resolve<decltype(setSharedFilterImage)>(lib, "oidnSetSharedFilterImage");
    }

    /// OIDN's pending error on the device, as an exception.
    void check(Handle device, const char* what) const
    {
        const char* message = nullptr;
        if (getDeviceError(device, &message) != kErrorNone)
            throw std::runtime_error(std::string("OIDN ") + what + ": " + (message ? message : "unknown error"));
    }
};

std::vector<std::string> OidnLibrary::defaultNames()
{
    return {"libOpenImageDenoise.so.2", "libOpenImageDenoise.so.1", "libOpenImageDenoise.so"};
}

OidnLibrary::OidnLibrary(const std::vector<std::string>& names)
{
    std::string why;
    for (const std::string& name : names) {
        dlerror();
        void* lib = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            const char* e = dlerror();
            why = e ? e : name + ": cannot load";
            continue;
        }
        auto api = std::make_unique<Api>();
        api->load(lib);
        api->name = name;
        if (const std::string gap = api->missing(); !gap.empty()) {
            why = name + ": no " + gap;
            continue; // not unloaded: see the destructor
        }
        Handle device = api->newDevice(kDeviceTypeDefault);
        if (!device) {
            why = name + ": no device";
            continue;
        }
        api->commitDevice(device);
        const char* message = nullptr;
        if (api->getDeviceError(device, &message) != kErrorNone) {
            why = name + ": " + (message ? message : "device error");
            api->releaseDevice(device);
            continue;
        }
        std::string version;
        if (api->getDeviceInt) {
            const int v = api->getDeviceInt(device, "version"); // major * 10000 + minor * 100 + patch
            if (v > 0)
                version = std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
        }
        m_description = name + " (OIDN" + (version.empty() ? std::string() : " " + version) +
                        (api->useBuffers() ? ", buffers" : ", shared images") + ")";
        m_device = device;
        m_api = std::move(api);
        return;
    }
    m_description = "OIDN library not found" + (why.empty() ? std::string() : " (" + why + ")");
}

OidnLibrary::~OidnLibrary()
{
    if (m_api && m_device)
        m_api->releaseDevice(m_device);
    // The library stays loaded: OIDN runs a thread pool (TBB) that does not survive being unmapped.
}

DenoiseImage OidnLibrary::denoise(const DenoiseImage& colourIn, const DenoiseImage& albedoIn, const DenoiseImage& normalIn)
{
    if (!m_api)
        throw std::runtime_error(m_description);
    if (colourIn.empty() || !colourIn.consistent())
        return colourIn;
    const Api& api = *m_api;
    const bool useAlbedo = !albedoIn.empty() && albedoIn.sameSize(colourIn) && albedoIn.consistent();
    const bool useNormal = useAlbedo && !normalIn.empty() && normalIn.sameSize(colourIn) && normalIn.consistent();
    DenoiseImage colour = sanitizedColour(colourIn);
    DenoiseImage albedo = useAlbedo ? sanitizedAlbedo(albedoIn) : DenoiseImage();
    DenoiseImage normal = useNormal ? sanitizedNormal(normalIn) : DenoiseImage();
    DenoiseImage output(colour.width, colour.height);
    const std::size_t bytes = colour.rgb.size() * sizeof(float);
    const auto w = std::size_t(colour.width), h = std::size_t(colour.height);

    Handle filter = api.newFilter(m_device, "RT");
    std::vector<Handle> buffers;
    const auto cleanup = [&] {
        if (filter)
            api.releaseFilter(filter);
        for (Handle b : buffers)
            api.releaseBuffer(b);
    };
    try {
        api.check(m_device, "filter");
        if (!filter)
            throw std::runtime_error("OIDN: no RT filter");
        const auto bind = [&](const char* name, DenoiseImage& image, bool upload) {
            if (api.useBuffers()) {
                Handle b = api.newBuffer(m_device, bytes);
                api.check(m_device, "buffer");
                buffers.push_back(b);
                if (upload)
                    api.writeBuffer(b, 0, bytes, image.rgb.data());
                api.setFilterImage(filter, name, b, kFormatFloat3, w, h, 0, 0, 0);
            } else {
                api.setSharedFilterImage(filter, name, image.rgb.data(), kFormatFloat3, w, h, 0, 0, 0);
            }
        };
        bind("color", colour, true);
        if (useAlbedo)
            bind("albedo", albedo, true);
        if (useNormal)
            bind("normal", normal, true);
        bind("output", output, false);
        api.setFilterBool(filter, "hdr", true);
        api.commitFilter(filter);
        api.check(m_device, "commit");
        api.executeFilter(filter);
        api.check(m_device, "execute");
        if (api.useBuffers())
            api.readBuffer(buffers.back(), 0, bytes, output.rgb.data());
        api.check(m_device, "read");
    } catch (...) {
        cleanup();
        throw;
    }
    cleanup();
    return sanitizedColour(output);
}

} // namespace lucent
