#pragma once
// Screenshots: pictures of the main window and of every Teach Me page, made headlessly (offscreen)
// by teaching the paper's medicine reminder the way a person would, for docs/screenshots/.

#include "util/result.h"

#include <QStringList>

namespace ts::gui {

class Session;

/// Writes the PNGs into `dir` (made if missing); returns their file names.
Result<QStringList> writeScreenshots(Session& session, const QString& dir);

} // namespace ts::gui
