#include "sim/thingpainter.h"

#include "sim/appliances.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>

namespace ts::sim {

namespace {

const QColor kInk(0x3C, 0x3C, 0x40);
const QColor kPale(0xF4, 0xF4, 0xF2);

bool has(const QString& name, const char* word)
{
    return name.contains(QLatin1String(word), Qt::CaseInsensitive);
}

// Shapes are drawn in a unit square mapped onto the tile.
struct Unit
{
    QRectF r;
    QPointF at(double u, double v) const { return {r.left() + u * r.width(), r.top() + v * r.height()}; }
    QRectF box(double u0, double v0, double u1, double v1) const { return QRectF(at(u0, v0), at(u1, v1)); }
    double len(double u) const { return u * r.width(); }
};

void steam(QPainter& p, const Unit& u, double x, double top)
{
    p.setPen(QPen(QColor(0x8A, 0x9B, 0xA8), u.len(0.045), Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    for (int i = 0; i < 2; ++i) {
        QPainterPath s(u.at(x + i * 0.12, top));
        s.cubicTo(u.at(x + i * 0.12 - 0.06, top - 0.06), u.at(x + i * 0.12 + 0.06, top - 0.1),
                  u.at(x + i * 0.12, top - 0.16));
        p.drawPath(s);
    }
}

void drops(QPainter& p, const Unit& u, double x, double y, bool on)
{
    if (!on)
        return;
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x2F, 0x86, 0xD6));
    for (int i = 0; i < 3; ++i)
        p.drawEllipse(u.at(x + (i - 1) * 0.09, y + (i % 2) * 0.1), u.len(0.035), u.len(0.05));
}

void paintLook(QPainter& p, const QString& look, const Unit& u, bool on, const QColor& colour)
{
    const double line = std::max(1.2, u.len(0.04));
    p.setPen(QPen(kInk, line, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(kPale);
    if (look == QLatin1String("tv")) {
        p.drawRoundedRect(u.box(0.12, 0.2, 0.88, 0.7), u.len(0.04), u.len(0.04));
        p.setBrush(on ? QColor(0x7C, 0xC4, 0xF2) : QColor(0x2A, 0x2C, 0x30));
        p.drawRect(u.box(0.18, 0.26, 0.82, 0.64));
        if (on) { // a little landscape on the screen
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0x5F, 0xA8, 0x4C));
            p.drawPolygon(QPolygonF{u.at(0.18, 0.64), u.at(0.4, 0.46), u.at(0.56, 0.58), u.at(0.82, 0.44),
                                    u.at(0.82, 0.64)});
            p.setPen(QPen(kInk, line));
        }
        p.drawLine(u.at(0.4, 0.82), u.at(0.6, 0.82));
        p.drawLine(u.at(0.5, 0.7), u.at(0.5, 0.82));
    } else if (look == QLatin1String("kettle")) {
        QPainterPath body(u.at(0.26, 0.82));
        body.lineTo(u.at(0.32, 0.38));
        body.quadTo(u.at(0.48, 0.3), u.at(0.64, 0.38));
        body.lineTo(u.at(0.7, 0.82));
        body.closeSubpath();
        p.setBrush(on ? colour.lighter(150) : kPale);
        p.drawPath(body);
        p.drawLine(u.at(0.32, 0.46), u.at(0.16, 0.36)); // spout
        p.setBrush(Qt::NoBrush);
        p.drawArc(u.box(0.6, 0.42, 0.86, 0.72), -90 * 16, 180 * 16); // handle
        p.drawLine(u.at(0.22, 0.86), u.at(0.74, 0.86));
        if (on)
            steam(p, u, 0.4, 0.3);
    } else if (look == QLatin1String("microwave") || look == QLatin1String("dishwasher") ||
               look == QLatin1String("toaster") || look == QLatin1String("coffee")) {
        if (look == QLatin1String("microwave")) {
            p.drawRoundedRect(u.box(0.1, 0.28, 0.9, 0.78), u.len(0.05), u.len(0.05));
            p.setBrush(on ? QColor(0xFF, 0xD8, 0x7A) : QColor(0x55, 0x5A, 0x60));
            p.drawRect(u.box(0.18, 0.36, 0.62, 0.7));
            p.setBrush(kInk);
            for (int i = 0; i < 3; ++i)
                p.drawEllipse(u.at(0.76, 0.42 + i * 0.11), u.len(0.03), u.len(0.03));
        } else if (look == QLatin1String("dishwasher")) {
            p.drawRect(u.box(0.18, 0.14, 0.82, 0.86));
            p.drawLine(u.at(0.18, 0.3), u.at(0.82, 0.3));
            p.drawLine(u.at(0.4, 0.4), u.at(0.6, 0.4));
            drops(p, u, 0.5, 0.56, on);
        } else if (look == QLatin1String("toaster")) {
            p.setBrush(on ? colour.lighter(150) : kPale);
            p.drawRoundedRect(u.box(0.14, 0.44, 0.86, 0.84), u.len(0.1), u.len(0.1));
            p.setBrush(QColor(0xD9, 0xA8, 0x62));
            const double up = on ? 0.0 : 0.1; // the toast sits down while toasting
            p.drawRect(u.box(0.28, 0.3 + up, 0.46, 0.44));
            p.drawRect(u.box(0.54, 0.3 + up, 0.72, 0.44));
            if (on)
                steam(p, u, 0.38, 0.26);
        } else {
            p.drawRect(u.box(0.22, 0.16, 0.78, 0.3));
            p.drawLine(u.at(0.3, 0.3), u.at(0.3, 0.86));
            p.drawLine(u.at(0.22, 0.86), u.at(0.78, 0.86));
            p.setBrush(on ? QColor(0x7B, 0x4A, 0x2A) : kPale);
            p.drawRoundedRect(u.box(0.4, 0.58, 0.68, 0.84), u.len(0.04), u.len(0.04)); // the cup
            if (on)
                steam(p, u, 0.48, 0.54);
        }
    } else if (look == QLatin1String("fridge")) {
        p.drawRoundedRect(u.box(0.26, 0.1, 0.74, 0.9), u.len(0.05), u.len(0.05));
        p.drawLine(u.at(0.26, 0.4), u.at(0.74, 0.4));
        if (on) { // the door stands open to the right
            p.setBrush(QColor(0xE6, 0xF4, 0xFB));
            p.drawRect(u.box(0.3, 0.44, 0.7, 0.86));
            p.setBrush(kPale);
            p.drawPolygon(QPolygonF{u.at(0.74, 0.4), u.at(0.92, 0.48), u.at(0.92, 0.96), u.at(0.74, 0.9)});
        } else {
            p.drawLine(u.at(0.66, 0.48), u.at(0.66, 0.6));
        }
        p.drawLine(u.at(0.66, 0.18), u.at(0.66, 0.32));
    } else if (look == QLatin1String("cooker")) {
        p.drawRect(u.box(0.12, 0.12, 0.88, 0.88));
        p.setPen(QPen(on ? QColor(0xE0, 0x4A, 0x2A) : kInk, line * (on ? 1.6 : 1)));
        p.setBrush(on ? QColor(0xF6, 0xB0, 0x90) : Qt::NoBrush);
        for (int i = 0; i < 4; ++i)
            p.drawEllipse(u.at(i % 2 ? 0.68 : 0.32, i / 2 ? 0.68 : 0.32), u.len(0.12), u.len(0.12));
    } else if (look == QLatin1String("lamp")) {
        if (on) {
            p.setPen(QPen(QColor(0xE8, 0xA0, 0x10), line, Qt::SolidLine, Qt::RoundCap));
            for (int i = 0; i < 5; ++i) {
                const double a = (200 + i * 35) * M_PI / 180;
                p.drawLine(u.at(0.5 + 0.3 * std::cos(a), 0.42 + 0.3 * std::sin(a)),
                           u.at(0.5 + 0.42 * std::cos(a), 0.42 + 0.42 * std::sin(a)));
            }
            p.setPen(QPen(kInk, line));
        }
        p.setBrush(on ? QColor(0xFF, 0xD8, 0x4A) : kPale);
        p.drawEllipse(u.at(0.5, 0.42), u.len(0.2), u.len(0.2));
        p.setBrush(QColor(0x9A, 0x9A, 0x9A));
        p.drawRect(u.box(0.42, 0.62, 0.58, 0.78));
    } else if (look == QLatin1String("computer")) {
        p.drawRect(u.box(0.14, 0.18, 0.86, 0.64));
        p.setBrush(on ? QColor(0x7C, 0xC4, 0xF2) : QColor(0x2A, 0x2C, 0x30));
        p.drawRect(u.box(0.2, 0.24, 0.8, 0.58));
        p.setBrush(kPale);
        p.drawRect(u.box(0.08, 0.72, 0.92, 0.84));
    } else if (look == QLatin1String("door") || look == QLatin1String("cupboard")) {
        p.setBrush(QColor(0xE4, 0xD2, 0xB8));
        p.drawRect(u.box(0.22, 0.1, 0.78, 0.9));
        if (on) { // open: the dark doorway and the leaf swung out
            p.setBrush(QColor(0x4A, 0x40, 0x38));
            p.drawRect(u.box(0.26, 0.14, 0.74, 0.9));
            p.setBrush(QColor(0xC9, 0xA8, 0x80));
            p.drawPolygon(QPolygonF{u.at(0.74, 0.1), u.at(0.94, 0.2), u.at(0.94, 0.98), u.at(0.74, 0.9)});
        } else {
            p.setBrush(kInk);
            p.drawEllipse(u.at(0.68, 0.54), u.len(0.035), u.len(0.035));
        }
    } else if (look == QLatin1String("drawer")) {
        p.setBrush(QColor(0xE4, 0xD2, 0xB8));
        p.drawRect(u.box(0.14, 0.22, 0.86, 0.62));
        const double out = on ? 0.2 : 0.0; // pulled out towards the viewer
        p.setBrush(QColor(0xC9, 0xA8, 0x80));
        p.drawRect(u.box(0.14 - out / 2, 0.48 + out / 2, 0.86 + out / 2, 0.74 + out));
        p.drawLine(u.at(0.42, 0.61 + out * 0.75), u.at(0.58, 0.61 + out * 0.75));
    } else if (look == QLatin1String("tap") || look == QLatin1String("shower")) {
        p.setBrush(Qt::NoBrush);
        if (look == QLatin1String("tap")) {
            QPainterPath spout(u.at(0.24, 0.78));
            spout.lineTo(u.at(0.24, 0.34));
            spout.quadTo(u.at(0.24, 0.2), u.at(0.5, 0.2));
            spout.quadTo(u.at(0.7, 0.2), u.at(0.7, 0.36));
            p.setPen(QPen(kInk, line * 2.2, Qt::SolidLine, Qt::RoundCap));
            p.drawPath(spout);
            p.drawLine(u.at(0.4, 0.12), u.at(0.6, 0.12));
            drops(p, u, 0.7, 0.5, on);
        } else {
            p.drawLine(u.at(0.2, 0.9), u.at(0.2, 0.2));
            p.drawLine(u.at(0.2, 0.2), u.at(0.5, 0.2));
            p.setBrush(kPale);
            p.drawChord(u.box(0.34, 0.12, 0.74, 0.44), 0, -180 * 16);
            drops(p, u, 0.54, 0.5, on);
            drops(p, u, 0.54, 0.7, on);
        }
    } else if (look == QLatin1String("toilet")) {
        p.drawRect(u.box(0.28, 0.1, 0.72, 0.32));
        p.drawEllipse(u.box(0.24, 0.38, 0.76, 0.9));
        p.setBrush(on ? QColor(0x9A, 0xD6, 0xEA) : QColor(0xE6, 0xEE, 0xF2));
        p.drawEllipse(u.box(0.34, 0.5, 0.66, 0.8));
        if (on) {
            p.setBrush(Qt::NoBrush);
            p.setPen(QPen(QColor(0x22, 0x88, 0xAA), line));
            p.drawArc(u.box(0.4, 0.56, 0.6, 0.74), 30 * 16, 270 * 16);
        }
    } else if (look == QLatin1String("doorbell")) {
        QPainterPath bell(u.at(0.24, 0.7));
        bell.quadTo(u.at(0.32, 0.62), u.at(0.32, 0.42));
        bell.quadTo(u.at(0.32, 0.2), u.at(0.5, 0.2));
        bell.quadTo(u.at(0.68, 0.2), u.at(0.68, 0.42));
        bell.quadTo(u.at(0.68, 0.62), u.at(0.76, 0.7));
        bell.closeSubpath();
        p.setBrush(on ? QColor(0xF6, 0xC2, 0x3A) : kPale);
        p.drawPath(bell);
        p.drawEllipse(u.at(0.5, 0.76), u.len(0.06), u.len(0.06));
        if (on) { // sound waves either side
            p.setBrush(Qt::NoBrush);
            p.drawArc(u.box(0.04, 0.24, 0.28, 0.6), 100 * 16, 160 * 16);
            p.drawArc(u.box(0.72, 0.24, 0.96, 0.6), -80 * 16, 160 * 16);
        }
    } else { // a plug
        p.drawRoundedRect(u.box(0.26, 0.34, 0.74, 0.72), u.len(0.06), u.len(0.06));
        p.drawLine(u.at(0.4, 0.2), u.at(0.4, 0.34));
        p.drawLine(u.at(0.6, 0.2), u.at(0.6, 0.34));
        p.drawLine(u.at(0.5, 0.72), u.at(0.5, 0.9));
        if (on) {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0xF0, 0xA2, 0x2E));
            p.drawPolygon(QPolygonF{u.at(0.54, 0.38), u.at(0.42, 0.56), u.at(0.5, 0.56), u.at(0.46, 0.68),
                                    u.at(0.58, 0.5), u.at(0.5, 0.5)});
        }
    }
}

} // namespace

