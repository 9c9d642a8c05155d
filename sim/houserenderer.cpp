#include "sim/houserenderer.h"

#include "core/house/housefile.h"
#include "core/store/sensorstore.h"
#include "sim/objectpainter.h"
#include "sim/simworld.h"
#include "sim/thingpainter.h"

#include <QPainter>
#include <QPainterPath>
#include <QRadialGradient>
#include <cmath>

namespace ts::sim {

namespace {

// Calm, distinct floor colours, one per room in file order.
const QColor kRoomColours[] = {QColor(0xEF, 0xE6, 0xD6), QColor(0xE2, 0xEC, 0xDD), QColor(0xF4, 0xEC, 0xDC),
                               QColor(0xE3, 0xE9, 0xF2), QColor(0xEC, 0xE9, 0xE4), QColor(0xDB, 0xEC, 0xEF),
                               QColor(0xEE, 0xE3, 0xEE), QColor(0xE9, 0xEF, 0xE0)};
const QColor kBackground(0xF8, 0xF7, 0xF3);
const QColor kWall(0x55, 0x55, 0x58);
const QColor kLabel(0x5E, 0x5A, 0x55);

QColor furnitureColour(const QString& kind)
{
    if (kind == QLatin1String("sofa"))
        return QColor(0xA8, 0xB8, 0xA0);
    if (kind == QLatin1String("table") || kind == QLatin1String("desk"))
        return QColor(0xCF, 0xB0, 0x85);
    if (kind == QLatin1String("chair"))
        return QColor(0xDD, 0xC6, 0xA2);
    if (kind == QLatin1String("worktop"))
        return QColor(0xD3, 0xD3, 0xD0);
    if (kind == QLatin1String("cupboard") || kind == QLatin1String("wardrobe"))
        return QColor(0xC4, 0xA5, 0x80);
    if (kind == QLatin1String("bed"))
        return QColor(0xC6, 0xD4, 0xE6);
    if (kind == QLatin1String("tv"))
        return QColor(0x4A, 0x4D, 0x52);
    if (kind == QLatin1String("basin") || kind == QLatin1String("toilet"))
        return QColor(0xFB, 0xFB, 0xFB);
    if (kind == QLatin1String("shower"))
        return QColor(0xCF, 0xE5, 0xEE);
    if (kind == QLatin1String("dock"))
        return QColor(0xA9, 0xC8, 0xB0);
    if (kind == QLatin1String("stairs"))
        return QColor(0xDB, 0xD5, 0xCB);
    return QColor(0xD0, 0xC8, 0xBC);
}

QColor activeColour(const QString& type)
{
    if (type == QLatin1String("power"))
        return QColor(0xF0, 0xA2, 0x2E);
    if (type == QLatin1String("tap"))
        return QColor(0x2F, 0x86, 0xD6);
    if (type == QLatin1String("reed"))
        return QColor(0x86, 0x62, 0xCC);
    if (type == QLatin1String("pressure"))
        return QColor(0xE0, 0x5F, 0x50);
    if (type == QLatin1String("flush"))
        return QColor(0x22, 0xA8, 0xBB);
    if (type == QLatin1String("doorbell"))
        return QColor(0xE0, 0x45, 0x85);
    return QColor(0x4C, 0xAF, 0x50);
}

bool isLight(const QString& name)
{
    return name.contains(QLatin1String("light"), Qt::CaseInsensitive) ||
           name.contains(QLatin1String("lamp"), Qt::CaseInsensitive);
}

QRectF furnitureRect(const HouseFurniture& f)
{
    return QRectF(QPointF(std::min(f.x0, f.x1), std::min(f.y0, f.y1)),
                  QPointF(std::max(f.x0, f.x1), std::max(f.y0, f.y1)));
}

QFont font(double pixels, bool bold = false, bool italic = false)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(std::max(9, static_cast<int>(std::lround(pixels))));
    f.setBold(bold);
    f.setItalic(italic);
    return f;
}

} // namespace

