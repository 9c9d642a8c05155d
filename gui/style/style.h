#pragma once
// The look for older eyes and hands: large type (16 pt by default, scalable), high contrast, and
// targets at least 44 pixels high. Applied once to the application; pages use the helpers for
// their headings, notes and big buttons so every screen looks the same.

#include <QSize>
#include <QString>

class QApplication;
class QLabel;
class QPushButton;
class QSpinBox;
class QWidget;

namespace ts::gui::style {

constexpr int kMinTarget = 44;      ///< pixels: the smallest button or field height
constexpr double kBasePoint = 16.0; ///< the default type size

/// Sets the font, palette and style sheet; `scale` 1.0 is kBasePoint.
void apply(QApplication& app, double scale = 1.0);
double scale();
/// Makes the type bigger (steps > 0) or smaller, between 0.75x and 2x; returns the new scale.
double zoom(QApplication& app, int steps);

/// The free area of the screen `w` is on, where windows are sized to fit; or the screen given to
/// setScreenRoom, so `teachshow screenshots --screen WxH` pictures the window as on that screen.
QSize screenRoom(const QWidget* w);
void setScreenRoom(QSize size);

/// "Was ich gelernt habe" as "Was ich\ngelernt habe": broken at the space nearest its middle, for a
/// name that is to stay whole where there is not the width for it on one line (a tab, a column).
QString onTwoLines(const QString& name);

QLabel* heading(const QString& text, QWidget* parent = nullptr);
QLabel* note(const QString& text, QWidget* parent = nullptr);
/// A label for refusals: red, bold, hidden while empty.
QLabel* problemLabel(QWidget* parent = nullptr);
void showProblem(QLabel* label, const QString& text);
/// A big button (the main action of a screen), green when `primary`.
QPushButton* bigButton(const QString& text, QWidget* parent = nullptr, bool primary = false);
/// Gives a spin box of minutes the suffix " minute" at 1 and " minutes" otherwise, as its value changes.
void minutesSuffix(QSpinBox* spin);

} // namespace ts::gui::style
