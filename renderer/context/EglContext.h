#pragma once
// A headless OpenGL 4.5 core context on EGL's surfaceless platform: no X server, no window.
// Used by the CLI, the renderer tests and the path-trace dock's GPU worker; rendering goes to
// framebuffer objects. Contexts on several threads may live at once (each current on its own).

#include <memory>
#include <string>

namespace lucent {

class EglContext
{
public:
    /// Creates and makes current a GL 4.5 core context; throws std::runtime_error on failure.
    EglContext();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void makeCurrent();
    /// "4.5 (Core Profile) Mesa 22.3.6" and the like.
    std::string description() const;

private:
    void create();

    struct State;
    std::unique_ptr<State> m_state;
};

} // namespace lucent
