#pragma once
// ThingLayout: where each switchable thing's picture goes on the screen. Every picture is a tile of
// at least 44 px (a finger's width) whatever the zoom, and no two tiles overlap: a tile sits on its
// sensor's spot when there is room, else at the nearest free spot on screen (off it only when the
// screen is full), with a thin line back to where the thing really is. Doors are hit along their
// doorway, where their leaf is drawn. Names go beside their tile where there is room. The layout depends
// only on the view, the house and whether names are shown, so a click hits exactly what is drawn.

#include "sim/viewtransform.h"

#include <QFont>
#include <QList>
#include <QRectF>
#include <QString>

namespace ts::sim {

class SimWorld;

struct PlacedThing
{
    int sensorId = 0;
    QString look;         ///< thingpainter.h; "door" for a door drawn by its leaf
    bool doorway = false; ///< a door of the house: the leaf is its picture, the tile only its hit area
    QPointF anchor;       ///< pixel of the thing's real spot
    QRectF tile;          ///< the picture (and what a click hits)
    QRectF nameBox;       ///< below the tile, when names are shown; empty otherwise
    QString name;         ///< the name shown (the house file's label in the program's language)
};

class ThingLayout
{
public:
    static constexpr double kMinTile = 44;

    /// Lays out every device of `world` for `view`; `names` reserves room for each name under its tile.
    static QList<PlacedThing> layOut(const SimWorld& world, const ViewTransform& view, bool names,
                                     const QFont& font);
    /// The thing whose tile (else whose name) holds `pixel`; 0 when none.
    static int thingAt(const QList<PlacedThing>& things, const QPointF& pixel);
};

} // namespace ts::sim
