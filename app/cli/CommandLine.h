#pragma once
// Headless subcommands of the lucent binary. They need no X server: rendering uses EGL.

namespace lucent {

/// Runs `lucent render|info|bench ...` when argv names a subcommand and returns its exit code;
/// returns -1 when argv is for the editor (no subcommand).
int runCommandLine(int argc, char** argv);

} // namespace lucent
