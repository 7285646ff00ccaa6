#pragma once
// A QDoubleSpinBox that groups its edits into sessions: every user change between gaining the
// value and editingFinished (Enter, focus out) carries the same interaction id, so the commands
// pushed for one session merge into one undo step. Values set from the Document are quiet.

#include <QDoubleSpinBox>

namespace lucent {

class SessionSpinBox : public QDoubleSpinBox
{
    Q_OBJECT
public:
    explicit SessionSpinBox(QWidget* parent = nullptr);

    /// Shows a value from the model without emitting edited() (and without touching the text
    /// when the value is already shown, so a caret in the field stays put).
    void setValueQuietly(double value);
    /// Ends the current session: the next edit starts a new undo step.
    void endSession() { m_interaction = 0; }
    int interaction() const { return m_interaction; }

signals:
    /// A user edit; `interaction` is the same for all edits of one session.
    void edited(double value, int interaction);

private:
    void onValueChanged(double value);

    int m_interaction = 0;
    bool m_quiet = false;
};

} // namespace lucent
