#pragma once
// The bad input catalogue (docs/bad-input.md): every entry point a person's text or file reaches is
// fed malformed and hostile values from a table. Each case is either refused (a plain, short message
// that names the field or says what to do, and nothing saved before changes) or accepted (stored
// byte for byte and read back the same). Cases register themselves here so one test can check that
// every case is in the document and every row of the document is a case.

#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QString>
#include <QStringList>
#include <vector>

namespace ts::catalogue {

enum class Outcome { Refused, Accepted };

struct Entry
{
    QString id;    ///< "house-07"
    QString point; ///< the entry point, as in the document ("house file")
    QString input; ///< what is fed, in a few words
    Outcome outcome;
};

/// Registers a case; returns true so a table can be registered at static initialisation.
bool add(const Entry& e);
const std::vector<Entry>& all();
/// The document's row for a case: "| id | point | input | refused |".
QString docRow(const Entry& e);

/// Checks a refusal's message: non-empty, at most 300 characters, no database words, no internal
/// names, no control characters, and containing `mention` (case-insensitive) when given.
/// Returns an empty string when it passes, else what is wrong.
QString messageProblem(const QString& message, const QString& mention = {});

/// Every row of every table (sorted), and with `store` the sensors as held in memory: two dumps are
/// equal exactly when nothing saved changed.
QString dump(Database& db, const SensorStore* store = nullptr);

// Hostile values used by several tables.
QString longText(int n = 10000);
QString sqlFragment(); ///< '); DROP TABLE behaviours;--
QString quotes();      ///< ' " “ ” in a sentence
QString chinese();
QString arabic();
QString emoji();
QString combining(); ///< e + combining acute, a + combining ring
QString withNul();
QString withControl(); ///< a bell and an escape

} // namespace ts::catalogue
