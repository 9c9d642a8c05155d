#include "gui/show/confidencebar.h"

#include "gui/style/style.h"

#include <QPainter>
#include <algorithm>

namespace ts::gui {

ConfidenceBar::ConfidenceBar(QWidget* parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setConfidence(0, false);
}

QColor ConfidenceBar::green()
{
    return QColor(0x1b, 0x8e, 0x2e);
}

QColor ConfidenceBar::grey()
{
    return QColor(0x8c, 0x8c, 0x8c);
}

void ConfidenceBar::setConfidence(double value, bool hasModel)
{
    m_value = std::clamp(value, 0.0, 1.0);
    m_hasModel = hasModel;
    const QString text = !hasModel ? tr("not learnt yet")
                         : isRecognised()
                             ? tr("%1 %: yes, I think you are doing this").arg(qRound(m_value * 100))
                             : tr("%1 %: I do not think you are doing this").arg(qRound(m_value * 100));
    setAccessibleName(text);
    setToolTip(text);
    update();
}

QSize ConfidenceBar::sizeHint() const
{
    return {320, std::max(style::kMinTarget, fontMetrics().height() + 16)};
}

QSize ConfidenceBar::minimumSizeHint() const
{
    return {160, sizeHint().height()};
}

void ConfidenceBar::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF frame = QRectF(rect()).adjusted(1, 1, -1, -1);
    p.setPen(QPen(QColor(0x40, 0x40, 0x40), 1.5));
    p.setBrush(Qt::white);
    p.drawRoundedRect(frame, 6, 6);
    if (m_hasModel && m_value > 0) {
        QRectF fill = frame.adjusted(2, 2, -2, -2);
        fill.setWidth(fill.width() * m_value);
        p.setPen(Qt::NoPen);
        p.setBrush(isRecognised() ? green() : grey());
        p.drawRoundedRect(fill, 4, 4);
    }
    // The figure in black on a white backing, readable over either colour.
    const QString figure = m_hasModel ? tr("%1 %").arg(qRound(m_value * 100)) : tr("not learnt yet");
    QFont f = font();
    f.setBold(true);
    p.setFont(f);
    const QRectF textBox = p.boundingRect(frame, Qt::AlignCenter, figure).adjusted(-8, -1, 8, 1);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 220));
    p.drawRoundedRect(textBox, 4, 4);
    p.setPen(Qt::black);
    p.drawText(frame, Qt::AlignCenter, figure);
}

} // namespace ts::gui
