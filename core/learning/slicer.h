#pragma once
// Time slices of an EventLog: the standard protocol of the activity-recognition literature (van
// Kasteren et al. 2008). The log is cut into fixed slices (60 s); each slice is one case whose class is
// the activity annotated there (a later-starting activity wins where two overlap; "idle" where none is)
// and whose attributes are one per sensor, in one of three representations:
//   raw          - 1 when the sensor was on at any moment of the slice;
//   change point - 1 when the sensor switched on or off within the slice;
//   last fired   - 1 for the sensor that switched last (until another one does).
// Optional extra attributes: the time of day (hours), the minutes since each sensor last switched,
// and the previous slice's activity (when testing, the learner's own previous answer is used).

#include "core/learning/dataset.h"
#include "core/learning/eventlog.h"

#include <optional>

namespace ts::learn {

enum class Representation { Raw, ChangePoint, LastFired };

QString representationName(Representation r);
std::optional<Representation> representationFromName(const QString& name);

struct SliceOptions
{
    Millis width = kMinute;
    Representation representation = Representation::Raw;
    bool timeOfDay = false;
    bool sinceFired = false;
    bool previousActivity = false;
};

struct SliceSet
{
    Dataset data;
    std::vector<int> day;         ///< per slice: its calendar day, 0 = the log's first
    std::vector<QString> dayName; ///< per day: "2008-02-25"
    int previousAttribute = -1;   ///< the previous-activity attribute, when asked for
    Millis start = 0;             ///< start of the first slice
};

SliceSet makeSlices(const EventLog& log, const SliceOptions& options);

} // namespace ts::learn
