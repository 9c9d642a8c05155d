#pragma once
// HouseWidget: the live house in the main window. It draws the simulation with sim's HouseRenderer
// (the same code as the off-screen pictures) and turns the mouse into the person's actions: a click
// on the picture of an appliance, light, tap or door (a tile of at least 44 px) switches it; a click
// on a seat or the bed sits or lies the person there; a click on the floor sends the person walking
// there; dragging the person moves them. A thing's name shows on hover, or under every picture in
// the names mode.
// The wheel (or Ctrl+Plus/Minus on the widget) zooms, dragging the floor with the right button pans.
// In "pick a place" mode (for Teach Me) a click names the nearest place instead.

#include "sim/houserenderer.h"
#include "sim/viewtransform.h"

#include <QWidget>

namespace ts::gui {

class Session;

class HouseWidget : public QWidget
{
    Q_OBJECT
public:
    explicit HouseWidget(Session& session, QWidget* parent = nullptr);

    /// The next click names a place (the robot's places when `forRobot`) instead of acting.
    void pickPlace(bool forRobot);
    bool isPicking() const { return m_picking; }
    void cancelPick();

    /// What a click at widget pixel `pixel` does (tests use it as a user's click).
    void clickAt(const QPointF& pixel);
    const sim::ViewTransform& view() const { return m_view; }
    QPointF toPixel(const QPointF& houseMetres) const { return m_view.toPixel(houseMetres); }

    /// Every thing's name under its picture (else on hover only).
    void setShowNames(bool on);
    bool showNames() const { return m_renderer.options().showSensorLabels; }
    /// The thing whose picture is at widget pixel `pixel`, 0 if none; and where a thing is drawn.
    int thingAt(const QPointF& pixel) const;
    QRectF thingTile(int sensorId) const;

    QSize sizeHint() const override { return {640, 520}; }

signals:
    void placePicked(int placeId);
    /// Something the person should know about a click ("There is nothing to switch there").
    void message(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;

private:
    void refit();
    void setHighlight(int sensorId);

    Session& m_session;
    sim::HouseRenderer m_renderer;
    sim::ViewTransform m_view;
    bool m_picking = false;
    bool m_pickForRobot = true;
    QPointF m_pressAt;
    QPointF m_lastMouse;
    enum class Drag { None, Person, Pan } m_drag = Drag::None;
    bool m_moved = false;
};

} // namespace ts::gui
