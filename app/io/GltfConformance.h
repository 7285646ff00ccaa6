#pragma once
// Repairs the values glTF 2.0 forbids but real files carry (the Khronos glTF-Validator reports
// them as errors): zero or non-unit normals and tangents, tangent handedness other than +-1,
// skin weights that do not sum to one, animation key times that do not strictly increase, and
// materials whose clearcoat normal map has no tangent space to work in. Also clears the joint
// index of zero weights (the spec's SHOULD).
//
// The importers run it so the document only ever holds conforming data (and a save reloads
// equal); the exporter runs it again for whatever the editor produced since. Values that already
// conform are left bit for bit, so repairing twice changes nothing.
#include "document/Scene.h"

#include <optional>
#include <vector>

namespace lucent {

class GltfConformance
{
public:
    /// Repairs every mesh and animation of the scene in place.
    static void repair(Scene& scene);
    /// A repaired copy of `p` (drawn with `material`, may be null), or nothing when it conforms.
    static std::optional<Primitive> repaired(const Primitive& p, const Material* material);
    /// Key times made strictly increasing: a repeated time moves up by the smallest float step.
    static std::vector<float> increasingTimes(const std::vector<float>& times);
};

} // namespace lucent
