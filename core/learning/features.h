#pragma once
// The temporal attributes Show Me may add to a sensor vector (the hour of day, the minutes since each
// sensor last changed), defined once for the live recogniser, its training and the slices that
// `teachshow evaluate` judges, so that what is judged is what runs in the window.
//
// They are used only when the examples span enough days to show real habits (kTemporalDays): a
// demonstration of a few minutes would otherwise teach "it is 10:03" or "the kettle changed under two
// minutes ago", and the activity would not be recognised tomorrow or after the demonstration's length.

#include "core/util/timeutil.h"

#include <QString>
#include <cmath>
#include <limits>

namespace ts::learn {

struct FeatureOptions
{
    bool timeOfDay = false;        ///< the hour of day (0..24, to the quarter of an hour)
    bool sinceChanged = false;     ///< per sensor: minutes since it last changed (capped at a day)
    bool previousActivity = false; ///< evaluation only: the previous slice's answer (see slicer.h)
};

namespace features {

/// Days of examples from which the temporal attributes are used.
constexpr int kTemporalDays = 7;
/// What Show Me uses for examples that span `days` calendar days.
inline FeatureOptions forSpan(int days)
{
    FeatureOptions f;
    f.timeOfDay = f.sinceChanged = days >= kTemporalDays;
    return f;
}

/// Minutes since a change, capped at a day, rounded more coarsely as they grow (1, 5, 15, 60 minutes) so
/// that rules read "under 5 minutes", not "under 4.37", and alike moments are alike; NaN when it never did.
inline float minutesSince(Millis elapsed)
{
    if (elapsed < 0)
        return std::numeric_limits<float>::quiet_NaN();
    const double m = std::min(1440.0, static_cast<double>(elapsed) / kMinute);
    const double step = m < 10 ? 1 : m < 60 ? 5 : m < 240 ? 15 : 60;
    return static_cast<float>(std::floor(m / step) * step);
}

/// Minutes the hour of day is rounded down to: a habit keeps its quarter of an hour, not its minute, so
/// rules read "Hour of day > 17.75" and the slices of alike moments are alike (decision 170).
constexpr int kHourStepMinutes = 15;
/// The hour of day (0..24), rounded down to kHourStepMinutes.
inline float hourOfDay(Millis t)
{
    const qint64 minutes = housetime::timeOfDay(t) / kMinute;
    return static_cast<float>(minutes / kHourStepMinutes * kHourStepMinutes) / 60.0f;
}

} // namespace features
} // namespace ts::learn
