#include "gui/show/confidencechart.h"

#include <QPainter>
#include <QPainterPath>

namespace ts::gui {

namespace {
QColor lineColour(int i)
{
    static const QColor colours[] = {QColor(0x00, 0x4f, 0x9e), QColor(0xc0, 0x50, 0x00),
                                     QColor(0x6a, 0x1b, 0x9a), QColor(0x00, 0x7a, 0x7a),
                                     QColor(0x8b, 0x1a, 0x1a), QColor(0x55, 0x55, 0x00)};
    return colours[i % 6];
}
} // namespace

ConfidenceChart::ConfidenceChart(QWidget* parent) : QWidget(parent)
{
    setMinimumHeight(180);
    setAccessibleName(tr("How sure I was over the last minutes"));
}

void ConfidenceChart::setSeries(QList<Series> series, Millis now, Millis window)
{
    m_series = std::move(series);
    m_now = now;
    m_window = std::max<Millis>(window, kMinute);
    update();
}

void ConfidenceChart::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);
    const QFontMetrics fm = fontMetrics();
    const int left = fm.horizontalAdvance(QStringLiteral("100 %")) + 10;
    const int legend = fm.height() + 6;
    const QRect plot = rect().adjusted(left, 8, -10, -(fm.height() + 8 + legend));
    if (plot.width() < 20 || plot.height() < 20)
        return;
    auto yOf = [&](double c) { return plot.bottom() - c * plot.height(); };
    auto xOf = [&](Millis t) { return plot.right() - double(m_now - t) / double(m_window) * plot.width(); };

    p.setPen(QPen(QColor(0x60, 0x60, 0x60), 1));
    p.drawRect(plot);
    for (int pct : {0, 50, 100}) {
        const double y = yOf(pct / 100.0);
        p.setPen(pct == 50 ? QPen(QColor(0x1b, 0x8e, 0x2e), 2, Qt::DashLine)
                           : QPen(QColor(0xc8, 0xc8, 0xc8), 1));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(Qt::black);
        p.drawText(QRectF(0, y - fm.height() / 2.0, left - 6, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   tr("%1 %").arg(pct));
    }
    const int minutes = int(m_window / kMinute);
    p.drawText(QRect(plot.left(), plot.bottom() + 4, plot.width(), fm.height()), Qt::AlignLeft,
               minutes == 1 ? tr("1 minute ago") : tr("%1 minutes ago").arg(minutes));
    p.drawText(QRect(plot.left(), plot.bottom() + 4, plot.width(), fm.height()), Qt::AlignRight, tr("now"));

    int x = plot.left();
    for (int i = 0; i < m_series.size(); ++i) {
        const Series& s = m_series[i];
        QPainterPath path;
        bool first = true;
        for (const auto& [t, c] : s.points) {
            if (t < m_now - m_window)
                continue;
            const QPointF pt(xOf(t), yOf(c));
            if (first)
                path.moveTo(pt);
            else
                path.lineTo(pt);
            first = false;
        }
        p.setPen(QPen(lineColour(i), 3));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        // Legend: a short line and the activity's name.
        const int ly = rect().bottom() - legend / 2;
        p.drawLine(x, ly, x + 24, ly);
        p.setPen(Qt::black);
        p.drawText(x + 30, rect().bottom() - legend + 2, fm.horizontalAdvance(s.name) + 4, legend,
                   Qt::AlignVCenter, s.name);
        x += 30 + fm.horizontalAdvance(s.name) + 24;
    }
}

} // namespace ts::gui
