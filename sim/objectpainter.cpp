#include "sim/objectpainter.h"

#include "core/house/houseobjects.h"
#include "sim/simworld.h"
#include "sim/viewtransform.h"

#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace ts::sim {

namespace {

const QColor kOutline(0x37, 0x47, 0x4F);

void drawShape(QPainter& p, const QString& name, const QPointF& c, double r)
{
    p.setPen(QPen(kOutline, std::max(1.0, r * 0.18)));
    const QString n = name.toLower();
    if (n.contains(QLatin1String("cup"))) {
        p.setBrush(QColor(0xFF, 0xFF, 0xFF));
        p.drawEllipse(c, r * 0.8, r * 0.8);
        p.drawArc(QRectF(c.x() + r * 0.5, c.y() - r * 0.4, r * 0.8, r * 0.8), -90 * 16, 180 * 16);
        p.setBrush(QColor(0x8D, 0x5B, 0x3C));
        p.drawEllipse(c, r * 0.45, r * 0.45);
    } else if (n.contains(QLatin1String("glass"))) {
        p.setBrush(QColor(0xB3, 0xE5, 0xFC, 220));
        p.drawEllipse(c, r * 0.75, r * 0.75);
    } else if (n.contains(QLatin1String("plate")) || n.contains(QLatin1String("meal"))) {
        p.setBrush(QColor(0xFA, 0xFA, 0xFA));
        p.drawEllipse(c, r * 1.05, r * 1.05);
        if (n.contains(QLatin1String("meal"))) {
            p.setBrush(QColor(0xF5, 0x7C, 0x00));
            p.drawEllipse(c + QPointF(-r * 0.25, 0), r * 0.4, r * 0.35);
            p.setBrush(QColor(0x7C, 0xB3, 0x42));
            p.drawEllipse(c + QPointF(r * 0.35, r * 0.1), r * 0.3, r * 0.3);
        }
    } else if (n.contains(QLatin1String("pill"))) {
        p.setBrush(QColor(0xEC, 0x40, 0x7A));
        p.drawRoundedRect(QRectF(c.x() - r * 0.8, c.y() - r * 0.5, r * 1.6, r), r * 0.2, r * 0.2);
    } else if (n.contains(QLatin1String("paper"))) {
        p.setBrush(QColor(0xEC, 0xEF, 0xF1));
        p.drawRect(QRectF(c.x() - r, c.y() - r * 0.7, r * 2, r * 1.4));
        p.drawLine(QPointF(c.x() - r * 0.6, c.y()), QPointF(c.x() + r * 0.6, c.y()));
    } else if (n.contains(QLatin1String("remote"))) {
        p.setBrush(QColor(0x26, 0x32, 0x38));
        p.drawRoundedRect(QRectF(c.x() - r * 0.35, c.y() - r, r * 0.7, r * 2), r * 0.2, r * 0.2);
    } else {
        p.setBrush(QColor(0xFF, 0xE0, 0x82));
        p.drawRoundedRect(QRectF(c.x() - r * 0.8, c.y() - r * 0.8, r * 1.6, r * 1.6), r * 0.3, r * 0.3);
    }
}

} // namespace

void paintObjects(QPainter& p, const SimWorld& w, const ViewTransform& v)
{
    const HouseModel& house = w.house();
    if (house.objects.isEmpty())
        return;
    p.save();
    const double r = std::clamp(v.toPixels(0.07), 4.0, 14.0);
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(std::max(9, static_cast<int>(std::lround(r * 1.3))));
    p.setFont(f);
    const QFontMetricsF fm(f);
    for (const HouseObject& o : house.objects) {
        const double where = w.arm().where(o.id);
        if (where == 0)
            continue; // nobody knows where it is
        const QPointF c = v.toPixel(w.objectPoint(o.id));
        drawShape(p, o.name, c, r);
        // What is carried is named, so a picture shows the cup on the tray.
        if (where == houseobjects::kOnTray || where == houseobjects::kWithPerson) {
            const QString label = shownName(o.labels, o.name);
            QRectF box(0, 0, fm.horizontalAdvance(label) + 8, fm.height() + 2);
            box.moveCenter(c + QPointF(0, -r - box.height() / 2 - 2));
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0xFF, 0xF8, 0xE1, 235));
            p.drawRoundedRect(box, box.height() / 2, box.height() / 2);
            p.setPen(kOutline);
            p.drawText(box, Qt::AlignCenter, label);
        }
    }
    p.restore();
}

} // namespace ts::sim
