#include "GlPathsLabel.h"

#include "RenderFeatures.h"
#include "Renderer.h"
#include "Viewport.h"

namespace lucent {

GlPathsLabel::GlPathsLabel(Viewport* viewport, QWidget* parent) : QLabel(parent), m_viewport(viewport)
{
    setObjectName(QStringLiteral("glPathsLabel"));
    setContentsMargins(6, 0, 6, 0);
    hide();
    // Checked on every frame, rebuilt only for a renderer not shown yet: a context lost and
    // made again, the viewport moved to another window, brings a new one, possibly on another GL.
    connect(viewport, &Viewport::frameRendered, this, &GlPathsLabel::showRendererPaths);
    connect(viewport, &Viewport::rendererFailed, this, [this] {
        m_shown = nullptr;
        setText(tr("GL paths: no renderer"));
        setToolTip(m_viewport->rendererError());
        show();
    });
}

QString GlPathsLabel::pathsText(const GlCapabilities& caps)
{
    const std::string active = RenderFeatures::activeSummary(caps);
    return active.empty() ? tr("GL paths: none (fallbacks)") : tr("GL paths: %1").arg(QString::fromStdString(active));
}

QString GlPathsLabel::pathsToolTip(const GlCapabilities& caps)
{
    QStringList lines{tr("Optional OpenGL paths on %1:").arg(QString::fromStdString(caps.renderer))};
    for (const RenderFeature& path : RenderFeatures::optionalPaths(caps))
        lines << QStringLiteral("%1: %2 (%3)")
                     .arg(QString::fromStdString(path.id), QString::fromLatin1(RenderFeatures::stateName(path.state)),
                          QString::fromStdString(path.detail));
    return lines.join(QLatin1Char('\n'));
}

void GlPathsLabel::showRendererPaths()
{
    const Renderer* renderer = m_viewport->renderer();
    if (!renderer || (renderer == m_shown && renderer->capabilities().renderer == m_shownGl && !isHidden()))
        return;
    m_shown = renderer;
    m_shownGl = renderer->capabilities().renderer;
    setText(pathsText(renderer->capabilities()));
    setToolTip(pathsToolTip(renderer->capabilities()));
    show();
}

} // namespace lucent
