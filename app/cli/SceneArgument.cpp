#include "SceneArgument.h"

#include "document/DefaultScene.h"
#include "io/SceneImporter.h"

#include <charconv>
#include <cstdio>

namespace lucent {

bool loadSceneArgument(const std::string& path, Scene* out)
{
    if (path.empty()) {
        *out = makeDefaultScene();
        return true;
    }
    ImportResult r = SceneImporter::load(path);
    for (const std::string& w : r.warnings)
        std::fprintf(stderr, "lucent: warning: %s\n", w.c_str());
    if (!r.ok) {
        std::fprintf(stderr, "lucent: error: %s\n", r.error.c_str());
        return false;
    }
    *out = std::move(r.scene);
    return true;
}

bool parsePositive(const std::string& text, int* out)
{
    int v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v <= 0)
        return false;
    *out = v;
    return true;
}

} // namespace lucent
