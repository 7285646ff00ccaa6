#pragma once

namespace lucent {

/// Makes a GL 4.5 core context (24-bit depth, 8-bit stencil) the default for every
/// QOpenGLWidget. Must run before the QApplication is constructed: Qt reads the default
/// format when it creates the first window's platform integration.
void setDefaultSurfaceFormat();

} // namespace lucent
