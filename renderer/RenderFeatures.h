#pragma once
// What the raster renderer can do on this GL, said in one place: every effect #9 names with
// its state (on, off, or not built yet) and every optional GL extension path with whether it
// is in use, absent (and what runs instead) or present but not used by any pass yet. `lucent
// info --gpu` prints it and the editor's status bar shows the active paths. When a pass or a
// path is added, this list is where it becomes visible; it holds no guesses about the GL: the
// extension states come from GlCapabilities::probe().
#include "GlCapabilities.h"
#include "RenderSettings.h"

#include <string>
#include <vector>

namespace lucent {

struct RenderFeature
{
    enum class State
    {
        On,          ///< an effect that is built and turned on in the settings given
        Off,         ///< built, turned off
        NotBuilt,    ///< on IDKEngine's list, not in Lucent yet
        Active,      ///< an optional path this GL has and a pass uses
        Fallback,    ///< an optional path this GL lacks: the fallback (detail) runs instead
        Unused,      ///< an extension this GL has that no pass uses yet
        Absent,      ///< an extension this GL lacks that no pass uses yet
    };
    std::string id;     ///< stable, lower case: "bloom", "GL_NV_conservative_raster"
    State state = State::Off;
    std::string detail; ///< what it does, or what runs in its place
};

class RenderFeatures
{
public:
    /// Every effect, its state under `settings`.
    static std::vector<RenderFeature> effects(const RenderSettings& settings, const GlCapabilities& caps);
    /// Every optional extension path.
    static std::vector<RenderFeature> optionalPaths(const GlCapabilities& caps);
    /// The optional paths that are active, comma-separated ("" when none: all fallbacks).
    static std::string activeSummary(const GlCapabilities& caps);
    /// "on", "off", "not built", "active", "fallback", "unused", "absent".
    static const char* stateName(RenderFeature::State state);
};

} // namespace lucent
