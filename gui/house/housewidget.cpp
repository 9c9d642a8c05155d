#include "gui/house/housewidget.h"

#include "core/store/sensorstore.h"
#include "gui/session/session.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

namespace ts::gui {

HouseWidget::HouseWidget(Session& session, QWidget* parent) : QWidget(parent), m_session(session)
{
    setObjectName(QStringLiteral("house"));
    setMinimumSize(360, 300);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAccessibleName(tr("The house"));
    setToolTip(
        tr("Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a "
           "seat to sit down. Drag yourself to move. The mouse wheel zooms."));
    sim::RenderOptions o;
    o.showClock = false; // the window has its own big clock
    o.showSensorLabels = false;
    m_renderer.setOptions(o);
    connect(&session, &Session::advanced, this, qOverload<>(&QWidget::update));
    refit();
}

void HouseWidget::refit()
{
    m_view.fit(sim::HouseRenderer::houseBounds(m_session.house()), QSizeF(size()));
}

void HouseWidget::setShowNames(bool on)
{
    sim::RenderOptions o = m_renderer.options();
    o.showSensorLabels = on;
    m_renderer.setOptions(o);
    update();
}

int HouseWidget::thingAt(const QPointF& pixel) const
{
    return m_renderer.thingAt(m_session.world(), m_view, pixel);
}

QRectF HouseWidget::thingTile(int sensorId) const
{
    for (const sim::PlacedThing& t : m_renderer.things(m_session.world(), m_view))
        if (t.sensorId == sensorId)
            return t.tile;
    return {};
}

void HouseWidget::setHighlight(int sensorId)
{
    if (m_renderer.options().highlightSensor == sensorId)
        return;
    sim::RenderOptions o = m_renderer.options();
    o.highlightSensor = sensorId;
    m_renderer.setOptions(o);
    update();
}

void HouseWidget::pickPlace(bool forRobot)
{
    m_picking = true;
    m_pickForRobot = forRobot;
    sim::RenderOptions o = m_renderer.options();
    o.showPlaces = true;
    m_renderer.setOptions(o);
    setCursor(Qt::CrossCursor);
    emit message(tr("Click the place on the house."));
    update();
}

void HouseWidget::cancelPick()
{
    m_picking = false;
    sim::RenderOptions o = m_renderer.options();
    o.showPlaces = false;
    m_renderer.setOptions(o);
    unsetCursor();
    update();
}

void HouseWidget::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(0xfa, 0xfa, 0xf7));
    m_renderer.paint(p, m_session.world(), m_view);
    if (m_picking) {
        p.setPen(QPen(QColor(0xff, 0xbf, 0x00), 6));
        p.drawRect(rect().adjusted(3, 3, -3, -3));
    }
}

void HouseWidget::resizeEvent(QResizeEvent*)
{
    const double zoom = m_view.zoom();
    refit();
    if (zoom != 1.0)
        m_view.zoomBy(zoom, QPointF(width() / 2.0, height() / 2.0));
}

void HouseWidget::clickAt(const QPointF& pixel)
{
    const QPointF at = m_view.toWorld(pixel);
    sim::SimWorld& world = m_session.world();
    if (m_picking) {
        const int place = world.placeNear(at, m_pickForRobot);
        cancelPick();
        emit placePicked(place);
        return;
    }
    // An answer on the robot's screen is a button: pressing it answers the robot.
    if (const int answer = sim::agents::answerAt(world, m_view, pixel); answer > 0) {
        if (Status s = world.simRobot().answer(answer); !s)
            emit message(s.error());
        update();
        return;
    }
    // The picture of a thing switches it, wherever the picture had to be drawn (never a walk onto it).
    if (const int thing = thingAt(pixel)) {
        if (Status s = world.toggle(thing); !s)
            emit message(s.error());
        update();
        return;
    }
    const sim::Hit hit = world.hitTest(at);
    if (hit.kind == sim::Hit::Kind::Device || hit.kind == sim::Hit::Kind::Seat ||
        hit.kind == sim::Hit::Kind::Object || hit.kind == sim::Hit::Kind::Surface) {
        if (Status s = world.click(at); !s)
            emit message(s.error());
    } else if (Status s = world.walkPersonTo(at); !s) {
        emit message(s.error());
    }
    update();
}

void HouseWidget::mousePressEvent(QMouseEvent* event)
{
    m_pressAt = m_lastMouse = event->position();
    m_moved = false;
    m_drag = Drag::None;
    if (event->button() == Qt::LeftButton && !m_picking) {
        const sim::Hit hit = m_session.world().hitTest(m_view.toWorld(event->position()), 0.35);
        if (hit.kind == sim::Hit::Kind::Person)
            m_drag = Drag::Person;
    }
    if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton)
        m_drag = Drag::Pan;
}

void HouseWidget::mouseMoveEvent(QMouseEvent* event)
{
    if (!m_picking)
        setHighlight(thingAt(event->position()));
    const QPointF delta = event->position() - m_lastMouse;
    m_lastMouse = event->position();
    if ((event->position() - m_pressAt).manhattanLength() > 6)
        m_moved = true;
    if (m_drag == Drag::Pan) {
        m_view.panBy(delta);
        update();
    } else if (m_drag == Drag::Person && m_moved) {
        m_session.world().person().dragTo(m_view.toWorld(event->position()));
        update();
    }
}

void HouseWidget::mouseReleaseEvent(QMouseEvent* event)
{
    const Drag drag = m_drag;
    m_drag = Drag::None;
    if (event->button() != Qt::LeftButton || (m_moved && drag != Drag::None))
        return;
    if (!m_moved)
        clickAt(event->position());
}

void HouseWidget::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return;
    m_view.zoomBy(std::pow(1.15, steps), event->position());
    update();
}

void HouseWidget::keyPressEvent(QKeyEvent* event)
{
    const QPointF centre(width() / 2.0, height() / 2.0);
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        m_view.zoomBy(1.25, centre);
        break;
    case Qt::Key_Minus:
        m_view.zoomBy(0.8, centre);
        break;
    case Qt::Key_0:
        refit();
        break;
    case Qt::Key_Left:
        m_view.panBy({40, 0});
        break;
    case Qt::Key_Right:
        m_view.panBy({-40, 0});
        break;
    case Qt::Key_Up:
        m_view.panBy({0, 40});
        break;
    case Qt::Key_Down:
        m_view.panBy({0, -40});
        break;
    case Qt::Key_Escape:
        if (m_picking) {
            cancelPick();
            break;
        }
        QWidget::keyPressEvent(event);
        return;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    update();
}

bool HouseWidget::event(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        if (const int thing = thingAt(help->pos())) {
            const SensorState* s = m_session.sensors().find(thing);
            QToolTip::showText(
                help->globalPos(),
                tr("%1: %2").arg(m_session.house().sensorLabel(thing), s ? s->valueWord() : QString()), this);
            return true;
        }
        const sim::Hit hit = m_session.world().hitTest(m_view.toWorld(help->pos()));
        if (hit.kind != sim::Hit::Kind::Nothing)
            QToolTip::showText(help->globalPos(), hit.label, this);
        else
            QToolTip::showText(help->globalPos(), toolTip(), this);
        return true;
    }
    if (event->type() == QEvent::Leave)
        setHighlight(0);
    return QWidget::event(event);
}

} // namespace ts::gui
