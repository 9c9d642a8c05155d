#pragma once
// The fields the "When" page's panels share: an amount with its unit (seconds, minutes, hours, each
// unit's length stored as the item's data), reading and showing a duration through them, choosing an
// item by its data, and a list that does not widen the page. Their words keep the page's translation
// context ("ts::gui::WhenPage"): they are the page's words, whichever panel shows them.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QVariant>

class QComboBox;
class QSpinBox;
class QWidget;

namespace ts::gui::whenfields {

/// A list of units (seconds, minutes, hours) starting at `unit`.
QComboBox* unitCombo(QWidget* parent, const QString& name, Millis unit = kMinute);
/// An amount of 0 to 999 starting at `value`.
QSpinBox* amountSpin(QWidget* parent, const QString& name, int value);
/// The duration an amount and its unit give; a plain reason when it is nothing.
Result<Millis> duration(const QSpinBox* amount, const QComboBox* unit);
/// Shows `d` in an amount and its unit (the largest unit it is a whole number of).
void showDuration(QSpinBox* amount, QComboBox* unit, Millis d);
/// Chooses the item whose data is `data`; the choice stays when there is none.
void choose(QComboBox* c, const QVariant& data);
/// A list as wide as the page gives it (long names of places and things do not widen the page); it
/// shows its whole names when opened.
void narrow(QComboBox* c);

} // namespace ts::gui::whenfields
