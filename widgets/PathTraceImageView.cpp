#include "PathTraceImageView.h"

#include <QPainter>

namespace lucent {

PathTraceImageView::PathTraceImageView(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(160, 120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PathTraceImageView::setImage(const QImage& image)
{
    m_image = image;
    update();
}

void PathTraceImageView::setMessage(const QString& message)
{
    m_message = message;
    update();
}

void PathTraceImageView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(32, 32, 36));
    if (!m_image.isNull()) {
        QSize size = m_image.size();
        if (size.width() > width() || size.height() > height())
            size.scale(this->size(), Qt::KeepAspectRatio);
        const QRect target(QPoint((width() - size.width()) / 2, (height() - size.height()) / 2), size);
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        p.drawImage(target, m_image);
    }
    if (!m_message.isEmpty()) {
        p.setPen(QColor(220, 220, 220));
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignLeft | Qt::AlignBottom | Qt::TextWordWrap, m_message);
    }
}

} // namespace lucent