QRectF HouseRenderer::houseBounds(const HouseModel& house)
{
    QRectF b;
    auto add = [&b](const QPointF& p) {
        b = b.isNull() ? QRectF(p, QSizeF(1e-3, 1e-3)) : b.united(QRectF(p, QSizeF(1e-3, 1e-3)));
    };
    for (const HouseRoom& r : house.rooms)
        for (const QPointF& p : r.polygon)
            add(p);
    for (const HouseWall& w : house.walls) {
        add(w.from);
        add(w.to);
    }
    for (const HouseSensor& s : house.sensors)
        add(QPointF(s.x, s.y));
    if (b.isNull())
        b = QRectF(0, 0, 5, 5);
    b.adjust(-0.35, -0.35, 0.35, 1.0); // y grows upwards here: the extra metre on top holds the clock
    return b;
}

QSize HouseRenderer::imageSize(const HouseModel& house, int width)
{
    const QRectF b = houseBounds(house);
    return QSize(width, static_cast<int>(std::lround(width * b.height() / b.width())));
}

ViewTransform HouseRenderer::fittedView(const HouseModel& house, const QSize& size)
{
    ViewTransform v;
    v.fit(houseBounds(house), QSizeF(size), 8);
    return v;
}

QImage HouseRenderer::render(const SimWorld& world, int width) const
{
    const QSize size = imageSize(world.house(), std::max(200, width));
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(kBackground);
    QPainter p(&image);
    paint(p, world, fittedView(world.house(), size));
    p.end();
    return image;
}

void HouseRenderer::paint(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    p.fillRect(QRectF(QPointF(0, 0), v.viewport()), kBackground);
    paintFloor(p, w, v);
    paintFurniture(p, w, v);
    paintWalls(p, w, v);
    paintRoomNames(p, w, v);
    if (m_options.showPlaces)
        paintPlaces(p, w, v);
    if (m_options.showPath)
        agents::paintPath(p, w, v);
    paintSensors(p, w, v);
    agents::paintPerson(p, w, v);
    agents::paintRobot(p, w, v);
    paintObjects(p, w, v);
    agents::paintQuestion(p, w, v);
    agents::paintSpeech(p, w, v);
    if (m_options.showClock)
        agents::paintClock(p, w, v);
    p.restore();
}

void HouseRenderer::paintFloor(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    const HouseModel& house = w.house();
    for (qsizetype i = 0; i < house.rooms.size(); ++i) {
        QPolygonF poly;
        for (const QPointF& pt : house.rooms[i].polygon)
            poly << v.toPixel(pt);
        p.setPen(QPen(QColor(0, 0, 0, 25), 1));
        p.setBrush(kRoomColours[i % std::size(kRoomColours)]);
        p.drawPolygon(poly);
    }
    // Lights that are on warm the floor around them.
    for (const Device& d : w.appliances().devices()) {
        if (d.value == 0 || d.type != QLatin1String("power") || !isLight(d.name))
            continue;
        const QPointF c = v.toPixel(d.at);
        const double r = v.toPixels(1.8);
        QRadialGradient g(c, r);
        g.setColorAt(0, QColor(255, 226, 130, 120));
        g.setColorAt(1, QColor(255, 226, 130, 0));
        p.setPen(Qt::NoPen);
        p.setBrush(g);
        p.drawEllipse(c, r, r);
    }
}

