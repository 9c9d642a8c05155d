#include "sim/clearancemap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::sim {

namespace {

constexpr double kMargin = 0.6;         // grid margin around the house (m)
constexpr float kMaxClearance = 3.f;    // distances beyond this are not interesting
constexpr qint64 kMaxCells = 4'000'000; // 16 MB of clearances: 100 m by 100 m at 5 cm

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
    auto grow = [&box](const QPointF& p) {
        box = box.isNull() ? QRectF(p, QSizeF(1e-6, 1e-6)) : box.united(QRectF(p, QSizeF(1e-6, 1e-6)));
    };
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
        const QRectF r(QPointF(std::min(f.x0, f.x1), std::min(f.y0, f.y1)),
                       QPointF(std::max(f.x0, f.x1), std::max(f.y0, f.y1)));
        if (f.solid)
            m.m_solids.push_back(r);
    }
    if (box.isNull())
        box = QRectF(0, 0, 1, 1);
    box.adjust(-kMargin, -kMargin, kMargin, kMargin);
    // A bounded grid: a house too large for 5 cm cells (house files refuse more than 100 m across; a
    // house made in code might not) gets coarser cells instead of gigabytes of them.
    const double area = box.width() * box.height();
    if (area / (cellSize * cellSize) > double(kMaxCells))
        cellSize = std::sqrt(area / double(kMaxCells)) * 1.001;
    m.m_cell = cellSize;
    // Align the grid to whole cells so cell centres fall at the same places for every house.
    const double x0 = std::floor(box.left() / cellSize) * cellSize;
    const double y0 = std::floor(box.top() / cellSize) * cellSize;
    m.m_width = static_cast<int>(std::ceil((box.right() - x0) / cellSize));
    m.m_height = static_cast<int>(std::ceil((box.bottom() - y0) / cellSize));
    m.m_bounds = QRectF(x0, y0, m.m_width * cellSize, m.m_height * cellSize);
    // Each obstacle lowers only the cells within kMaxClearance of it (the rest stay at the cap), so
    // the work grows with the obstacles' surroundings, not with cells times obstacles. The values are
    // those of obstacleDistance() for every cell.
    m.m_clearance.assign(static_cast<size_t>(m.m_width) * static_cast<size_t>(m.m_height), kMaxClearance);
    auto lower = [&m](const QRectF& around, const auto& distance) {
        const Cell a = m.cellOf(around.topLeft()), b = m.cellOf(around.bottomRight());
        const int x0 = std::max(0, a.x), y0 = std::max(0, a.y);
        const int x1 = std::min(m.m_width - 1, b.x), y1 = std::min(m.m_height - 1, b.y);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                float& c = m.m_clearance[static_cast<size_t>(y) * static_cast<size_t>(m.m_width) +
                                         static_cast<size_t>(x)];
                c = std::min(c, static_cast<float>(distance(m.centre({x, y}))));
            }
    };
    const double reach = kMaxClearance + cellSize;
    for (const Segment& s : m.m_walls) {
        const QRectF around =
            QRectF(s.a, s.b).normalized().adjusted(-reach - s.halfThickness, -reach - s.halfThickness,
                                                   reach + s.halfThickness, reach + s.halfThickness);
        lower(around, [&s](const QPointF& p) {
            return std::max(0.0, segmentDistance(p, s.a, s.b) - s.halfThickness);
        });
    }
    for (const QRectF& r : m.m_solids)
        lower(r.adjusted(-reach, -reach, reach, reach),
              [&r](const QPointF& p) { return rectDistance(p, r); });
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
