#pragma once
// ThingPainter: draws one switchable thing of the house (a TV, a kettle, a lamp, a tap, a drawer...) as a
// small recognisable picture in a square tile, showing its state by more than colour: a lit screen,
// steam, rays, running water, an open door or a pulled-out drawer, and a filled corner mark while on.
// Pictures are plain QPainter shapes, so they scale with the zoom and need no image files.

#include <QColor>
#include <QRectF>
#include <QString>

class QPainter;

namespace ts::sim {

struct Device;

/// The picture for a device: its house file's "looks", else guessed from its name and type.
QString lookOf(const Device& device);
/// The colour a thing of this sensor type glows in while on.
QColor thingColour(const QString& type);
/// Paints `look` filling the square `tile`, on or off; `hot` draws the tile's edge thicker (hover).
void paintThing(QPainter& p, const QString& look, const QRectF& tile, bool on, const QColor& colour,
                bool hot);

} // namespace ts::sim
