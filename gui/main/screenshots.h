#pragma once
// Screenshots: pictures of the main window and of every Teach Me page, made headlessly (offscreen)
// by teaching the paper's medicine reminder the way a person would, for docs/screenshots/.

#include "core/util/result.h"

#include <QSize>
#include <QStringList>

namespace ts::gui {

class Language;
class Session;

/// Writes the PNGs into `dir` (made if missing); returns their file names. The main window fills a
/// screen of `screen` pixels and no dialog is larger (docs/ uses 1366x768, the smallest screen).
Result<QStringList> writeScreenshots(Session& session, Language& language, const QString& dir,
                                     QSize screen = {1366, 768});
/// Reads "1366x768" (640x480 to 7680x4320); the refusal says what is wrong in plain words.
Result<QSize> parseScreenSize(const QString& text);

} // namespace ts::gui
