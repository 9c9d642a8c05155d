#pragma once
// PlaceGroups: which places and sensors of a house are one thing for Show Me's learning (decision 160).
// The places the person can be at on one piece of furniture (its rectangle holds the place's point) are
// one place, and the pressure sensors that piece carries (a sensor's "furniture") are one sensor, on
// when any of them is: the five seats of the sofa are "Sofa", the sides of a bed "Bed". Furniture of the
// same name in the same room is one piece (an L-shaped sofa is drawn as two rectangles). Nothing new
// is needed in the house file; a house without furniture has no groups.
//
// The grouping is a default that the person's demonstrations can overrule, per activity:
// keptApart() says when joining a group's places would mix moments of the activity with moments of
// something else that only the place told apart (watching TV on seat 1, reading on seat 3).

#include "core/house/housemodel.h"
#include "core/util/result.h"

#include <QHash>
#include <QList>
#include <QString>
#include <vector>

namespace ts {
class Database;
}

namespace ts::learn {

struct PlaceGroup
{
    QString name;       ///< the furniture's name ("Sofa"), used for the joined place and sensor in rules
    QList<int> places;  ///< place ids, ascending; the first stands for all of them
    QList<int> sensors; ///< two-state sensors on the furniture, ascending; the first stands for all
};

/// Groups with at least two places or two sensors, in the order of the house's furniture.
std::vector<PlaceGroup> placeGroups(const HouseModel& house);
/// The groups of the house stored in the database (none when it holds no house).
std::vector<PlaceGroup> storedPlaceGroups(Database& db);

/// Moments of one yes/no question (is it this activity?), each its input vector (sensor id -> value).
/// Whether joining the group would put at least kApartMoments moments of the activity and as many of
/// something else on one vector where, before joining, only their places or seats told them apart.
constexpr int kApartMoments = 2;
bool keptApart(const PlaceGroup& group, const std::vector<QHash<int, double>>& vectors,
               const std::vector<int>& cls, const QList<int>& locationSensors);

/// The vector as learning sees it with the group joined: its places as the first place, its sensors
/// as the first sensor (on when any is), the others removed.
QHash<int, double> joined(const PlaceGroup& group, const QHash<int, double>& vector,
                          const QList<int>& locationSensors);

} // namespace ts::learn
