#pragma once
#include "document/Scene.h"

#include <string>

namespace lucent {
/// Loads SCENE for a subcommand (the built-in scene when `path` is empty), printing warnings to
/// stderr. Returns false with the error printed.
bool loadSceneArgument(const std::string& path, Scene* out);
/// Parses a positive integer option value; false on junk.
bool parsePositive(const std::string& text, int* out);
} // namespace lucent
