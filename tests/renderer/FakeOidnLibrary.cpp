// A stand-in for libOpenImageDenoise with just the C API surface OidnLibrary resolves, so that the
// dlopen route is exercised where OIDN is not installed. Built twice: FAKE_OIDN_API 2 exports the
// OIDN 2 names (buffers, oidnSetFilterBool, oidnGetDeviceInt), 1 the OIDN 1 names (shared images,
// oidnSetFilter1b, oidnGetDevice1i). Its "denoising" copies colour to output, and it records
// what it was given for the test to read back through fakeOidnLastCall(). With FAKE_OIDN_FAIL set
// in the environment, executing a filter raises a device error.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

struct Image
{
    float* data = nullptr;
    std::size_t width = 0, height = 0;
};

struct Filter
{
    std::map<std::string, Image> images;
    bool hdr = false;
};

std::string g_error;
std::string g_lastCall = "none";

} // namespace

extern "C" {

__attribute__((visibility("default"))) const char* fakeOidnLastCall() { return g_lastCall.c_str(); }

__attribute__((visibility("default"))) void* oidnNewDevice(int) { return new int(0); }
__attribute__((visibility("default"))) void oidnCommitDevice(void*) {}
__attribute__((visibility("default"))) void oidnReleaseDevice(void* d) { delete static_cast<int*>(d); }
__attribute__((visibility("default"))) int oidnGetDeviceError(void*, const char** message)
{
    if (g_error.empty()) {
        if (message)
            *message = nullptr;
        return 0;
    }
    static std::string reported;
    reported = g_error;
    g_error.clear();
    if (message)
        *message = reported.c_str();
    return 1;
}

#if FAKE_OIDN_API == 2
__attribute__((visibility("default"))) int oidnGetDeviceInt(void*, const char* name)
#else
__attribute__((visibility("default"))) int oidnGetDevice1i(void*, const char* name)
#endif
{
    return std::strcmp(name, "version") == 0 ? (FAKE_OIDN_API == 2 ? 20301 : 10402) : 0;
}

__attribute__((visibility("default"))) void* oidnNewFilter(void*, const char* type)
{
    if (std::strcmp(type, "RT") != 0) {
        g_error = "unknown filter type";
        return nullptr;
    }
    return new Filter;
}

#if FAKE_OIDN_API == 2
__attribute__((visibility("default"))) void oidnSetFilterBool(void* f, const char* name, bool value)
#else
__attribute__((visibility("default"))) void oidnSetFilter1b(void* f, const char* name, bool value)
#endif
{
    if (std::strcmp(name, "hdr") == 0)
        static_cast<Filter*>(f)->hdr = value;
}

__attribute__((visibility("default"))) void oidnCommitFilter(void*) {}

__attribute__((visibility("default"))) void oidnExecuteFilter(void* fp)
{
    Filter* f = static_cast<Filter*>(fp);
    if (std::getenv("FAKE_OIDN_FAIL")) {
        g_error = "fake failure";
        return;
    }
    const auto colour = f->images.find("color"), output = f->images.find("output");
    if (colour == f->images.end() || output == f->images.end() || colour->second.width != output->second.width ||
        colour->second.height != output->second.height) {
        g_error = "color and output images required";
        return;
    }
    std::memcpy(output->second.data, colour->second.data, colour->second.width * colour->second.height * 3 * sizeof(float));
    g_lastCall = "api" + std::to_string(FAKE_OIDN_API) + " images=";
    for (const auto& [name, image] : f->images)
        g_lastCall += name + ",";
    g_lastCall += " hdr=" + std::to_string(int(f->hdr)) + " size=" + std::to_string(colour->second.width) + "x" +
                  std::to_string(colour->second.height);
}

__attribute__((visibility("default"))) void oidnReleaseFilter(void* f) { delete static_cast<Filter*>(f); }

#if FAKE_OIDN_API == 2
__attribute__((visibility("default"))) void* oidnNewBuffer(void*, std::size_t bytes) { return new std::vector<char>(bytes); }
__attribute__((visibility("default"))) void oidnWriteBuffer(void* b, std::size_t offset, std::size_t bytes, const void* src)
{
    std::memcpy(static_cast<std::vector<char>*>(b)->data() + offset, src, bytes);
}
__attribute__((visibility("default"))) void oidnReadBuffer(void* b, std::size_t offset, std::size_t bytes, void* dst)
{
    std::memcpy(dst, static_cast<std::vector<char>*>(b)->data() + offset, bytes);
}
__attribute__((visibility("default"))) void oidnReleaseBuffer(void* b) { delete static_cast<std::vector<char>*>(b); }
__attribute__((visibility("default"))) void oidnSetFilterImage(void* f, const char* name, void* buffer, int format, std::size_t w,
                                                               std::size_t h, std::size_t, std::size_t, std::size_t)
{
    if (format != 3) {
        g_error = "format";
        return;
    }
    static_cast<Filter*>(f)->images[name] = Image{reinterpret_cast<float*>(static_cast<std::vector<char>*>(buffer)->data()), w, h};
}
#else
__attribute__((visibility("default"))) void oidnSetSharedFilterImage(void* f, const char* name, void* data, int format,
                                                                     std::size_t w, std::size_t h, std::size_t, std::size_t,
                                                                     std::size_t)
{
    if (format != 3) {
        g_error = "format";
        return;
    }
    static_cast<Filter*>(f)->images[name] = Image{static_cast<float*>(data), w, h};
}
#endif

} // extern "C"
