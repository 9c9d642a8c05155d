#include "sim/thinglayout.h"

#include "sim/simworld.h"
#include "sim/thingpainter.h"

#include <QFontMetricsF>
#include <algorithm>
#include <cmath>

namespace ts::sim {

namespace {

constexpr double kGap = 3;        // pixels between tiles
constexpr double kNameWidth = 96; // names wrap at this width, so long ones take two lines

int rank(const Device& d)
{
    if (d.doorIndex >= 0)
        return 0;                                   // fixed by their doorway
    return d.type == QLatin1String("reed") ? 2 : 1; // appliances before cupboard doors and drawers
}

bool clashes(const QRectF& r, const QList<QRectF>& taken)
{
    const QRectF g = r.adjusted(-kGap, -kGap, kGap, kGap);
    return std::any_of(taken.begin(), taken.end(), [&](const QRectF& t) { return t.intersects(g); });
}

} // namespace

QList<PlacedThing> ThingLayout::layOut(const SimWorld& world, const ViewTransform& view, bool names,
                                       const QFont& font)
{
    QList<const Device*> order;
    for (const Device& d : world.appliances().devices())
        order.append(&d);
    std::stable_sort(order.begin(), order.end(), [](const Device* a, const Device* b) {
        return rank(*a) != rank(*b) ? rank(*a) < rank(*b) : a->sensorId < b->sensorId;
    });
    const double side = std::clamp(view.toPixels(0.45), kMinTile, 72.0);
    const QRectF screen(QPointF(0, 0), view.viewport());
    const HouseModel& house = world.house();

    // The nearest free square of `side` around `anchor`: on screen if there is room there, else anywhere.
    QList<QRectF> taken;
    auto freeTile = [&](const QPointF& anchor) {
        QRectF r(anchor - QPointF(side / 2, side / 2), QSizeF(side, side));
        if (!clashes(r, taken) && screen.contains(r))
            return r;
        for (const bool onScreen : {true, false})
            for (double radius = 6; radius < 2000; radius += 6) {
                const int steps = std::max(8, static_cast<int>(2 * M_PI * radius / 10));
                for (int k = 0; k < steps; ++k) {
                    const double angle = 2 * M_PI * k / steps;
                    r.moveCenter(anchor + radius * QPointF(std::cos(angle), std::sin(angle)));
                    if ((!onScreen || screen.contains(r)) && !clashes(r, taken))
                        return r;
                }
            }
        return r;
    };

    QList<PlacedThing> placed;
    for (const Device* d : order) {
        PlacedThing t;
        t.sensorId = d->sensorId;
        t.look = lookOf(*d);
        t.name = house.sensorLabel(d->sensorId);
        t.anchor = view.toPixel(d->at);
        if (d->doorIndex >= 0) { // the leaf is drawn in the doorway: hit it there
            const HouseDoor& door = house.doors[d->doorIndex];
            const QPointF a = view.toPixel(door.from), b = view.toPixel(door.to);
            t.doorway = true;
            t.anchor = (a + b) / 2;
            const QRectF span = QRectF(a, b).normalized();
            t.tile = QRectF(0, 0, std::max(side, span.width()), std::max(side, span.height()));
            t.tile.moveCenter(t.anchor);
        } else {
            t.tile = freeTile(t.anchor);
        }
        taken.append(t.tile);
        placed.append(t);
    }
    if (!names)
        return placed;
    // Names after every tile has its place: below the tile, else above, right or left, where free.
    const QFontMetricsF fm(font);
    for (PlacedThing& t : placed) {
        const QRectF b =
            fm.boundingRect(QRectF(0, 0, kNameWidth, 1000), Qt::TextWordWrap | Qt::AlignHCenter, t.name);
        const QSizeF size(std::ceil(b.width()) + 6, std::ceil(b.height()) + 2);
        const QPointF c = t.tile.center();
        const QList<QRectF> tries{
            QRectF(QPointF(c.x() - size.width() / 2, t.tile.bottom() + 1), size),
            QRectF(QPointF(c.x() - size.width() / 2, t.tile.top() - 1 - size.height()), size),
            QRectF(QPointF(t.tile.right() + 1, c.y() - size.height() / 2), size),
            QRectF(QPointF(t.tile.left() - 1 - size.width(), c.y() - size.height() / 2), size)};
        t.nameBox = tries.first();
        for (const QRectF& r : tries)
            if (screen.contains(r) && !clashes(r, taken)) {
                t.nameBox = r;
                break;
            }
        taken.append(t.nameBox);
    }
    return placed;
}

int ThingLayout::thingAt(const QList<PlacedThing>& things, const QPointF& pixel)
{
    // Tiles never overlap; a name may lie on another thing's, and then the tile wins.
    for (const PlacedThing& t : things)
        if (t.tile.contains(pixel))
            return t.sensorId;
    for (const PlacedThing& t : things)
        if (!t.nameBox.isEmpty() && t.nameBox.contains(pixel))
            return t.sensorId;
    return 0;
}

} // namespace ts::sim
