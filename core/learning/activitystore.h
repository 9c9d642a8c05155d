#pragma once
// ActivityStore: the activities Show Me knows ("Preparing food", and inside it "Making a hot drink").
//
// Activities nest up to three levels. Each has its own activity sensor (ids 900-999, kind 'activity'),
// created with it, so Teach Me can use "when I am preparing food" at once; recognition sets it.
// Names are unique regardless of case. Every refusal leaves the database as it was.

#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QList>
#include <optional>

namespace ts::learn {

constexpr int kMaxActivityDepth = 3;
/// Longest activity name: a few words ("Making a hot drink"); longer ones are refused, not cut.
constexpr int kMaxActivityName = 60;

struct Activity
{
    int id = 0;
    QString name;
    int parentId = 0; ///< 0: top level
    int sensorId = 0;
    int depth = 1; ///< 1 top level ... 3
};

class ActivityStore
{
public:
    /// Why `name` cannot name an activity or a recording by itself (empty, too long, a NUL or another
    /// control character), in plain words; empty when it can. Clashes are checked by create/rename.
    static QString nameProblem(const QString& name);

    ActivityStore(Database& db, SensorStore& sensors);

    /// A new activity (inside parentId when not 0) with its sensor.
    Result<Activity> create(const QString& name, int parentId = 0);
    Status rename(int id, const QString& name);
    /// Removes the activity, its sub-activities, their sensors, samples' labels and models.
    Status remove(int id);

    QList<Activity> all() const;
    std::optional<Activity> find(int id) const;
    std::optional<Activity> findByName(const QString& name) const;
    /// The activity and everything nested in it.
    QList<int> withDescendants(int id) const;
    /// Parent, grandparent... (nearest first).
    QList<int> ancestors(int id) const;

    Database& database() const { return m_db; }
    SensorStore& sensors() const { return m_sensors; }

private:
    Status checkName(const QString& name, int except) const;

    Database& m_db;
    SensorStore& m_sensors;
};

} // namespace ts::learn
