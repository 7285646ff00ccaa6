#include "PassTimingsOverlay.h"

#include <glad/gl.h>

#include "gl/GpuTimer.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>

namespace lucent {

namespace {
// The renderer's pass ids (Renderer.cpp) and what the window calls them.
struct PassLabel
{
    const char* id;
    const char* label;
};
constexpr PassLabel kLabels[] = {
    {"shadows", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Shadow maps")},
    {"cull", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Frustum cull")},
    {"gbuffer", QT_TRANSLATE_NOOP("PassTimingsOverlay", "G-buffer")},
    {"occlusion", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Occlusion cull")},
    {"gbuffer (uncovered)", QT_TRANSLATE_NOOP("PassTimingsOverlay", "G-buffer, uncovered")},
    {"ssao", QT_TRANSLATE_NOOP("PassTimingsOverlay", "SSAO")},
    {"lighting", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Lighting")},
    {"voxelize", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Voxelize")},
    {"conetrace", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Cone trace")},
    {"forward", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Blended")},
    {"oit resolve", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Transparency resolve")},
    {"atmosphere", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Sky")},
    {"ssr", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Reflections")},
    {"volumetric", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Fog")},
    {"taa", QT_TRANSLATE_NOOP("PassTimingsOverlay", "TAA")},
    {"upscale", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Upscale")},
    {"bloom", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Bloom")},
    {"tonemap", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Tonemap")},
    {"overlay", QT_TRANSLATE_NOOP("PassTimingsOverlay", "Overlays")},
};
} // namespace

PassTimingsOverlay::~PassTimingsOverlay()
{
    // Without a current context only the ImGui context can go; the viewport calls release()
    // first, so this finds nothing left.
    if (m_context && !m_backend)
        ImGui::DestroyContext(m_context);
}

void PassTimingsOverlay::release()
{
    if (!m_context)
        return;
    ImGui::SetCurrentContext(m_context);
    if (m_backend)
        ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(m_context);
    m_context = nullptr;
    m_backend = false;
    m_rect = {};
}

bool PassTimingsOverlay::draw(const FrameTimings& timings, unsigned fbo, int width, int height, float scale,
                              bool softwareRasterizer)
{
    if (!m_context) {
        m_context = ImGui::CreateContext();
        ImGui::SetCurrentContext(m_context);
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr; // no imgui.ini beside the user's files
        io.LogFilename = nullptr;
        io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
        ImGui::StyleColorsDark();
        // The backend loads its GL functions itself (libGL through its own loader): they reach
        // whichever context is current, here the widget's.
        m_backend = ImGui_ImplOpenGL3_Init("#version 410 core");
    }
    if (!m_backend)
        return false;
    ImGui::SetCurrentContext(m_context);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.FontGlobalScale = std::max(scale, 1.0f);
    io.DeltaTime = 1.0f / 60.0f; // nothing here animates; ImGui only needs it above zero
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();

    const float margin = 8.0f * io.FontGlobalScale;
    ImGui::SetNextWindowPos(ImVec2(float(width) - margin, margin), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.78f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
    const QByteArray title = (tr("Pass timings") + QStringLiteral("###passTimings")).toUtf8();
    ImGui::Begin(title.constData(), nullptr, flags);
    if (timings.frame == 0) {
        ImGui::TextUnformatted(tr("Waiting for the first frame's timings").toUtf8().constData());
    } else if (ImGui::BeginTable("passes", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
        const QByteArray pass = tr("Pass").toUtf8(), gpu = tr("GPU ms").toUtf8(), cpu = tr("CPU ms").toUtf8(),
                         share = tr("Share").toUtf8();
        ImGui::TableSetupColumn(pass.constData());
        ImGui::TableSetupColumn(gpu.constData());
        ImGui::TableSetupColumn(cpu.constData());
        ImGui::TableSetupColumn(share.constData());
        ImGui::TableHeadersRow();
        const float barWidth = 90.0f * io.FontGlobalScale;
        for (const PassTiming& p : timings.passes) {
            QString label = QString::fromStdString(p.name);
            for (const PassLabel& l : kLabels)
                if (p.name == l.id)
                    label = tr(l.label);
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(label.toUtf8().constData());
            ImGui::TableNextColumn();
            ImGui::Text("%8.3f", p.gpuMs);
            ImGui::TableNextColumn();
            ImGui::Text("%8.3f", p.cpuMs);
            ImGui::TableNextColumn();
            const float fraction = timings.gpuMs > 0.0 ? float(p.gpuMs / timings.gpuMs) : 0.0f;
            ImGui::ProgressBar(std::clamp(fraction, 0.0f, 1.0f), ImVec2(barWidth, 0.0f), "");
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(tr("Frame").toUtf8().constData());
        ImGui::TableNextColumn();
        ImGui::Text("%8.3f", timings.gpuMs);
        ImGui::TableNextColumn();
        ImGui::Text("%8.3f", timings.cpuMs);
        ImGui::EndTable();
        if (!timings.gpuQueries)
            ImGui::TextUnformatted(tr("No GPU timer queries: GPU ms are the CPU clock's").toUtf8().constData());
        else if (softwareRasterizer)
            ImGui::TextUnformatted(
                tr("Software rasterizer: draws are timed as submitted, not as rasterized").toUtf8().constData());
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    m_rect = QRect(int(pos.x), int(pos.y), int(size.x + 0.999f), int(size.y + 0.999f));
    ImGui::End();
    ImGui::Render();

    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return true;
}

} // namespace lucent
