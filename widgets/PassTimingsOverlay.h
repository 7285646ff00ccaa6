#pragma once
// The renderer's pass timings drawn over the viewport by Dear ImGui (its OpenGL 3 backend): a
// small window in the top-right corner with each pass's GPU and CPU milliseconds and a bar of
// its share of the frame. Display only: ImGui is given no input. It lives in the viewport's GL
// context: made in the first draw(), freed by release(), both with that context current. It
// keeps its own ImGui context and writes no imgui.ini.

#include <QCoreApplication>
#include <QRect>

struct ImGuiContext;

namespace lucent {

struct FrameTimings;

class PassTimingsOverlay
{
    Q_DECLARE_TR_FUNCTIONS(PassTimingsOverlay)
public:
    PassTimingsOverlay() = default;
    /// release() must have run (the GL objects need the context current).
    ~PassTimingsOverlay();
    PassTimingsOverlay(const PassTimingsOverlay&) = delete;
    PassTimingsOverlay& operator=(const PassTimingsOverlay&) = delete;

    /// Draws the window into framebuffer `fbo` of width x height device pixels; `scale` is the
    /// device pixel ratio. `softwareRasterizer` adds a line on what its GPU times mean. False
    /// when ImGui's GL backend could not start.
    bool draw(const FrameTimings& timings, unsigned fbo, int width, int height, float scale, bool softwareRasterizer);
    /// Frees the GL objects and the ImGui context (the GL context must be current).
    void release();
    /// Where the last draw() put the window, in device pixels from the top left; empty before.
    QRect lastRect() const { return m_rect; }

private:
    ImGuiContext* m_context = nullptr;
    bool m_backend = false; ///< ImGui_ImplOpenGL3_Init succeeded in this context
    QRect m_rect;
};

} // namespace lucent
