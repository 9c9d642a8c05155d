#include "core/learning/placegroups.h"

#include "core/house/houseinstaller.h"

#include <QSet>
#include <algorithm>
#include <map>
#include <utility>

namespace ts::learn {

namespace {
constexpr double kOnEdge = 0.05; // metres: a seat's point drawn on the furniture's edge still counts

bool holds(const HouseFurniture& f, double x, double y)
{
    return x >= std::min(f.x0, f.x1) - kOnEdge && x <= std::max(f.x0, f.x1) + kOnEdge &&
           y >= std::min(f.y0, f.y1) - kOnEdge && y <= std::max(f.y0, f.y1) + kOnEdge;
}

/// A vector as a comparable key, its entries in sensor order.
using Key = std::vector<std::pair<int, double>>;
Key keyOf(const QHash<int, double>& v)
{
    Key k;
    k.reserve(static_cast<size_t>(v.size()));
    for (auto it = v.begin(); it != v.end(); ++it)
        k.emplace_back(it.key(), it.value());
    std::sort(k.begin(), k.end());
    return k;
}
} // namespace

std::vector<PlaceGroup> placeGroups(const HouseModel& house)
{
    // One piece per (room, name): the furniture keys that make it up.
    std::vector<PlaceGroup> pieces;
    QHash<QString, size_t> pieceOf; // "room/name" -> index
    QHash<QString, size_t> pieceOfKey;
    for (const HouseFurniture& f : house.furniture) {
        const QString id = QStringLiteral("%1/%2").arg(f.roomId).arg(f.name.toCaseFolded());
        if (!pieceOf.contains(id)) {
            pieceOf.insert(id, pieces.size());
            pieces.push_back({f.name, {}, {}});
        }
        pieceOfKey.insert(f.key, pieceOf.value(id));
    }
    QSet<int> placed;
    for (const HouseFurniture& f : house.furniture)
        for (const HousePlace& p : house.places)
            if (p.person && !placed.contains(p.id) && p.roomId == f.roomId && holds(f, p.x, p.y)) {
                pieces[pieceOfKey.value(f.key)].places << p.id;
                placed.insert(p.id);
            }
    for (const HouseSensor& s : house.sensors)
        if (!s.furniture.isEmpty() && pieceOfKey.contains(s.furniture) && s.type == QLatin1String("pressure"))
            pieces[pieceOfKey.value(s.furniture)].sensors << s.id;
    std::vector<PlaceGroup> out;
    for (PlaceGroup& g : pieces) {
        std::sort(g.places.begin(), g.places.end());
        std::sort(g.sensors.begin(), g.sensors.end());
        if (g.places.size() >= 2 || g.sensors.size() >= 2)
            out.push_back(std::move(g));
    }
    return out;
}

std::vector<PlaceGroup> storedPlaceGroups(Database& db)
{
    auto house = houseinstaller::storedHouse(db);
    return house ? placeGroups(*house) : std::vector<PlaceGroup>{};
}

QHash<int, double> joined(const PlaceGroup& g, const QHash<int, double>& vector,
                          const QList<int>& locationSensors)
{
    QHash<int, double> out = vector;
    for (int id : locationSensors) {
        const auto it = out.find(id);
        if (it != out.end() && g.places.contains(static_cast<int>(it.value())))
            it.value() = g.places.first();
    }
    if (g.sensors.isEmpty())
        return out;
    bool seen = false, on = false;
    for (int id : g.sensors) {
        const auto it = out.find(id);
        if (it == out.end())
            continue;
        seen = true;
        on = on || it.value() != 0;
        out.erase(it);
    }
    if (seen)
        out.insert(g.sensors.first(), on ? 1 : 0);
    return out;
}

bool keptApart(const PlaceGroup& g, const std::vector<QHash<int, double>>& vectors,
               const std::vector<int>& cls, const QList<int>& locationSensors)
{
    // Per joined vector: how many moments of each class, per vector before joining.
    std::map<Key, std::map<Key, std::pair<int, int>>> byJoined;
    for (size_t i = 0; i < vectors.size(); ++i) {
        auto& counts = byJoined[keyOf(joined(g, vectors[i], locationSensors))][keyOf(vectors[i])];
        (cls[i] == 1 ? counts.second : counts.first) += 1;
    }
    for (const auto& [key, originals] : byJoined) {
        if (originals.size() < 2)
            continue; // joining mixed nothing here
        // Moments of each class that another original vector contradicts only through the group.
        for (const auto& [a, countsA] : originals)
            for (const auto& [b, countsB] : originals)
                if (a != b && countsA.second >= kApartMoments && countsB.first >= kApartMoments)
                    return true;
    }
    return false;
}

} // namespace ts::learn