QString lookOf(const Device& d)
{
    if (!d.looks.isEmpty())
        return d.looks;
    const QString& n = d.name;
    if (d.type == QLatin1String("doorbell"))
        return QStringLiteral("doorbell");
    if (d.type == QLatin1String("flush"))
        return QStringLiteral("toilet");
    if (d.type == QLatin1String("tap"))
        return has(n, "shower") ? QStringLiteral("shower") : QStringLiteral("tap");
    if (d.type == QLatin1String("reed")) {
        if (has(n, "fridge"))
            return QStringLiteral("fridge");
        if (has(n, "microwave"))
            return QStringLiteral("microwave");
        if (has(n, "drawer"))
            return QStringLiteral("drawer");
        return d.doorIndex >= 0 ? QStringLiteral("door") : QStringLiteral("cupboard");
    }
    static const std::pair<const char*, const char*> kWords[] = {{"tv", "tv"},
                                                                 {"television", "tv"},
                                                                 {"kettle", "kettle"},
                                                                 {"microwave", "microwave"},
                                                                 {"fridge", "fridge"},
                                                                 {"cooker", "cooker"},
                                                                 {"oven", "cooker"},
                                                                 {"hob", "cooker"},
                                                                 {"toaster", "toaster"},
                                                                 {"coffee", "coffee"},
                                                                 {"dishwasher", "dishwasher"},
                                                                 {"lamp", "lamp"},
                                                                 {"light", "lamp"},
                                                                 {"computer", "computer"}};
    for (const auto& [word, look] : kWords) {
        if (QLatin1String(word) == QLatin1String("tv")) {
            if (n.compare(QLatin1String("TV"), Qt::CaseInsensitive) == 0 ||
                n.startsWith(QLatin1String("TV ")))
                return QStringLiteral("tv");
            continue;
        }
        if (has(n, word))
            return QString::fromLatin1(look);
    }
    return QStringLiteral("plug");
}

