#pragma once
// EventLog: a sensor/activity log from a real home, as the public data sets publish it: binary sensor
// intervals (on from start to end) and annotated activity intervals. Importers read the van Kasteren
// 2008 files, the UCI "ADLs recognition using binary sensors" files and CASAS-style event lines.
//
// Real data sets carry slips (an activity that ends before it starts, a garbled time). By default a bad
// line is skipped and listed in EventLog::skipped (file, line, what is wrong), so the person sees every
// one; with ImportOptions::strict the first bad line refuses the whole data set. Either way a file that
// cannot be read, or that holds nothing, is refused with its name, and so is a sensor file and an
// activity file whose periods do not overlap (two homes mixed up); partial mismatches are warnings.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QStringList>
#include <vector>

namespace ts::learn {

struct Interval
{
    int id = 0; ///< index into EventLog::sensors or EventLog::activities
    Millis start = 0;
    Millis end = 0; ///< inclusive; end >= start
};

/// A line an importer left out, and why.
struct SkippedLine
{
    QString file; ///< the file's name (no folder)
    int line = 0; ///< 1-based
    QString what; ///< what is wrong, in plain words
};

struct ImportOptions
{
    bool strict = false; ///< refuse at the first bad line instead of skipping it
};

struct EventLog
{
    QString source; ///< the data set's name: its folder (or file) name, e.g. "kasteren-2008"
    QString house;  ///< the house, where the files say (UCI's "OrdonezA_Sensors.txt"), else empty
    QString format; ///< "van Kasteren", "UCI ADL" or "CASAS"
    QStringList sensors;
    QStringList activities; ///< without the unlabelled class
    std::vector<Interval> readings;
    std::vector<Interval> labels;
    std::vector<SkippedLine> skipped;
    QStringList warnings; ///< plain sentences: the data set was read, but something looks wrong

    Millis firstTime() const;
    Millis lastTime() const;
    /// Calendar days from the first event to the last, both counted.
    int dayCount() const;
    /// "kasteren-2008 (van Kasteren format)" or "uci (UCI ADL format, house OrdonezA)".
    QString title() const;
};

namespace logimport {

/// A folder holding kasterenSenseData.txt and kasterenActData.txt.
Result<EventLog> kasteren(const QString& folder, const ImportOptions& options = {});
/// UCI ADL: a sensors file (start end location type place) and an activities file (start end activity).
/// A sensor is its location, type and place together ("Door PIR Kitchen").
Result<EventLog> uciAdl(const QString& sensorsFile, const QString& activitiesFile,
                        const ImportOptions& options = {});
/// CASAS: lines "date time sensor value [activity [begin|end]]"; ON/OPEN/PRESENT start a reading,
/// OFF/CLOSE/ABSENT end it; numeric readings (temperatures, light levels) are skipped.
Result<EventLog> casas(const QString& file, const ImportOptions& options = {});
/// Picks the importer from what is in the folder (or the file, for CASAS).
Result<EventLog> load(const QString& path, const ImportOptions& options = {});

/// The most days a log may span: three years of 60 s slices (1.6 million), what a machine can hold.
constexpr int kMaxDays = 1100;

/// Refuses a log that spans more than kMaxDays (naming its longest line, where a wrong time usually is),
/// or whose sensor and activity periods do not overlap; adds warnings when most days with readings have
/// no activity, or the reverse. The importers call it; exposed for tests.
Status checkPeriods(EventLog& log);

} // namespace logimport
} // namespace ts::learn
