#pragma once
// UhMapping: turns the original robot house's sequences (uhdump) into behaviours of ours, in the
// behaviour file's JSON form (docs/behaviour-format.md), with an honest account of each one.
//
// A sequence becomes a behaviour (schedulable) or a skill (run by `sequence,0,NAME`); its 'R' rules
// become conditions (a sensor's value, "for more than", "within the last", times, the person's or the
// robot's location, semantic sensors 500-899), its 'A' rules actions (`base`, `speak`, `tray`, `cond`,
// `sequence`, `light`, `torso`, `GUI`, `sleep`). The original's sensors and locations are mapped to
// this house's (docs/decisions.md 89-98): ids 1-59 and the locations the built-in house shares are
// the same; the ZUYD apartment's are mapped by what they are (its doorbell to the doorbell ...).
//
// Guarantees: nothing is dropped silently. A rule or action that cannot be mapped faithfully leaves the
// behaviour switched off, with the rule and the reason in `problems` (and in its description, which
// the technical view shows); what is faithful but worth knowing is in `notes`. Mapping reads the
// house and the sensor store and changes nothing.

#include "core/import/uhdump.h"
#include "core/store/sensor.h"

#include <QJsonArray>
#include <QJsonObject>

namespace ts {
class HouseIndex;
class SensorStore;
} // namespace ts

namespace ts::uh {

/// One behaviour or skill to create.
struct Planned
{
    QString name;
    bool skill = false;
    int priority = 0;
    bool interruptible = true;
    bool enabled = true;
    QString description;
    QJsonArray conditions;
    QJsonArray actions;
};

struct MappedSequence
{
    enum class Result { Full, Off, Refused };
    Sequence original;
    Result result = Result::Full;
    bool faithful = true;      ///< every rule and action was mapped: run as a skill, it does what it did
    QStringList problems;      ///< why it is off or refused: "rule 3 (“…”): why"
    QStringList notes;         ///< faithful, but worth saying
    QStringList originalText;  ///< the original's English, one line per rule, in order
    QList<Planned> behaviours; ///< what it becomes (none when refused)
};

struct Mapping
{
    QList<SensorDef> sensors;        ///< semantic sensors to create
    QList<MappedSequence> sequences; ///< one per Sequences row, in the dump's order
    QStringList ignored;             ///< rules of sequences that are not in Sequences
    /// The original's sensor ids and what they became here ("503 goto" -> "goto: sofa, goto: table").
    QList<QPair<QString, QString>> sensorMap;
};

/// Maps the dump onto this house. Sensor ids for the semantic sensors are chosen free in `sensors`.
Mapping mapDump(const Data& data, const HouseIndex& house, const SensorStore& sensors);

/// "Full", "Off" ... as the report writes them.
QString resultName(MappedSequence::Result r);

} // namespace ts::uh
