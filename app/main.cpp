// lucent: the editor, or a headless subcommand (render, info, bench) when the first argument names one.
#include "EditorMain.h"
#include "cli/CommandLine.h"

#include <cstdio>
#include <cstdlib>

namespace {
/// Qt aborts with a plugin error when the editor starts without a display; say what to do instead.
bool editorCanStart()
{
    auto set = [](const char* name) { const char* v = std::getenv(name); return v && *v; };
    return set("DISPLAY") || set("WAYLAND_DISPLAY") || set("QT_QPA_PLATFORM");
}
} // namespace

int main(int argc, char** argv)
{
    int rc = lucent::runCommandLine(argc, argv);
    if (rc >= 0)
        return rc;
    if (!editorCanStart()) {
        std::fprintf(stderr, "lucent: no display (DISPLAY and WAYLAND_DISPLAY are unset), so the editor cannot open.\n"
                             "  For a headless image: lucent render [SCENE] -o image.png\n"
                             "  Or set QT_QPA_PLATFORM=offscreen.\n");
        return 2;
    }
    return lucent::runEditor(argc, argv, argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString());
}