void HouseRenderer::paintFurniture(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    const HouseModel& house = w.house();
    for (const HouseFurniture& f : house.furniture) {
        const QRectF r = v.toPixel(furnitureRect(f));
        QColor fill = furnitureColour(f.kind);
        p.setPen(QPen(fill.darker(135), 1.2));
        if (f.kind == QLatin1String("shower"))
            p.setPen(QPen(fill.darker(150), 1.2, Qt::DashLine));
        p.setBrush(fill);
        const double round = std::min(6.0, std::min(r.width(), r.height()) / 4);
        p.drawRoundedRect(r, round, round);
        if (f.kind == QLatin1String("stairs")) {
            p.setPen(QPen(fill.darker(125), 1));
            const bool across = r.height() > r.width();
            const double stepPx = v.toPixels(0.25);
            for (double t = stepPx; t < (across ? r.height() : r.width()); t += stepPx)
                across ? p.drawLine(QPointF(r.left(), r.top() + t), QPointF(r.right(), r.top() + t))
                       : p.drawLine(QPointF(r.left() + t, r.top()), QPointF(r.left() + t, r.bottom()));
        } else if (f.kind == QLatin1String("bed")) {
            // Pillows along the wall side (the right, here) and a folded blanket.
            const bool pressed =
                std::any_of(house.sensors.begin(), house.sensors.end(),
                            [&](const HouseSensor& s) { return s.furniture == f.key && w.pressed(s.id); });
            QRectF blanket =
                r.adjusted(r.width() * 0.05, r.height() * 0.08, -r.width() * 0.3, -r.height() * 0.08);
            p.setPen(Qt::NoPen);
            p.setBrush(pressed ? activeColour(QStringLiteral("pressure")).lighter(150) : fill.darker(110));
            p.drawRoundedRect(blanket, 4, 4);
            p.setBrush(QColor(0xFA, 0xFA, 0xF7));
            const double ph = r.height() * 0.38;
            p.drawRoundedRect(
                QRectF(r.right() - r.width() * 0.22, r.top() + r.height() * 0.08, r.width() * 0.16, ph), 4,
                4);
            p.drawRoundedRect(QRectF(r.right() - r.width() * 0.22, r.bottom() - r.height() * 0.08 - ph,
                                     r.width() * 0.16, ph),
                              4, 4);
        } else if (f.kind == QLatin1String("tv")) {
            const bool on =
                std::any_of(house.sensors.begin(), house.sensors.end(), [&](const HouseSensor& s) {
                    return s.furniture == f.key && s.type == QLatin1String("power") &&
                           w.store().value(s.id).value_or(0) != 0;
                });
            QRectF screen =
                r.adjusted(r.width() * 0.08, r.height() * 0.55, -r.width() * 0.08, -r.height() * 0.15);
            p.setPen(Qt::NoPen);
            p.setBrush(on ? QColor(0x7C, 0xC4, 0xF2) : QColor(0x2A, 0x2C, 0x30));
            p.drawRect(screen);
        } else if (f.kind == QLatin1String("basin") || f.kind == QLatin1String("toilet")) {
            p.setPen(QPen(QColor(0xB0, 0xB8, 0xC0), 1));
            p.setBrush(QColor(0xE8, 0xF0, 0xF4));
            p.drawEllipse(r.center(), r.width() * 0.3, r.height() * 0.3);
        }
        // Names where they fit (a worktop carries sensors, and its name tells little).
        static const QStringList kUnlabelled{QStringLiteral("worktop"), QStringLiteral("chair"),
                                             QStringLiteral("sofa"),    QStringLiteral("basin"),
                                             QStringLiteral("toilet"),  QStringLiteral("shower")};
        if (!kUnlabelled.contains(f.kind)) {
            const QFont fnt = font(std::clamp(v.toPixels(0.16), 9.0, 13.0), false, true);
            const QFontMetricsF fm(fnt);
            const QString name = shownName(f.labels, f.name);
            if (fm.horizontalAdvance(name) < r.width() - 4 && fm.height() < r.height() - 2) {
                p.setFont(fnt);
                p.setPen(f.kind == QLatin1String("tv") ? QColor(0xEE, 0xEE, 0xEE) : fill.darker(220));
                p.drawText(f.kind == QLatin1String("tv")
                               ? QRectF(r.left(), r.top(), r.width(), r.height() * 0.55)
                               : r,
                           Qt::AlignCenter, name);
            }
        }
    }
    // Seat cushions: the pressure mats, lit while someone sits on them.
    for (const HouseSensor& s : house.sensors) {
        const auto d = housefile::typeDefaults(s.type);
        if (!d || !d->pressedByPerson)
            continue;
        const HouseFurniture* f = house.furnitureByKey(s.furniture);
        if (f && f->kind == QLatin1String("bed"))
            continue;
        const bool on = w.pressed(s.id);
        const QPointF c = v.toPixel(QPointF(s.x, s.y));
        const bool seat = f && (f->kind == QLatin1String("sofa") || f->kind == QLatin1String("chair"));
        const double half = v.toPixels(seat ? 0.2 : 0.08); // a cushion, or a small mat on a table
        const QColor base = f ? furnitureColour(f->kind) : QColor(0xDD, 0xC6, 0xA2);
        p.setPen(QPen(on ? activeColour(s.type).darker(130) : base.darker(125), on ? 2 : 1));
        p.setBrush(on ? activeColour(s.type).lighter(140) : base.lighter(112));
        p.drawRoundedRect(QRectF(c.x() - half, c.y() - half, 2 * half, 2 * half), half * 0.4, half * 0.4);
    }
}

