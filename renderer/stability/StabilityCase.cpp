#include "StabilityCase.h"

#include "StabilityCases.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace lucent {

void StabilityCaseResult::add(const std::string& method, const std::string& quantity, double value)
{
    StabilityMeasure m;
    m.method = method;
    m.quantity = quantity;
    m.value = value;
    m.why = "no bound recorded (StabilityBounds.cpp)";
    for (const StabilityBound& b : stabilityBounds())
        if (b.caseId == id && b.method == method && b.quantity == quantity) {
            m.bounded = true;
            m.lo = b.lo;
            m.hi = b.hi;
            m.why = b.why;
        }
    measures.push_back(m);
}

const StabilityMeasure* StabilityCaseResult::find(const std::string& method, const std::string& quantity) const
{
    for (const StabilityMeasure& m : measures)
        if (m.method == method && m.quantity == quantity)
            return &m;
    return nullptr;
}

double StabilityCaseResult::value(const std::string& method, const std::string& quantity) const
{
    const StabilityMeasure* m = find(method, quantity);
    return m ? m->value : std::numeric_limits<double>::quiet_NaN();
}

StabilityCaseResult runStabilityCase(const StabilityCase& c, MethodRenderer& renderer)
{
    const auto t = std::chrono::steady_clock::now();
    StabilityCaseResult r = c.run(renderer);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    return r;
}

const std::vector<StabilityCase>& stabilityCases()
{
    static const std::vector<StabilityCase> cases = {
        {"thin-wall-leak", stability::thinWallLeak},
        {"sub-voxel-fence", stability::subVoxelFence},
        {"tiny-bright-light", stability::tinyBrightLight},
        {"emissive-only", stability::emissiveOnly},
        {"degenerate-triangles", stability::degenerateTriangles},
        {"far-from-origin", stability::farFromOrigin},
        {"coplanar-faces", stability::coplanarFaces},
        {"nan-inputs", stability::nanInputs},
        {"empty-scene", stability::emptyScene},
        {"camera-inside-geometry", stability::cameraInsideGeometry},
        {"inverted-hull-outline", stability::invertedHullOutline},
    };
    return cases;
}

} // namespace lucent
