#pragma once
// HouseRenderer: draws the simulated house with QPainter: the floor plan with room names, furniture,
// doors that show open or closed, appliances and sensors that light up when active, the person, the
// robot with its tray and heading, its planned path and what it is doing, its speech bubble and the
// clock. The same code paints the live window (gui/) and off-screen pictures (render()). It only
// reads the world; painting never changes the simulation.

#include "sim/thinglayout.h"
#include "sim/viewtransform.h"

#include <QFont>
#include <QImage>
#include <QRectF>
#include <QSize>

class QPainter;

namespace ts {
struct HouseModel;
}

namespace ts::sim {

class SimWorld;

struct RenderOptions
{
    bool showPath = true; ///< the robot's planned path
    bool showClock = true;
    bool showPlaces = false;      ///< named places as small marks
    bool showSensorLabels = true; ///< every thing's name under its picture (else on hover only)
    int highlightSensor = 0;      ///< e.g. the sensor under the mouse
};

class HouseRenderer
{
public:
    explicit HouseRenderer(RenderOptions options = {}) : m_options(options) {}

    const RenderOptions& options() const { return m_options; }
    void setOptions(const RenderOptions& o) { m_options = o; }

    /// Paints the world into the painter's device through the view (viewport = the device).
    void paint(QPainter& painter, const SimWorld& world, const ViewTransform& view) const;
    /// A picture of the whole house, `width` pixels wide (height follows the house's shape).
    QImage render(const SimWorld& world, int width = 1200) const;

    /// The area worth showing: every room and wall, with room for the clock above.
    static QRectF houseBounds(const HouseModel& house);
    /// The view render() uses for an image of `size`.
    static ViewTransform fittedView(const HouseModel& house, const QSize& size);
    static QSize imageSize(const HouseModel& house, int width);

    /// Where every switchable thing is drawn in this view (what a click at a pixel hits).
    const QList<PlacedThing>& things(const SimWorld& world, const ViewTransform& view) const;
    /// The thing drawn at `pixel`, 0 if none.
    int thingAt(const SimWorld& world, const ViewTransform& view, const QPointF& pixel) const;
    /// The font of the things' names.
    static QFont nameFont(const ViewTransform& view);

private:
    void paintFloor(QPainter& p, const SimWorld& w, const ViewTransform& v) const;
    void paintFurniture(QPainter& p, const SimWorld& w, const ViewTransform& v) const;
    void paintWalls(QPainter& p, const SimWorld& w, const ViewTransform& v) const;
    void paintSensors(QPainter& p, const SimWorld& w, const ViewTransform& v) const;
    void paintRoomNames(QPainter& p, const SimWorld& w, const ViewTransform& v) const;
    void paintPlaces(QPainter& p, const SimWorld& w, const ViewTransform& v) const;

    RenderOptions m_options;
    // The layout of the last view drawn; rebuilt when the view, the names or the language change.
    struct LayoutCache
    {
        QTransform transform;
        QSizeF viewport;
        bool names = false;
        QString language;
        const SimWorld* world = nullptr;
        QList<PlacedThing> things;
    };
    mutable LayoutCache m_cache;
};

// Agents, their path, speech and the clock (agentpainter.cpp).
namespace agents {
void paintPath(QPainter& p, const SimWorld& w, const ViewTransform& v);
void paintPerson(QPainter& p, const SimWorld& w, const ViewTransform& v);
void paintRobot(QPainter& p, const SimWorld& w, const ViewTransform& v);
void paintSpeech(QPainter& p, const SimWorld& w, const ViewTransform& v);
/// The question on the robot's screen, with its numbered answers.
void paintQuestion(QPainter& p, const SimWorld& w, const ViewTransform& v);
/// The answer (1 = the first) drawn at widget pixel `pixel` on the robot's screen; 0: none there.
int answerAt(const SimWorld& w, const ViewTransform& v, const QPointF& pixel);
QColor lightColour(const QString& name);
void paintClock(QPainter& p, const SimWorld& w, const ViewTransform& v);
} // namespace agents

} // namespace ts::sim
