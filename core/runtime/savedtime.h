#pragma once
// The house time a database was last run at (the settings table, key "house_time"), so a simulated
// house resumes where it was left instead of at the wall clock (issue 11 item 4). Written by the
// house runtime as it steps and when it closes; nothing else writes it.

#include "core/store/database.h"
#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <optional>

namespace ts::savedtime {

/// The stored house time; nothing when the house never ran or the value cannot be read.
std::optional<Millis> load(Database& db);
/// Stores t (replacing what was there).
Status save(Database& db, Millis t);

} // namespace ts::savedtime
