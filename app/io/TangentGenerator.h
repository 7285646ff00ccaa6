#pragma once
// Per-vertex tangents for meshes that come without them, following the MikkTSpace conventions
// (Mikkelsen 2008): per-corner tangents projected into the vertex normal's plane and weighted
// by the corner angle, handedness from the UV winding, and vertices split where corners of
// opposite handedness meet, so normal maps baked against MikkTSpace decode as authored.
#include "document/Scene.h"

namespace lucent {

class TangentGenerator
{
public:
    /// Fills p.tangents (xyz unit, w = +1 or -1). Needs triangles with normals and TEXCOORD_0;
    /// returns false (and leaves p alone) otherwise. May append vertices (a handedness split).
    static bool generate(Primitive& p);
};

} // namespace lucent
