#include "sim/pathplanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace ts::sim {

namespace {

constexpr int kFieldsKept = 40;            // goal fields, about 200 kB each for the robot house
constexpr size_t kFieldBytes = 64u << 20;  // ... and never more than 64 MB of them in a large house
constexpr double kComfortClearance = 0.55; // beyond this a cell costs nothing extra
constexpr double kNearPenalty = 3.0;       // extra cost per metre travelled right at the limit

double dist(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}; // the first four are straight, the rest diagonal
const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

} // namespace

double Plan::length() const
{
    double l = 0;
    for (qsizetype i = 1; i < points.size(); ++i)
        l += dist(points[i - 1], points[i]);
    return l;
}

PathPlanner::PathPlanner(const ClearanceMap& map) : m_map(map)
{
    const size_t n = static_cast<size_t>(map.width()) * static_cast<size_t>(map.height());
    m_cost.resize(n);
    m_parent.resize(n);
    m_stamp.assign(n, 0);
}

bool PathPlanner::cellFree(Cell c, double radius, const QList<Disk>& blockers) const
{
    if (clearanceOf(c) < radius)
        return false;
    if (blockers.isEmpty())
        return true;
    const QPointF p = m_map.centre(c);
    for (const Disk& d : blockers) {
        const double dx = p.x() - d.centre.x(), dy = p.y() - d.centre.y(), r = d.radius + radius;
        if (dx * dx + dy * dy < r * r)
            return false;
    }
    return true;
}

bool PathPlanner::fits(const QPointF& p, double radius, const QList<Disk>& blockers) const
{
    return cellFree(m_map.cellOf(p), radius, blockers);
}

bool PathPlanner::lineClear(const QPointF& a, const QPointF& b, double radius,
                            const QList<Disk>& blockers) const
{
    const double len = dist(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(len / (m_map.cellSize() * 0.5))));
    for (int i = 0; i <= n; ++i) {
        const QPointF p = a + (b - a) * (static_cast<double>(i) / n);
        if (!cellFree(m_map.cellOf(p), radius, blockers))
            return false;
    }
    return true;
}

bool PathPlanner::wallFreeLine(const QPointF& a, const QPointF& b) const
{
    const int n = std::max(1, static_cast<int>(std::ceil(dist(a, b) / 0.04)));
    for (int i = 0; i <= n; ++i)
        if (m_map.wallDistance(a + (b - a) * (static_cast<double>(i) / n)) < 0.01)
            return false;
    return true;
}

bool PathPlanner::nearestFree(const QPointF& p, double radius, const QList<Disk>& blockers,
                              double maxDistance, Cell& out, bool mustSeePoint) const
{
    const Cell c0 = m_map.cellOf(p);
    if (m_map.contains(c0) && cellFree(c0, radius, blockers)) {
        out = c0;
        return true;
    }
    // Rings of growing size; among the free cells of the first ring that has any, the nearest wins.
    const int maxRing = static_cast<int>(std::ceil(maxDistance / m_map.cellSize()));
    for (int r = 1; r <= maxRing; ++r) {
        double best = 1e9;
        bool found = false;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                if (std::max(std::abs(dx), std::abs(dy)) != r)
                    continue;
                const Cell c{c0.x + dx, c0.y + dy};
                if (!m_map.contains(c) || !cellFree(c, radius, blockers))
                    continue;
                const double d = dist(m_map.centre(c), p);
                if (d <= maxDistance && d < best && (!mustSeePoint || wallFreeLine(m_map.centre(c), p))) {
                    best = d;
                    out = c;
                    found = true;
                }
            }
        if (found)
            return true;
    }
    return false;
}

Plan PathPlanner::plan(const QPointF& from, const QPointF& to, const PlanOptions& options)
{
    Plan result;
    Cell start, goal;
    // The body may stand a little too close to something (a person who stood up from the sofa):
    // it first steps to the nearest cell where it fits.
    if (!nearestFree(from, options.radius, options.blockers, options.startSnap, start, true)) {
        result.failure = Plan::Failure::StartBlocked;
        return result;
    }
    // A snapped goal must see the real one without a wall between (a bed beyond the wall is not near).
    if (!nearestFree(to, options.radius, options.blockers, options.goalSnap, goal, true)) {
        result.failure = Plan::Failure::GoalBlocked;
        return result;
    }
    QList<Cell> cells;
    bool found = false;
    if (m_caching && options.reusable && options.blockers.isEmpty()) {
        // A goal the bodies go to again and again: one cost-to-goal field answers every later plan.
        const Field& field = fieldFor(goal, options.radius);
        found = descend(field, start, cells);
    } else {
        found = search(start, goal, options.radius, options.blockers, cells);
    }
    if (!found) {
        result.failure = Plan::Failure::NoWay;
    } else {
        QList<QPointF> raw;
        raw.reserve(cells.size() + 2);
        raw.append(from);
        // When the start was moved to a free cell, go through that cell's centre first.
        const qsizetype first = m_map.cellOf(from) == start ? 1 : 0;
        for (qsizetype i = first; i + 1 < cells.size(); ++i)
            raw.append(m_map.centre(cells[i]));
        raw.append(m_map.centre(goal));
        if (cells.size() == 1 && dist(from, m_map.centre(goal)) < 1e-9)
            raw.removeLast();
        result.points = smooth(raw, options.radius + options.smoothMargin, options.blockers);
        if (options.finishAtGoal && dist(result.points.last(), to) > 1e-6)
            result.points.append(to);
    }
    return result;
}

float PathPlanner::enterCost(Cell c, bool diagonal) const
{
    // Entering a cell costs its length, more when it is close to something.
    const double step = (diagonal ? std::sqrt(2.0) : 1.0) * m_map.cellSize();
    const double tight = std::max(0.0, kComfortClearance - clearanceOf(c)) / kComfortClearance;
    return static_cast<float>(step * (1.0 + kNearPenalty * tight));
}

