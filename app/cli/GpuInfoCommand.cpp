#include "GpuInfoCommand.h"

#include "RenderFeatures.h"
#include "SceneArgument.h"
#include "context/EglContext.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <exception>

namespace lucent {

namespace {
QJsonArray toJson(const std::vector<RenderFeature>& features)
{
    QJsonArray out;
    for (const RenderFeature& f : features)
        out.append(QJsonObject{{"id", QString::fromStdString(f.id)},
                               {"state", QString::fromLatin1(RenderFeatures::stateName(f.state))},
                               {"detail", QString::fromStdString(f.detail)}});
    return out;
}

void print(const char* title, const std::vector<RenderFeature>& features)
{
    std::printf("\n%s\n", title);
    for (const RenderFeature& f : features)
        std::printf("  %-36s %-10s %s\n", f.id.c_str(), RenderFeatures::stateName(f.state), f.detail.c_str());
}
} // namespace

int runGpuInfoCommand(const std::vector<std::string>& args)
{
    bool json = false;
    std::string path;
    for (const std::string& a : args) {
        if (a == "--gpu")
            continue;
        if (a == "--json") {
            json = true;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "lucent info --gpu: unknown option %s\n", a.c_str());
            return 2;
        } else if (path.empty()) {
            path = a;
        } else {
            std::fprintf(stderr, "lucent info --gpu: more than one scene given\n");
            return 2;
        }
    }
    Scene scene;
    if (!loadSceneArgument(path, &scene))
        return 1;
    GlCapabilities caps;
    try {
        EglContext context;
        caps = GlCapabilities::probe();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent info --gpu: no GL context: %s\n", e.what());
        return 1;
    }
    const RenderSettings& settings = scene.editor.render;
    const std::vector<RenderFeature> effects = RenderFeatures::effects(settings, caps);
    const std::vector<RenderFeature> paths = RenderFeatures::optionalPaths(caps);
    if (json) {
        const QJsonObject o{{"glVersion", QString::fromStdString(caps.version)},
                            {"glRenderer", QString::fromStdString(caps.renderer)},
                            {"glVendor", QString::fromStdString(caps.vendor)},
                            {"softwareRasterizer", caps.softwareRasterizer},
                            {"settingsFrom", path.empty() ? QStringLiteral("defaults") : QString::fromStdString(path)},
                            {"effects", toJson(effects)},
                            {"optionalPaths", toJson(paths)},
                            {"activePaths", QString::fromStdString(RenderFeatures::activeSummary(caps))}};
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Indented).constData());
        return 0;
    }
    std::printf("GL        %s\nrenderer  %s%s\nvendor    %s\n", caps.version.c_str(), caps.renderer.c_str(),
                caps.softwareRasterizer ? " (software: the CPU renders)" : "", caps.vendor.c_str());
    print(path.empty() ? "Effects (default render settings):" : ("Effects (as saved in " + path + "):").c_str(), effects);
    print("Optional GL paths:", paths);
    const std::string active = RenderFeatures::activeSummary(caps);
    std::printf("\nactive optional paths: %s\n", active.empty() ? "none (every fallback runs)" : active.c_str());
    return 0;
}

} // namespace lucent
