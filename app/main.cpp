// lucent: the editor, or a headless subcommand (render, info) when the first argument names one.
#include "EditorMain.h"
#include "cli/CommandLine.h"

int main(int argc, char** argv)
{
    int rc = lucent::runCommandLine(argc, argv);
    if (rc >= 0)
        return rc;
    return lucent::runEditor(argc, argv, argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString());
}
