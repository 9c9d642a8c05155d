#pragma once
// A Teach Me page's contents in an area that scrolls only up and down (issue 12 item 2): on a small
// screen or with Bigger text the page's buttons stay reachable by scrolling, while the area is never
// narrower than what its contents need, so nothing is cut at the side and nothing scrolls sideways.

class QWidget;

namespace ts::gui {

/// Makes `page`'s layout hold one such area and returns the widget inside it, for the page's own layout.
QWidget* scrollingBody(QWidget* page);

} // namespace ts::gui
