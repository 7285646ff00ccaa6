#pragma once
// The stability suite's cases (one function each) and what they share. Light transport cases are
// in LightTransportCases.cpp, geometry and input cases in GeometryCases.cpp.

#include "MethodRenderer.h"
#include "StabilityCase.h"

#include <cstdio>
#include <string>

namespace lucent::stability {

StabilityCaseResult thinWallLeak(MethodRenderer& r);
StabilityCaseResult subVoxelFence(MethodRenderer& r);
StabilityCaseResult tinyBrightLight(MethodRenderer& r);
StabilityCaseResult emissiveOnly(MethodRenderer& r);
StabilityCaseResult degenerateTriangles(MethodRenderer& r);
StabilityCaseResult farFromOrigin(MethodRenderer& r);
StabilityCaseResult coplanarFaces(MethodRenderer& r);
StabilityCaseResult nanInputs(MethodRenderer& r);
StabilityCaseResult emptyScene(MethodRenderer& r);
StabilityCaseResult cameraInsideGeometry(MethodRenderer& r);
StabilityCaseResult invertedHullOutline(MethodRenderer& r);

/// A converged path-traced image: CPU, `spp` passes, a seed none of the judged renders uses.
MethodImage reference(MethodRenderer& r, const RenderScene& scene, const RenderCamera& camera, int spp);
/// At the suite's image size.
MethodImage renderAt(MethodRenderer& r, const RenderScene& scene, const RenderCamera& camera, const MethodSpec& m);
/// Relative MSE over RGB (metrics::relativeMse).
double relMse(const MethodImage& image, const MethodImage& reference);
/// printf into a std::string.
template <class... Args>
std::string format(const char* f, Args... args)
{
    char buf[1024];
    std::snprintf(buf, sizeof buf, f, args...);
    return buf;
}
} // namespace lucent::stability
