#pragma once
// UhDump: a reader of the MySQL dump of the original UH robot house database (2013, latin-1), as
// kept in data/uh-robot-house-2013/robot-house.sql. It reads CREATE TABLE column lists and INSERT rows
// (quoted strings with backslash escapes and doubled quotes, NULL, numbers; comments and MySQL's
// /*! ... */ hints between statements) and hands out the tables the import needs, by column name,
// so a dump with its columns in another order reads the same.
//
// Guarantees: the bytes are read as latin-1, as the dump is; a malformed statement is refused with
// the line it starts on; nothing is guessed for a missing column (the table is refused, naming it).

#include "core/util/result.h"

#include <QHash>
#include <QList>
#include <QString>
#include <QStringList>
#include <optional>

namespace ts::uh {

/// One table of the dump: its columns (from CREATE TABLE) and rows (NULL is nullopt).
struct SqlTable
{
    QString name;
    QStringList columns;
    QList<QList<std::optional<QString>>> rows;

    int column(const QString& name) const;
};

/// Every table with a CREATE TABLE, with the rows of its INSERT statements.
Result<QHash<QString, SqlTable>> parseDump(const QByteArray& latin1, const QString& fileName);

struct Sequence
{
    QString name;
    int priority = 0;
    bool interruptible = false;
    bool schedulable = false;
    QString scenario;
    QString description;
    int house = 1; ///< experimentalLocationId: 1 the UH robot house, 2 the ZUYD apartment
};

struct Rule
{
    QString sequence;
    int order = 0;
    QChar type; ///< 'R' a precondition, 'A' an action
    bool negated = false;
    int connector = 0; ///< 0 none, 1 AND, 2 OR (with the rule before)
    QString text;      ///< the original's English
    QString sql;       ///< 'R': the MySQL that tests it
    QString action;    ///< 'A': the CSV command
    int house = 1;
};

struct SensorRow
{
    int id = 0;
    QString value;
    int locationId = 0;
    QString name;
    int typeId = 0;
};

struct LocationRow
{
    int id = 0;
    QString name;
    int where = 0;
};

struct Data
{
    QList<Sequence> sequences; ///< in the dump's order
    QList<Rule> rules;         ///< ordered by sequence, house and ruleOrder
    QList<SensorRow> sensors;
    QList<LocationRow> locations;
};

/// The tables Sequences and ActionRules (required), Sensors and Locations (optional).
Result<Data> readDump(const QByteArray& latin1, const QString& fileName);
/// Reads a dump file (at most 32 MB).
Result<Data> loadDump(const QString& path);

} // namespace ts::uh
