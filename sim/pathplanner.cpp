#include "sim/pathplanner.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace ts::sim {

namespace {

constexpr int kCacheSize = 128;
constexpr double kComfortClearance = 0.55; // beyond this a cell costs nothing extra
constexpr double kNearPenalty = 3.0;       // extra cost per metre travelled right at the limit

double dist(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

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
    if (m_map.clearance(c) < radius)
        return false;
    if (blockers.isEmpty())
        return true;
    const QPointF p = m_map.centre(c);
    for (const Disk& d : blockers)
        if (dist(p, d.centre) < d.radius + radius)
            return false;
    return true;
}

bool PathPlanner::fits(const QPointF& p, double radius, const QList<Disk>& blockers) const
{
    return cellFree(m_map.cellOf(p), radius, blockers);
}

bool PathPlanner::lineClear(const QPointF& a, const QPointF& b, double radius, const QList<Disk>& blockers) const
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

bool PathPlanner::nearestFree(const QPointF& p, double radius, const QList<Disk>& blockers, double maxDistance,
                              Cell& out) const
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
                if (d <= maxDistance && d < best) {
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
    if (!nearestFree(from, options.radius, options.blockers, 0.6, start)) {
        result.failure = Plan::Failure::StartBlocked;
        return result;
    }
    if (!nearestFree(to, options.radius, options.blockers, options.goalSnap, goal)) {
        result.failure = Plan::Failure::GoalBlocked;
        return result;
    }
    QString key;
    if (m_caching) {
        key = QStringLiteral("%1,%2>%3,%4 r%5 g%6 %7 m%8")
                  .arg(start.x).arg(start.y).arg(goal.x).arg(goal.y)
                  .arg(qRound(options.radius * 1000)).arg(qRound(options.goalSnap * 1000))
                  .arg(options.finishAtGoal ? 1 : 0)
                  .arg(qRound(options.smoothMargin * 1000));
        for (const Disk& d : options.blockers) {
            const Cell c = m_map.cellOf(d.centre);
            key += QStringLiteral(" b%1,%2,%3").arg(c.x).arg(c.y).arg(qRound(d.radius * 1000));
        }
        auto it = m_cache.constFind(key);
        if (it != m_cache.constEnd()) {
            ++m_cacheHits;
            Plan cached = *it;
            if (cached.ok() && !cached.points.isEmpty()) {
                cached.points.first() = from; // the exact start within the cell
                if (options.finishAtGoal)
                    cached.points.last() = to;
            }
            return cached;
        }
    }
    QList<Cell> cells;
    if (!search(start, goal, options.radius, options.blockers, cells)) {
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
    if (m_caching) {
        m_cache.insert(key, result);
        m_cacheOrder.append(key);
        if (m_cacheOrder.size() > kCacheSize)
            m_cache.remove(m_cacheOrder.takeFirst());
    }
    return result;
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
    static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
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
            const double step = (k < 4 ? 1.0 : std::sqrt(2.0)) * h;
            const double tight = std::max(0.0, kComfortClearance - m_map.clearance(n)) / kComfortClearance;
            const float cost = gi + static_cast<float>(step * (1.0 + kNearPenalty * tight));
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

QList<QPointF> PathPlanner::smooth(const QList<QPointF>& raw, double radius, const QList<Disk>& blockers) const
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
