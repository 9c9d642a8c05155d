#pragma once
// BehaviourService: what Teach Me (the GUI) and `teachshow` use to manage behaviours.
//
// The person works with user behaviours (a template and its fields); each one generates a group of
// behaviours and semantic sensors that is created, changed, enabled, disabled and deleted as one, in
// one transaction: on any failure nothing saved before changes. Technical users may look at the
// generated behaviours (with their SQL) and set priorities and the interruptible flag. Skills are
// named action sequences; the built-in ones are "come to me" and "go to <place>" for each robot place.
// Every message is a plain English sentence.

#include "core/behaviour/behaviour.h"
#include "core/behaviour/templatespec.h"

#include <QByteArray>
#include <QHash>
#include <QJsonObject>
#include <QObject>
#include <QSet>
#include <QStringList>

namespace ts {

class BehaviourStore;
class Database;
class SensorStore;
class HouseIndex;

/// A skill to save: its name, its steps, and where it came from for messages ("skills[3]", or empty).
struct NamedSkill
{
    QString name;
    QList<ActionPtr> actions;
    QString where;
};

struct UserBehaviour
{
    int id = 0;
    QString name;
    TemplateSpec spec;
    bool enabled = true;
    Millis createdAt = 0;
    Millis updatedAt = 0;
    QList<int> behaviourIds; ///< the generated behaviours
    QList<int> sensorIds;    ///< the semantic sensors made for it
    /// Why its stored form no longer reads (a sensor it names was removed); empty when it reads. Such a
    /// behaviour is shown with this reason and exported as it was stored, never as an empty one.
    QString unreadable;
    QJsonObject stored; ///< the stored form, as saved
};

/// Why skills that call each other as `calls` says (lower-case name -> names it runs) cannot be saved,
/// looking from `starts`: a cycle, or a chain longer than kMaxSkillChain; empty when they can. Linear in
/// the number of skills and calls.
QString skillGraphProblem(const QHash<QString, QStringList>& calls, const QStringList& starts);

class BehaviourService : public QObject
{
    Q_OBJECT
public:
    BehaviourService(Database& db, SensorStore& sensors, HouseIndex& house, QObject* parent = nullptr);

    // The person's behaviours.
    Result<QList<UserBehaviour>> userBehaviours() const;
    Result<UserBehaviour> userBehaviour(int id) const;
    /// Plain reasons the spec cannot be saved ("there is nothing for the robot to say"); empty when fine.
    QStringList problems(const TemplateSpec& spec) const;
    /// The spec as sentences: "Every day at 17:00: come to me and say “It's time for your medicine”."
    QStringList render(const TemplateSpec& spec) const;
    Result<int> create(const TemplateSpec& spec);
    Status update(int id, const TemplateSpec& spec);
    Status remove(int id);
    Status setEnabled(int id, bool enabled);
    /// The person answered a diary reminder: it will not be said again today.
    Status acknowledge(int id);

    // The technical view.
    /// Every behaviour (skills included), ordered by id.
    Result<QList<Behaviour>> behaviours() const;
    Result<QList<Behaviour>> generatedBehaviours(int userBehaviourId) const;
    Status setPriority(int behaviourId, int priority);
    Status setInterruptible(int behaviourId, bool interruptible);
    /// Once per occasion: after a run it waits until its conditions have been false again.
    Status setOncePerOccasion(int behaviourId, bool once);
    /// A behaviour written by a technical user (not from a template); its name must be unused.
    Result<int> addBehaviour(const Behaviour& behaviour);

    // Skills.
    Result<QList<Behaviour>> skills() const;
    /// Saves a sequence of actions as a skill; refuses a cycle ("“A” runs “B”, which runs “A”").
    Result<int> saveSkill(const QString& name, const QList<ActionPtr>& actions);
    /// Saves several skills at once, all or none, in any order of who runs whom (a file's skills):
    /// refuses a cycle or a chain longer than kMaxSkillChain; returns their ids in the list's order.
    Result<QList<int>> saveSkills(const QList<NamedSkill>& skills);
    Status removeSkill(const QString& name);
    /// Creates (or refreshes) "come to me", "lower the tray if it is empty" and "go to <place>" (named
    /// the same in every language), and removes the unused copies an earlier version made in another.
    Status ensureBuiltInSkills();
    /// The names ensureBuiltInSkills() makes (not exported: every home has them; not listed as taught).
    QSet<QString> builtInSkillNames() const;

    // Moving behaviours between homes (docs/behaviour-format.md).
    Result<QByteArray> exportJson() const;
    /// Writes exportJson() to `path` atomically (a file that was there stays whole until the new one is
    /// complete); the message names the file when it cannot be written.
    Status exportFile(const QString& path) const;
    /// Imports every user behaviour and technical behaviour in a file, all or none; returns how many.
    Result<int> importJson(const QByteArray& json, const QString& fileName);
    /// Reads a behaviours file and imports it (a folder, a missing or an unreadable file is refused).
    Result<int> importFile(const QString& path);

signals:
    /// Behaviours were created, changed or removed: a scheduler should reload.
    void changed();

private:
    /// Emits changed() when `saved` succeeded; returns it.
    Status announce(const Status& saved);
    bool skillExists(const QString& name) const;
    /// Within ensureBuiltInSkills()' transaction.
    Status removeTranslatedCopies(BehaviourStore& store);
    Result<int> importAll(const QByteArray& json, const QString& fileName);

    Database& m_db;
    SensorStore& m_sensors;
    HouseIndex& m_house;
};

} // namespace ts
