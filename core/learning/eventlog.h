#pragma once
// EventLog: a sensor/activity log from a real home, as the public data sets publish it: binary sensor
// intervals (on from start to end) and annotated activity intervals. Importers read the van Kasteren
// 2008 files, the UCI "ADLs recognition using binary sensors" files and CASAS-style event lines.
// Malformed lines are refused with the file, line number and what was wrong; nothing is half-read.

#include "util/result.h"
#include "util/timeutil.h"

#include <QStringList>

#include <vector>

namespace ts::learn {

struct Interval
{
    int id = 0;        ///< index into EventLog::sensors or EventLog::activities
    Millis start = 0;
    Millis end = 0;    ///< inclusive; end >= start
};

struct EventLog
{
    QString source;           ///< e.g. "van Kasteren 2008"
    QStringList sensors;
    QStringList activities;   ///< without the unlabelled class
    std::vector<Interval> readings;
    std::vector<Interval> labels;

    Millis firstTime() const;
    Millis lastTime() const;
};

namespace logimport {

/// A folder holding kasterenSenseData.txt and kasterenActData.txt.
Result<EventLog> kasteren(const QString& folder);
/// UCI ADL: a sensors file (start end location type place) and an activities file (start end activity).
Result<EventLog> uciAdl(const QString& sensorsFile, const QString& activitiesFile);
/// CASAS: lines "date time sensor value [activity [begin|end]]"; ON/OPEN/PRESENT start a reading,
/// OFF/CLOSE/ABSENT end it; numeric readings (temperatures, light levels) are skipped.
Result<EventLog> casas(const QString& file);
/// Picks the importer from what is in the folder (or the file, for CASAS).
Result<EventLog> load(const QString& path);

} // namespace logimport
} // namespace ts::learn
