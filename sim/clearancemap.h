#pragma once
// ClearanceMap: the house as a grid of small cells (5 cm by default), each holding the distance
// from its centre to the nearest wall or solid furniture. "Free for a body of radius r" is then one
// comparison, so the same map serves the robot (0.3 m) and the person (smaller), and inflating the
// obstacles by a radius costs nothing at planning time. Built once per house; never changes.

#include "core/house/housemodel.h"

#include <QPointF>
#include <QRectF>
#include <algorithm>
#include <vector>

namespace ts::sim {

struct Cell
{
    int x = 0, y = 0;
    bool operator==(const Cell&) const = default;
};

class ClearanceMap
{
public:
    /// Walls and solid furniture of the house; the grid covers the house with a margin around it.
    static ClearanceMap forHouse(const HouseModel& house, double cellSize = 0.05);

    int width() const { return m_width; }
    int height() const { return m_height; }
    double cellSize() const { return m_cell; }
    QRectF bounds() const { return m_bounds; }

    bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < m_width && c.y < m_height; }
    int index(Cell c) const { return c.y * m_width + c.x; }
    Cell cellAt(int index) const { return {index % m_width, index / m_width}; }
    Cell cellOf(const QPointF& p) const;
    QPointF centre(Cell c) const;

    /// Distance (m) from the cell's centre to the nearest obstacle; 0 outside the grid.
    float clearance(Cell c) const { return contains(c) ? m_clearance[static_cast<size_t>(index(c))] : 0.f; }
    float clearanceAt(const QPointF& p) const { return clearance(cellOf(p)); }
    /// The same distance computed from the walls and furniture on every call (what a planner without
    /// this map would do; the benchmark's baseline).
    float exactClearance(Cell c) const
    {
        return contains(c) ? static_cast<float>(std::min(3.0, obstacleDistance(centre(c)))) : 0.f;
    }
    /// Distance from p to the nearest wall only (furniture ignored), computed exactly.
    double wallDistance(const QPointF& p) const;

private:
    struct Segment
    {
        QPointF a, b;
        double halfThickness;
    };
    double obstacleDistance(const QPointF& p) const;

    QRectF m_bounds;
    double m_cell = 0.05;
    int m_width = 0, m_height = 0;
    std::vector<float> m_clearance;
    std::vector<Segment> m_walls;
    std::vector<QRectF> m_solids;
};

/// Distance from p to the segment ab.
double segmentDistance(const QPointF& p, const QPointF& a, const QPointF& b);

} // namespace ts::sim
