#include "EglContext.h"

#include <glad/gl.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <map>
#include <mutex>
#include <stdexcept>

namespace lucent {

struct EglContext::State
{
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

namespace {
GLADapiproc loadProc(const char* name)
{
    return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name));
}

// An EGLDisplay is one per platform and device in a process, and eglTerminate ends it for every
// context on it: contexts on several threads (the path-trace dock's worker beside a test's or
// another dock's) share it, so only the last one to go terminates it.
std::mutex displayMutex;
std::map<EGLDisplay, int> displayUsers;

void releaseDisplay(EGLDisplay display)
{
    std::lock_guard lock(displayMutex);
    if (--displayUsers[display] == 0) {
        displayUsers.erase(display);
        eglTerminate(display);
    }
}
} // namespace

EglContext::EglContext() : m_state(std::make_unique<State>())
{
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay)
        m_state->display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (m_state->display == EGL_NO_DISPLAY)
        m_state->display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (m_state->display == EGL_NO_DISPLAY)
        throw std::runtime_error("EGL: no display (is Mesa's EGL installed?)");
    EGLint major = 0, minor = 0;
    {
        std::lock_guard lock(displayMutex);
        if (!eglInitialize(m_state->display, &major, &minor))
            throw std::runtime_error("EGL: eglInitialize failed");
        ++displayUsers[m_state->display];
    }
    try {
        create();
    } catch (...) {
        if (m_state->context != EGL_NO_CONTEXT) {
            eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(m_state->display, m_state->context);
        }
        releaseDisplay(m_state->display);
        throw;
    }
}

void EglContext::create()
{
    if (!eglBindAPI(EGL_OPENGL_API))
        throw std::runtime_error("EGL: desktop OpenGL is not available");
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    m_state->context = eglCreateContext(m_state->display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (m_state->context == EGL_NO_CONTEXT)
        throw std::runtime_error("EGL: cannot create an OpenGL 4.5 core context");
    makeCurrent();
    if (!gladLoadGL(loadProc))
        throw std::runtime_error("EGL: cannot load OpenGL functions");
}

EglContext::~EglContext()
{
    if (m_state->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (m_state->context != EGL_NO_CONTEXT)
            eglDestroyContext(m_state->display, m_state->context);
        releaseDisplay(m_state->display);
    }
}

void EglContext::makeCurrent()
{
    if (!eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_state->context))
        throw std::runtime_error("EGL: eglMakeCurrent failed");
}

std::string EglContext::description() const
{
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(v ? v : "?") + " on " + (r ? r : "?");
}

} // namespace lucent
