#pragma once
// Shows the path-traced image centred at its own pixel size or scaled down to fit, on a dark
// backdrop, with a line of text while there is nothing to show yet.

#include <QImage>
#include <QWidget>

namespace lucent {

class PathTraceImageView : public QWidget
{
    Q_OBJECT
public:
    explicit PathTraceImageView(QWidget* parent = nullptr);
    void setImage(const QImage& image);
    void setMessage(const QString& message);
    QSize sizeHint() const override { return {480, 320}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QImage m_image;
    QString m_message;
};

} // namespace lucent
