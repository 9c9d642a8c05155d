#pragma once
// PathPlanner: A* over a ClearanceMap for a round body of a given radius, avoiding optional round
// blockers (the person, when the robot finds them in its way), then smoothed by cutting corners
// wherever the straight line stays clear. Cells near obstacles cost a little more, so paths keep to
// the middle of doorways instead of grazing their frames.
//
// Goals the robot and the person return to (named places) are cached as cost-to-goal fields: the
// first plan to a goal floods the grid from it once (Dijkstra), and every later plan to it, from
// anywhere, walks down the field in a few microseconds. The field gives paths exactly as cheap as
// A*'s (ties may be broken differently). Plans around blockers are always fresh A* searches.

#include "sim/clearancemap.h"

#include <QHash>
#include <QList>
#include <QPointF>
#include <QString>
#include <memory>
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
    /// The same for the start (someone getting up from the bed first steps off it).
    double startSnap = 0.6;
    /// Append the exact goal after the snapped one (the person steps onto the seat; the robot never).
    bool finishAtGoal = false;
    /// A goal worth remembering (a named place); one-off goals are planned with A* alone.
    bool reusable = false;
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

    void setCaching(bool on)
    {
        m_caching = on;
        m_fields.clear();
    }
    bool caching() const { return m_caching; }
    /// Baseline for benchmarks: ask the walls and furniture for every cell instead of the map.
    void setNaive(bool on)
    {
        m_naive = on;
        m_fields.clear();
    }
    /// A* searches and goal fields built.
    quint64 searches() const { return m_searches; }
    quint64 fieldsBuilt() const { return m_fieldsBuilt; }
    /// Plans answered from a goal field built before.
    quint64 cacheHits() const { return m_cacheHits; }
    const ClearanceMap& map() const { return m_map; }

private:
    bool cellFree(Cell c, double radius, const QList<Disk>& blockers) const;
    float clearanceOf(Cell c) const { return m_naive ? m_map.exactClearance(c) : m_map.clearance(c); }
    /// The free cell nearest to p within maxDistance (breadth first), if any.
    bool nearestFree(const QPointF& p, double radius, const QList<Disk>& blockers, double maxDistance,
                     Cell& out, bool mustSeePoint = false) const;
    bool wallFreeLine(const QPointF& a, const QPointF& b) const;
    bool search(Cell start, Cell goal, double radius, const QList<Disk>& blockers, QList<Cell>& out);
    QList<QPointF> smooth(const QList<QPointF>& raw, double radius, const QList<Disk>& blockers) const;

    const ClearanceMap& m_map;
    bool m_caching = true;
    bool m_naive = false;
    struct Field
    {
        Cell goal;
        int radiusMm = 0;
        std::vector<float> cost; ///< cost from each cell to the goal; infinity where it cannot be reached
    };
    float enterCost(Cell c, bool diagonal) const;
    const Field& fieldFor(Cell goal, double radius);
    bool descend(const Field& field, Cell start, QList<Cell>& out) const;

    QList<std::shared_ptr<Field>> m_fields; // most recently used first
    quint64 m_searches = 0, m_cacheHits = 0, m_fieldsBuilt = 0;
    // Search buffers reused between searches; a stamp marks which entries belong to this search.
    std::vector<float> m_cost;
    std::vector<int> m_parent;
    std::vector<quint32> m_stamp;
    quint32 m_search = 0;
};

} // namespace ts::sim
