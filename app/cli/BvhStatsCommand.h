#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent bench bvh [SCENE] [--quality fast|medium|high] [--json]`: the scene's BVHs as the
/// path tracer and picking get them (a BLAS per mesh, a TLAS over instances), with each tree's
/// statistics (SAH with its formula and constants, EPO, nodes, leaves, depth, traversal stack,
/// bytes per triangle) and build time. What the BVH debug view shows, for the command line.
int runBvhStatsCommand(const std::vector<std::string>& args);
} // namespace lucent
