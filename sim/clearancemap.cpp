#include "sim/clearancemap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::sim {

namespace {

constexpr double kMargin = 0.6;     // grid margin around the house (m)
constexpr float kMaxClearance = 3.f; // distances beyond this are not interesting

double rectDistance(const QPointF& p, const QRectF& r)
{
    const double dx = std::max({r.left() - p.x(), 0.0, p.x() - r.right()});
    const double dy = std::max({r.top() - p.y(), 0.0, p.y() - r.bottom()});
    return std::hypot(dx, dy);
}

} // namespace

double segmentDistance(const QPointF& p, const QPointF& a, const QPointF& b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    double t = len2 > 0 ? QPointF::dotProduct(p - a, ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const QPointF q = a + t * ab;
    return std::hypot(p.x() - q.x(), p.y() - q.y());
}

ClearanceMap ClearanceMap::forHouse(const HouseModel& house, double cellSize)
{
    ClearanceMap m;
    m.m_cell = cellSize;
    QRectF box;
    auto grow = [&box](const QPointF& p) { box = box.isNull() ? QRectF(p, QSizeF(1e-6, 1e-6)) : box.united(QRectF(p, QSizeF(1e-6, 1e-6))); };
    for (const HouseWall& w : house.walls) {
        m.m_walls.push_back({w.from, w.to, w.thickness / 2});
        grow(w.from);
        grow(w.to);
    }
    for (const HouseRoom& r : house.rooms)
        for (const QPointF& p : r.polygon)
            grow(p);
    for (const HouseFurniture& f : house.furniture) {
        // QRectF with y growing upwards: top() is the smaller y, which is what rectDistance expects.
        const QRectF r(QPointF(std::min(f.x0, f.x1), std::min(f.y0, f.y1)), QPointF(std::max(f.x0, f.x1), std::max(f.y0, f.y1)));
        if (f.solid)
            m.m_solids.push_back(r);
    }
    if (box.isNull())
        box = QRectF(0, 0, 1, 1);
    box.adjust(-kMargin, -kMargin, kMargin, kMargin);
    // Align the grid to whole cells so cell centres fall at the same places for every house.
    const double x0 = std::floor(box.left() / cellSize) * cellSize;
    const double y0 = std::floor(box.top() / cellSize) * cellSize;
    m.m_width = static_cast<int>(std::ceil((box.right() - x0) / cellSize));
    m.m_height = static_cast<int>(std::ceil((box.bottom() - y0) / cellSize));
    m.m_bounds = QRectF(x0, y0, m.m_width * cellSize, m.m_height * cellSize);
    m.m_clearance.resize(static_cast<size_t>(m.m_width) * static_cast<size_t>(m.m_height));
    for (int y = 0; y < m.m_height; ++y)
        for (int x = 0; x < m.m_width; ++x)
            m.m_clearance[static_cast<size_t>(y * m.m_width + x)] =
                static_cast<float>(std::min<double>(kMaxClearance, m.obstacleDistance(m.centre({x, y}))));
    return m;
}

double ClearanceMap::obstacleDistance(const QPointF& p) const
{
    double d = std::min(kMaxClearance * 1.0, wallDistance(p));
    for (const QRectF& r : m_solids)
        d = std::min(d, rectDistance(p, r));
    return d;
}

double ClearanceMap::wallDistance(const QPointF& p) const
{
    double d = std::numeric_limits<double>::max();
    for (const Segment& s : m_walls)
        d = std::min(d, std::max(0.0, segmentDistance(p, s.a, s.b) - s.halfThickness));
    return d;
}

Cell ClearanceMap::cellOf(const QPointF& p) const
{
    return {static_cast<int>(std::floor((p.x() - m_bounds.left()) / m_cell)),
            static_cast<int>(std::floor((p.y() - m_bounds.top()) / m_cell))};
}

QPointF ClearanceMap::centre(Cell c) const
{
    return {m_bounds.left() + (c.x + 0.5) * m_cell, m_bounds.top() + (c.y + 0.5) * m_cell};
}

} // namespace ts::sim
