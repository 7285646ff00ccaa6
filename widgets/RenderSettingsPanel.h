#pragma once
// The document's render settings, every effect switchable (the inspector's Render tab): exposure,
// tonemapper, TAA and the render scale, shadows, VXGI, bloom, SSAO, culling, the selection highlight. Each change is a
// SetRenderSettingsCommand (one spin-box session, one undo step); the controls show the document's
// settings again after every change, undo and load. A section's controls are disabled while its
// effect is off.

#include "document/Document.h"

#include <QWidget>

#include <functional>
#include <vector>

class QCheckBox;
class QFormLayout;
class QGroupBox;
class QSpinBox;

namespace lucent {

class SessionSpinBox;

class RenderSettingsPanel : public QWidget
{
    Q_OBJECT
public:
    explicit RenderSettingsPanel(Document* document, QWidget* parent = nullptr);

    /// Shows the document's settings (connected to its changes; public for tests).
    void refresh();

protected:
    /// Wheel turns over a control that has no focus scroll the panel instead of editing.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// Gives `control` the wheel rule above: scrolling down the tab must not change values.
    void guardWheel(QWidget* control);
    /// A section whose title is the effect's switch: its controls are disabled while unchecked.
    QGroupBox* addSection(const QString& title, const QString& name, bool RenderSettings::*on);
    QGroupBox* addGroup(const QString& title);
    QCheckBox* addCheck(QFormLayout* form, const QString& text, const QString& name, bool RenderSettings::*field);
    SessionSpinBox* addNumber(QFormLayout* form, const QString& label, const QString& name,
                              float RenderSettings::*field, double minimum, double maximum, double step);
    /// RenderSettings::renderScale in percent, and a line saying what fills the missing pixels.
    void addRenderScale(QFormLayout* form);
    QSpinBox* addInteger(QFormLayout* form, const QString& label, const QString& name, int RenderSettings::*field,
                    int minimum, int maximum);
    /// Pushes the document's settings with `edit` applied, unless that changes nothing.
    void change(const std::function<void(RenderSettings&)>& edit, int interaction = 0);

    Document* m_document;
    /// One per control: shows its field of the document's settings without emitting an edit.
    std::vector<std::function<void(const RenderSettings&)>> m_refreshers;
    std::vector<SessionSpinBox*> m_sessions; ///< ended on a load: a new scene starts new steps
};

} // namespace lucent
