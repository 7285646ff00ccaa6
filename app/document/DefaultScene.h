#pragma once
#include "Scene.h"

namespace lucent {

/// The built-in scene shown when no file is given: a lit room with a few objects and materials,
/// authored in code (no asset files), with a camera, a sun, a point and a spot light.
Scene makeDefaultScene();

} // namespace lucent
