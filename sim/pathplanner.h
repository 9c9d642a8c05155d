#pragma once
// PathPlanner: A* over a ClearanceMap for a round body of a given radius, avoiding optional round
// blockers (the person, when the robot finds them in its way), then smoothed by cutting corners
// wherever the straight line stays clear. Cells near obstacles cost a little more, so paths keep to
// the middle of doorways instead of grazing their frames.
//
// Plans are cached by (start cell, goal cell, radius, blockers): a robot that shuttles between the
// same places plans once. Caching never changes a result, only its cost (the map never changes).

#include "sim/clearancemap.h"

#include <QHash>
#include <QList>
#include <QPointF>
#include <QString>

#include <vector>

namespace ts::sim {

struct Disk
{
    QPointF centre;
    double radius = 0;
};

struct Plan
{
    enum class Failure { None, StartBlocked, GoalBlocked, NoWay };
    Failure failure = Failure::None;
    QList<QPointF> points; ///< from the start position to the goal, smoothed
    bool ok() const { return failure == Failure::None; }
    double length() const;
};

struct PlanOptions
{
    double radius = 0.3;
    /// How far the goal may move to the nearest cell the body fits in (a seat inside a sofa).
    double goalSnap = 0.1;
    /// Append the exact goal after the snapped one (the person steps onto the seat; the robot never).
    bool finishAtGoal = false;
    /// Corners are cut only where the line keeps this much more room than the radius.
    double smoothMargin = 0.03;
    QList<Disk> blockers;
};

class PathPlanner
{
public:
    explicit PathPlanner(const ClearanceMap& map);

    Plan plan(const QPointF& from, const QPointF& to, const PlanOptions& options);
    /// Whether a body of `radius` fits at p (and clears the blockers).
    bool fits(const QPointF& p, double radius, const QList<Disk>& blockers = {}) const;
    /// Whether the straight segment a-b is clear for the body.
    bool lineClear(const QPointF& a, const QPointF& b, double radius, const QList<Disk>& blockers) const;

    void setCaching(bool on) { m_caching = on; m_cache.clear(); }
    bool caching() const { return m_caching; }
    quint64 searches() const { return m_searches; }
    quint64 cacheHits() const { return m_cacheHits; }
    const ClearanceMap& map() const { return m_map; }

private:
    bool cellFree(Cell c, double radius, const QList<Disk>& blockers) const;
    /// The free cell nearest to p within maxDistance (breadth first), if any.
    bool nearestFree(const QPointF& p, double radius, const QList<Disk>& blockers, double maxDistance, Cell& out) const;
    bool search(Cell start, Cell goal, double radius, const QList<Disk>& blockers, QList<Cell>& out);
    QList<QPointF> smooth(const QList<QPointF>& raw, double radius, const QList<Disk>& blockers) const;

    const ClearanceMap& m_map;
    bool m_caching = true;
    QHash<QString, Plan> m_cache;
    QList<QString> m_cacheOrder;
    quint64 m_searches = 0, m_cacheHits = 0;
    // Search buffers reused between searches; a stamp marks which entries belong to this search.
    std::vector<float> m_cost;
    std::vector<int> m_parent;
    std::vector<quint32> m_stamp;
    quint32 m_search = 0;
};

} // namespace ts::sim
