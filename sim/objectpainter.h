#pragma once
// Drawing the house's movable objects (issue 15): each where SimWorld says it is now (on its surface,
// on the robot's tray, in the person's hands), as a small picture of what it is, named when carried.
// Kept apart from houserenderer.cpp, which calls it once, after the robot (carried things are on top).

class QPainter;

namespace ts::sim {

class SimWorld;
class ViewTransform;

void paintObjects(QPainter& p, const SimWorld& w, const ViewTransform& v);

} // namespace ts::sim
