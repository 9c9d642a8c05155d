#pragma once
// The review page's reading of a planned step (issue 15): what the robot would do were it to fetch or
// carry now, its plan's first steps in plain words ("“Bring me the cup”: as the house is now I will go to
// the Kitchen worktop, pick up the cup, come to you and hand you the cup on my tray."), or, when there is no
// plan now, why, and that it can be saved all the same (it plans again each time: the house may change).

#include "gui/teach/draft.h"

#include <QCoreApplication>
#include <QStringList>

namespace ts::gui {

class Session;

struct PlanPreview
{
    Q_DECLARE_TR_FUNCTIONS(ts::gui::PlanPreview)
public:
    /// How many of a plan's steps are read out; the rest is "…".
    static constexpr int kFirstSteps = 5;

    /// One sentence for each planned step of the draft (none when it has none).
    static QStringList sentences(const Draft& draft, Session& session);
};

} // namespace ts::gui
