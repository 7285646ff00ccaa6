#include "SurfaceFormat.h"

#include <QSurfaceFormat>

namespace lucent {

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    // The renderer draws into its own multisampled/HDR targets and tonemaps into the widget's
    // FBO, so the widget itself needs no samples.
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
}

} // namespace lucent
