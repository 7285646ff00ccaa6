#pragma once
#include "Scene.h"

#include <QJsonObject>

namespace lucent {
/// The figures `lucent info --json` prints: nodes, meshes, triangles (world space, shown scene), materials,
/// textures, cameras, lights, animations, extensionsUsed.
QJsonObject sceneInfo(const Scene& scene);
} // namespace lucent
