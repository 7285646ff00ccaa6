#pragma once
// EditorState <-> the glTF root extension LUCENT_editor:
//   {"view": {"matrix": [16 numbers, column-major view matrix], "yfov", "znear", "zfar",
//             "orthographic", "ymag"},
//    "render": {"exposure", "tonemapper" ("aces" or "agx"), "taa", "shadows", "shadowMapSize",
//               "rayTracedShadows", "highlightSelection", "frustumCulling",
//               "occlusionCulling", "multiDrawIndirect", "ssrHierarchical", "vxgi",
//               "coneTraceScale", "coneTemporalFrames", "bloom", "bloomThreshold",
//               "bloomStrength", "ssao", "ssaoRadius", "ssaoIntensity",
//               "voxelGrid": {"resolution", "automaticBounds", "min", "max", "anisotropic",
//                             "bounces", "followCamera"}},
//    "animation": clip index}
// Reading is forgiving: a value of the wrong type or out of range keeps its default, with a
// warning, so a hand-edited file still opens.
#include "document/Scene.h"

#include <string>
#include <vector>

namespace tinygltf {
class Value;
}

namespace lucent {

class EditorStateJson
{
public:
    static constexpr const char* kExtension = "LUCENT_editor";
    static tinygltf::Value write(const EditorState& state);
    static EditorState read(const tinygltf::Value& value, std::vector<std::string>* warnings);
};

} // namespace lucent