void HouseRenderer::paintWalls(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    const HouseModel& house = w.house();
    for (const HouseWall& wall : house.walls) {
        p.setPen(QPen(kWall, std::max(2.0, v.toPixels(wall.thickness)), Qt::SolidLine, Qt::SquareCap));
        p.drawLine(v.toPixel(wall.from), v.toPixel(wall.to));
    }
    for (const HouseDoor& door : house.doors) {
        const QPointF a = v.toPixel(door.from), b = v.toPixel(door.to);
        if (!door.sensorId) {
            p.setPen(QPen(QColor(0xB5, 0xAE, 0xA4), 1.5, Qt::DotLine));
            p.drawLine(a, b);
            continue;
        }
        // A door leaf hinged at `from`: across the gap when closed, swung 80 degrees when open.
        const bool open = w.store().value(door.sensorId).value_or(0) != 0;
        const QPointF d = b - a;
        const double len = std::hypot(d.x(), d.y());
        const double base = std::atan2(d.y(), d.x());
        const double angle = base + (open ? -80.0 * M_PI / 180 : 0.0);
        const QPointF tip = a + len * QPointF(std::cos(angle), std::sin(angle));
        if (open) {
            p.setPen(QPen(QColor(0x9C, 0x8C, 0x78, 150), 1, Qt::DashLine));
            p.setBrush(Qt::NoBrush);
            const double deg = base * 180 / M_PI;
            p.drawArc(QRectF(a.x() - len, a.y() - len, 2 * len, 2 * len), static_cast<int>(-deg * 16),
                      static_cast<int>(80 * 16));
        }
        const bool hot = door.sensorId == m_options.highlightSensor;
        p.setPen(QPen(open ? activeColour(QStringLiteral("reed")) : QColor(0x8A, 0x6F, 0x52), hot ? 5 : 3.5,
                      Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a, tip);
    }
}

QFont HouseRenderer::nameFont(const ViewTransform& v)
{
    return font(std::clamp(v.toPixels(0.13), 11.0, 13.0), true);
}

const QList<PlacedThing>& HouseRenderer::things(const SimWorld& w, const ViewTransform& v) const
{
    const QString language = currentLanguage();
    if (m_cache.world != &w || m_cache.transform != v.transform() || m_cache.viewport != v.viewport() ||
        m_cache.names != m_options.showSensorLabels || m_cache.language != language) {
        m_cache = {v.transform(), v.viewport(), m_options.showSensorLabels, language, &w, {}};
        m_cache.things = ThingLayout::layOut(w, v, m_options.showSensorLabels, nameFont(v));
    }
    return m_cache.things;
}

int HouseRenderer::thingAt(const SimWorld& w, const ViewTransform& v, const QPointF& pixel) const
{
    return ThingLayout::thingAt(things(w, v), pixel);
}

void HouseRenderer::paintSensors(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    const QList<PlacedThing>& placed = things(w, v);
    const QFont fnt = nameFont(v);
    // Lines to moved tiles first, names next, pictures last: in a crowded corner a name may hide
    // behind a picture, never a picture behind anything.
    for (const PlacedThing& t : placed) {
        const QPointF centre = t.tile.center();
        if (!t.doorway &&
            std::hypot(centre.x() - t.anchor.x(), centre.y() - t.anchor.y()) > t.tile.width() * 0.55) {
            p.setPen(QPen(QColor(0x80, 0x80, 0x80, 170), 1.2));
            p.drawLine(t.anchor, centre);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0x70, 0x70, 0x70));
            p.drawEllipse(t.anchor, 2.5, 2.5);
        }
    }
    for (const PlacedThing& t : placed) {
        const Device* d = w.appliances().device(t.sensorId);
        if (!d || t.nameBox.isEmpty())
            continue;
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 215));
        p.drawRoundedRect(t.nameBox, 4, 4);
        p.setFont(fnt);
        p.setPen(d->value != 0 ? thingColour(d->type).darker(170) : kLabel);
        p.drawText(t.nameBox, Qt::AlignCenter | Qt::TextWordWrap, t.name);
    }
    for (const PlacedThing& t : placed) {
        const Device* d = w.appliances().device(t.sensorId);
        if (!d)
            continue;
        const bool hot = t.sensorId == m_options.highlightSensor;
        const QColor colour = thingColour(d->type);
        if (!t.doorway) {
            paintThing(p, t.look, t.tile, d->value != 0, colour, hot);
        } else if (hot) { // a door's leaf is its picture; its hit area shows under the mouse
            p.setPen(QPen(colour, 2, Qt::DashLine));
            p.setBrush(Qt::NoBrush);
            p.drawRoundedRect(t.tile, 6, 6);
        }
    }
}

