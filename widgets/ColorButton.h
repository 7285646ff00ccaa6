#pragma once
// A push button showing a colour swatch; clicking opens a QColorDialog.

#include <QColor>
#include <QPushButton>

namespace lucent {

class ColorButton : public QPushButton
{
    Q_OBJECT
public:
    explicit ColorButton(QWidget* parent = nullptr);

    QColor color() const { return m_color; }
    /// Shows a colour without emitting colorPicked().
    void setColor(const QColor& color);
    void setDialogTitle(const QString& title) { m_title = title; }

signals:
    /// The user chose a colour in the dialog (not emitted on cancel).
    void colorPicked(const QColor& color);

private:
    void pick();

    QColor m_color{Qt::white};
    QString m_title;
};

} // namespace lucent