const PathPlanner::Field& PathPlanner::fieldFor(Cell goal, double radius)
{
    const int r = qRound(radius * 1000);
    for (qsizetype i = 0; i < m_fields.size(); ++i) {
        if (m_fields[i]->goal == goal && m_fields[i]->radiusMm == r) {
            ++m_cacheHits;
            if (i)
                m_fields.move(i, 0); // most recently used first
            return *m_fields.first();
        }
    }
    ++m_searches;
    ++m_fieldsBuilt;
    auto field = std::make_shared<Field>();
    field->goal = goal;
    field->radiusMm = r;
    field->cost.assign(m_cost.size(), std::numeric_limits<float>::infinity());
    // Dijkstra outwards from the goal: cost[n] = cheapest way from n to the goal.
    using Entry = std::pair<float, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const int g = m_map.index(goal);
    field->cost[static_cast<size_t>(g)] = 0;
    open.push({0.f, g});
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (d > field->cost[static_cast<size_t>(i)])
            continue;
        const Cell c = m_map.cellAt(i);
        for (int k = 0; k < 8; ++k) {
            const Cell n{c.x + kDx[k], c.y + kDy[k]};
            if (!m_map.contains(n) || !cellFree(n, radius, {}))
                continue;
            // The way from n into c costs what entering c costs.
            const float cost = d + enterCost(c, k >= 4);
            float& slot = field->cost[static_cast<size_t>(m_map.index(n))];
            if (cost < slot) {
                slot = cost;
                open.push({cost, m_map.index(n)});
            }
        }
    }
    m_fields.prepend(field);
    const size_t fits =
        std::max<size_t>(1, kFieldBytes / std::max<size_t>(1, field->cost.size() * sizeof(float)));
    while (m_fields.size() > std::min<qsizetype>(kFieldsKept, qsizetype(fits)))
        m_fields.removeLast();
    return *m_fields.first();
}

bool PathPlanner::descend(const Field& field, Cell start, QList<Cell>& out) const
{
    out.clear();
    if (!std::isfinite(field.cost[static_cast<size_t>(m_map.index(start))]))
        return false;
    Cell c = start;
    out.append(c);
    const int limit = m_map.width() * m_map.height();
    while (!(c == field.goal) && out.size() < limit) {
        Cell best = c;
        float bestCost = std::numeric_limits<float>::infinity();
        for (int k = 0; k < 8; ++k) {
            const Cell n{c.x + kDx[k], c.y + kDy[k]};
            if (!m_map.contains(n))
                continue;
            const float v = field.cost[static_cast<size_t>(m_map.index(n))] + enterCost(n, k >= 4);
            if (v < bestCost) {
                bestCost = v;
                best = n;
            }
        }
        if (best == c)
            return false;
        c = best;
        out.append(c);
    }
    return c == field.goal;
}

bool PathPlanner::search(Cell start, Cell goal, double radius, const QList<Disk>& blockers, QList<Cell>& out)
{
    ++m_searches;
    ++m_search;
    if (m_search == 0) { // wrapped: forget every old stamp
        std::fill(m_stamp.begin(), m_stamp.end(), 0u);
        m_search = 1;
    }
    const double h = m_map.cellSize();
    auto heuristic = [&](Cell c) {
        const int dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
        return static_cast<float>(h * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy)));
    };
    using Entry = std::pair<float, int>; // (estimated total, cell index); ties go to the lower index
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const int s = m_map.index(start), g = m_map.index(goal);
    m_stamp[static_cast<size_t>(s)] = m_search;
    m_cost[static_cast<size_t>(s)] = 0;
    m_parent[static_cast<size_t>(s)] = -1;
    open.push({heuristic(start), s});
    while (!open.empty()) {
        const auto [f, i] = open.top();
        open.pop();
        const Cell c = m_map.cellAt(i);
        const float gi = m_cost[static_cast<size_t>(i)];
        if (f > gi + heuristic(c) + 1e-4f)
            continue; // a stale entry
        if (i == g)
            break;
        for (int k = 0; k < 8; ++k) {
            const Cell n{c.x + kDx[k], c.y + kDy[k]};
            if (!m_map.contains(n) || !cellFree(n, radius, blockers))
                continue;
            const float cost = gi + enterCost(n, k >= 4);
            const size_t ni = static_cast<size_t>(m_map.index(n));
            if (m_stamp[ni] == m_search && m_cost[ni] <= cost)
                continue;
            m_stamp[ni] = m_search;
            m_cost[ni] = cost;
            m_parent[ni] = i;
            open.push({cost + heuristic(n), static_cast<int>(ni)});
        }
    }
    if (m_stamp[static_cast<size_t>(g)] != m_search)
        return false;
    out.clear();
    for (int i = g; i != -1; i = m_parent[static_cast<size_t>(i)])
        out.prepend(m_map.cellAt(i));
    return true;
}

QList<QPointF> PathPlanner::smooth(const QList<QPointF>& raw, double radius,
                                   const QList<Disk>& blockers) const
{
    if (raw.size() <= 2)
        return raw;
    QList<QPointF> out{raw.first()};
    qsizetype anchor = 0;
    while (anchor < raw.size() - 1) {
        qsizetype next = anchor + 1;
        for (qsizetype j = anchor + 2; j < raw.size(); ++j) {
            if (lineClear(raw[anchor], raw[j], radius, blockers))
                next = j;
            else if (j - next > 12)
                break; // far past the last clear point: a corner, stop looking
        }
        out.append(raw[next]);
        anchor = next;
    }
    return out;
}

} // namespace ts::sim
