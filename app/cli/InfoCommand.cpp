#include "InfoCommand.h"

#include "GpuInfoCommand.h"
#include "MemoryReportCommand.h"
#include "SceneArgument.h"
#include "document/SceneInfo.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cstdio>

namespace lucent {

int runInfoCommand(const std::vector<std::string>& args)
{
    if (std::find(args.begin(), args.end(), "--gpu") != args.end())
        return runGpuInfoCommand(args);
    if (std::find(args.begin(), args.end(), "--memory") != args.end()) {
        std::vector<std::string> rest;
        std::copy_if(args.begin(), args.end(), std::back_inserter(rest), [](const std::string& a) { return a != "--memory"; });
        return runMemoryReportCommand(rest);
    }
    bool json = false;
    std::string path;
    for (const std::string& a : args) {
        if (a == "--json")
            json = true;
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "lucent info: unknown option %s\n", a.c_str());
            return 2;
        } else if (path.empty())
            path = a;
        else {
            std::fprintf(stderr, "lucent info: more than one scene given\n");
            return 2;
        }
    }
    if (path.empty()) {
        std::fprintf(stderr, "lucent info: a SCENE file is required\n");
        return 2;
    }
    Scene scene;
    if (!loadSceneArgument(path, &scene))
        return 1;
    QJsonObject info = sceneInfo(scene);
    if (json) {
        std::printf("%s\n", QJsonDocument(info).toJson(QJsonDocument::Compact).constData());
        return 0;
    }
    for (const char* key : {"nodes", "meshes", "triangles", "materials", "textures", "cameras", "lights", "animations"})
        std::printf("%-12s %lld\n", key, info[key].toVariant().toLongLong());
    std::printf("%-12s %lld (showing %s)\n", "scenes", info["scenes"].toVariant().toLongLong(),
                info["scene"].toString().isEmpty() ? "the default" : ("\"" + info["scene"].toString() + "\"").toUtf8().constData());
    std::printf("%-12s", "extensions");
    for (const auto& e : info["extensionsUsed"].toArray())
        std::printf(" %s", e.toString().toUtf8().constData());
    std::printf("\n");
    return 0;
}

} // namespace lucent
