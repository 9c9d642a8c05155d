#pragma once
// BehaviourStore: behaviours, their preconditions and actions in the database (migration 2). Each
// precondition is stored in structured form (JSON) beside its plain text and its SQL, as the
// original system kept both. A behaviour whose stored form no longer reads (a sensor was removed)
// loads as unavailable, with the reason, instead of breaking the others.

#include "core/behaviour/behaviour.h"

#include <QList>
#include <QString>

namespace ts {

class Database;
class HouseIndex;

struct UnavailableBehaviour
{
    int id = 0;
    QString name;
    QString reason;
};

class BehaviourStore
{
public:
    BehaviourStore(Database& db, const HouseIndex& house);

    /// Every behaviour that reads, ordered by id; the ones that do not go to `unavailable`.
    Result<QList<Behaviour>> loadAll(QList<UnavailableBehaviour>* unavailable = nullptr) const;
    Result<Behaviour> load(int id) const;
    /// Inserts a behaviour (id 0) with its preconditions and actions; returns the new id.
    Result<int> insert(const Behaviour& b);
    Status remove(int id);
    Status setFlags(int id, int priority, bool interruptible, bool enabled);
    /// The id of the behaviour with this name, 0 when none.
    int idByName(const QString& name) const;

private:
    Database& m_db;
    const HouseIndex& m_house;
};

} // namespace ts
