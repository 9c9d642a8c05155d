#pragma once
// ViewTransform: between house metres (x right, y up) and pixels (x right, y down) for a viewport.
// fit() shows a whole area; zoom and pan move from there. The window uses it for drawing and to
// turn a click into a point of the house; off-screen pictures use the fitted view.

#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QTransform>

namespace ts::sim {

class ViewTransform
{
public:
    /// Shows `world` whole and centred in a viewport of `viewport` pixels, `margin` pixels around it.
    void fit(const QRectF& world, const QSizeF& viewport, double margin = 16);

    /// Zooms by `factor` keeping the house point under `anchorPixel` where it is (the mouse wheel).
    void zoomBy(double factor, const QPointF& anchorPixel);
    void panBy(const QPointF& pixels);
    void reset();

    double zoom() const { return m_zoom; }
    /// Pixels per metre.
    double scale() const { return m_base * m_zoom; }
    QSizeF viewport() const { return m_viewport; }

    QPointF toPixel(const QPointF& world) const;
    QPointF toWorld(const QPointF& pixel) const;
    QRectF toPixel(const QRectF& world) const;
    double toPixels(double metres) const { return metres * scale(); }
    /// The same mapping as a QTransform (world -> pixels).
    QTransform transform() const;

private:
    QPointF m_centre; // house point at the middle of the viewport before panning
    QSizeF m_viewport{800, 600};
    double m_base = 50; // pixels per metre at zoom 1
    double m_zoom = 1;
    QPointF m_pan; // pixels
};

} // namespace ts::sim