void HouseRenderer::paintRoomNames(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    // Each name goes to the roomiest spot of its room, so furniture does not hide it.
    const ClearanceMap& map = w.map();
    const QFont fnt = font(std::clamp(v.toPixels(0.24), 12.0, 20.0), true);
    for (const HouseRoom& room : w.house().rooms) {
        QRectF box = QPolygonF(QList<QPointF>(room.polygon.begin(), room.polygon.end())).boundingRect();
        QPointF best = box.center();
        double bestScore = -1;
        for (double y = box.top() + 0.3; y <= box.bottom() - 0.3; y += 0.1)
            for (double x = box.left() + 0.3; x <= box.right() - 0.3; x += 0.1) {
                const QPointF pt(x, y);
                if (!polygonContains(room.polygon, pt))
                    continue;
                // Favour open floor, a little towards the middle and the top of the room.
                const double score = std::min(0.9, double(map.clearanceAt(pt))) -
                                     0.08 * std::hypot(x - box.center().x(), y - box.center().y()) +
                                     0.05 * (y - box.top());
                if (score > bestScore) {
                    bestScore = score;
                    best = pt;
                }
            }
        p.setFont(fnt);
        p.setPen(kLabel);
        const QPointF c = v.toPixel(best);
        p.drawText(QRectF(c.x() - 150, c.y() - 14, 300, 28), Qt::AlignCenter,
                   shownName(room.labels, room.name));
    }
}

void HouseRenderer::paintPlaces(QPainter& p, const SimWorld& w, const ViewTransform& v) const
{
    const QFont fnt = font(10);
    for (const HousePlace& place : w.house().places) {
        const QPointF c = v.toPixel(QPointF(place.x, place.y));
        p.setPen(QPen(QColor(0x70, 0x90, 0xA0), 1));
        p.drawLine(c + QPointF(-4, 0), c + QPointF(4, 0));
        p.drawLine(c + QPointF(0, -4), c + QPointF(0, 4));
        p.setFont(fnt);
        p.drawText(c + QPointF(6, -4), shownName(place.labels, place.name));
    }
}

} // namespace ts::sim
