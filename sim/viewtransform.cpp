#include "sim/viewtransform.h"

#include <algorithm>

namespace ts::sim {

void ViewTransform::fit(const QRectF& world, const QSizeF& viewport, double margin)
{
    m_viewport = viewport;
    m_centre = world.center();
    const double w = std::max(1.0, viewport.width() - 2 * margin);
    const double h = std::max(1.0, viewport.height() - 2 * margin);
    m_base = std::min(w / std::max(1e-6, world.width()), h / std::max(1e-6, world.height()));
    reset();
}

void ViewTransform::reset()
{
    m_zoom = 1;
    m_pan = {};
}

void ViewTransform::zoomBy(double factor, const QPointF& anchorPixel)
{
    const QPointF before = toWorld(anchorPixel);
    m_zoom = std::clamp(m_zoom * factor, 0.25, 12.0);
    const QPointF after = toPixel(before);
    m_pan += anchorPixel - after;
}

void ViewTransform::panBy(const QPointF& pixels)
{
    m_pan += pixels;
}

QPointF ViewTransform::toPixel(const QPointF& p) const
{
    const double s = scale();
    return {(p.x() - m_centre.x()) * s + m_viewport.width() / 2 + m_pan.x(),
            -(p.y() - m_centre.y()) * s + m_viewport.height() / 2 + m_pan.y()};
}

QPointF ViewTransform::toWorld(const QPointF& px) const
{
    const double s = scale();
    return {(px.x() - m_viewport.width() / 2 - m_pan.x()) / s + m_centre.x(),
            -(px.y() - m_viewport.height() / 2 - m_pan.y()) / s + m_centre.y()};
}

QRectF ViewTransform::toPixel(const QRectF& r) const
{
    return QRectF(toPixel(r.topLeft()), toPixel(r.bottomRight())).normalized();
}

QTransform ViewTransform::transform() const
{
    const double s = scale();
    QTransform t;
    t.translate(m_viewport.width() / 2 + m_pan.x(), m_viewport.height() / 2 + m_pan.y());
    t.scale(s, -s);
    t.translate(-m_centre.x(), -m_centre.y());
    return t;
}

} // namespace ts::sim
