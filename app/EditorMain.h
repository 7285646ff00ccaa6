#pragma once
#include <QString>

namespace lucent {

/// Runs the editor: creates the QApplication, installs the translation matching the user's
/// locale, shows the main window with `fileToOpen` (or the default scene when empty or when it
/// fails to open) and runs the event loop. Returns the application's exit code.
int runEditor(int argc, char** argv, const QString& fileToOpen);

} // namespace lucent
