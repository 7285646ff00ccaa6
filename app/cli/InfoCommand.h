#pragma once
#include "document/Scene.h"

#include <QJsonObject>

#include <string>
#include <vector>

namespace lucent {
/// `lucent info SCENE [--json]`
int runInfoCommand(const std::vector<std::string>& args);
/// The figures `lucent info --json` prints (also used by the tests).
QJsonObject sceneInfo(const Scene& scene);
} // namespace lucent
