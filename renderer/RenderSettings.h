#pragma once

namespace lucent {

/// User-tunable render settings (saved with the document from #3 on).
struct RenderSettings
{
    float exposure = 1.0f;
    bool shadows = true;
    int shadowMapSize = 2048;
    bool highlightSelection = true;
    bool operator==(const RenderSettings&) const = default;
};

/// Figures of the last frame, for the status bar and benchmarks.
struct FrameStats
{
    int drawCalls = 0;
    long long triangles = 0;
    double cpuMs = 0.0;
};

} // namespace lucent
