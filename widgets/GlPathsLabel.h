#pragma once
// The status bar's "GL paths" panel: which optional GL extension paths the viewport's renderer
// uses on this GL (RenderFeatures::activeSummary), every path and its state in the tooltip.
// The renderer exists only once the viewport's GL context is up, so the label fills in on the
// first frame; until then it stays hidden.

#include <QLabel>

#include <string>

namespace lucent {

struct GlCapabilities;
class Renderer;
class Viewport;

class GlPathsLabel : public QLabel
{
    Q_OBJECT
public:
    explicit GlPathsLabel(Viewport* viewport, QWidget* parent = nullptr);

    /// "GL paths: A, B", or "GL paths: none (fallbacks)" where every path falls back.
    static QString pathsText(const GlCapabilities& caps);
    /// One line per optional path: its extension, state and what runs.
    static QString pathsToolTip(const GlCapabilities& caps);

private:
    /// The viewport's renderer's paths, when it has one.
    void showRendererPaths();

    Viewport* m_viewport;
    const Renderer* m_shown = nullptr; ///< the renderer the label was last filled from
    std::string m_shownGl;             ///< and its GL_RENDERER
};

} // namespace lucent
