#pragma once
// MainWindow: the program's one window. It shows the house, the clock and its controls, and the
// panels (sensors now; taught behaviours, history, Teach Me and Show Me join as they land).

#include "clock/clock.h"
#include "house/housemodel.h"
#include "store/sensorstore.h"

#include <QMainWindow>

class QLabel;
class QTimer;

namespace ts::gui {

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    MainWindow(SensorStore& store, Clock& clock, const HouseModel& house, QWidget* parent = nullptr);

private:
    void updateClock();

    SensorStore& m_store;
    Clock& m_clock;
    const HouseModel& m_house;
    QLabel* m_clockLabel = nullptr;
    QTimer* m_timer = nullptr;
};

} // namespace ts::gui
