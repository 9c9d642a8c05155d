#pragma once
// UhReport: what became of each of the original's sequences, as a Markdown table (the import writes
// it to docs/original-behaviours.md) and as short lines for the terminal.

#include "core/import/uhimporter.h"

namespace ts::uh {

struct Counts
{
    int sequences = 0;
    int full = 0, off = 0, refused = 0;
    int schedulable = 0;
    int schedulableFull = 0; ///< schedulable and imported fully, switched on
};

Counts count(const Mapping& mapping);
/// The whole report: the summary, the table, the sensor correspondences and the ignored rules.
QString markdown(const Mapping& mapping, const ImportResult& result, const QString& source);
/// One line per sequence and the summary, for the terminal.
QString plainText(const Mapping& mapping);

} // namespace ts::uh
