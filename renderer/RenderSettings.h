#pragma once

namespace lucent {

/// User-tunable render settings (saved with the document from #3 on).
struct RenderSettings
{
    float exposure = 1.0f;
    bool shadows = true;
    int shadowMapSize = 2048;
    bool highlightSelection = true;
};

/// Which parts of a RenderScene changed since the last upload (RenderSceneBuilder fills it).
enum RenderChange : unsigned {
    RenderChangeGeometry = 1u << 0,
    RenderChangeInstances = 1u << 1,
    RenderChangeMaterials = 1u << 2,
    RenderChangeTextures = 1u << 3,
    RenderChangeLights = 1u << 4,
    RenderChangeAll = 0xffu,
};

/// Figures of the last frame, for the status bar and benchmarks.
struct FrameStats
{
    int drawCalls = 0;
    long long triangles = 0;
    double cpuMs = 0.0;
};

} // namespace lucent
