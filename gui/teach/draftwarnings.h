#pragma once
// Warnings while teaching (issue 12, item 5): combinations the person may teach that will not do what
// they expect, though the engine can save them. They never stop the person (the refusals are in
// Draft::toSpec and the templates); they say in plain words what will surprise and what to choose:
//   - two moments that never coincide: "the moment the TV is On" with "the Doorbell is Ringing" (a
//     doorbell rings for a moment; "while it rings" is another moment);
//   - "the moment it happens" for a state that is so already (it waits until it changes to it again);
//   - conditions that are always true (the TV On or Off; after 00:00) or a condition taught twice;
//   - conditions that can never all hold (the TV On and the TV Off).

#include "gui/teach/draft.h"

#include <QStringList>

namespace ts {
class SensorStore;
}

namespace ts::gui {

/// The warnings for `draft` now (the sensors' current values are read from `sensors`); empty when none.
QStringList draftWarnings(const Draft& draft, const HouseIndex& house, const SensorStore& sensors);

} // namespace ts::gui