QColor thingColour(const QString& type)
{
    if (type == QLatin1String("power"))
        return QColor(0xF0, 0xA2, 0x2E);
    if (type == QLatin1String("tap"))
        return QColor(0x2F, 0x86, 0xD6);
    if (type == QLatin1String("reed"))
        return QColor(0x86, 0x62, 0xCC);
    if (type == QLatin1String("flush"))
        return QColor(0x22, 0xA8, 0xBB);
    if (type == QLatin1String("doorbell"))
        return QColor(0xE0, 0x45, 0x85);
    return QColor(0x4C, 0xAF, 0x50);
}

void paintThing(QPainter& p, const QString& look, const QRectF& tile, bool on, const QColor& colour, bool hot)
{
    p.save();
    const double round = tile.width() * 0.18;
    p.setPen(QPen(on ? colour.darker(130) : QColor(0x9A, 0x9A, 0x96), hot ? 3 : (on ? 2.2 : 1.2)));
    const auto tint = [&](double c) { return float(1 - 0.28 * (1 - c)); }; // the colour, much lightened
    p.setBrush(on ? QColor::fromRgbF(tint(colour.redF()), tint(colour.greenF()), tint(colour.blueF()))
                  : QColor(255, 255, 255, 235));
    p.drawRoundedRect(tile.adjusted(1, 1, -1, -1), round, round);
    paintLook(p, look,
              Unit{tile.adjusted(tile.width() * 0.08, tile.height() * 0.08, -tile.width() * 0.08,
                                 -tile.height() * 0.08)},
              on, colour);
    if (on) { // a filled mark in the corner, so "on" is not told by colour alone
        p.setPen(QPen(Qt::white, 1.2));
        p.setBrush(colour.darker(120));
        p.drawEllipse(tile.topRight() + QPointF(-tile.width() * 0.16, tile.height() * 0.16),
                      tile.width() * 0.1, tile.width() * 0.1);
    }
    p.restore();
}

} // namespace ts::sim
