#include "mainwindow.h"

#include "models/sensortablemodel.h"

#include <QHeaderView>
#include <QLabel>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

namespace ts::gui {

MainWindow::MainWindow(SensorStore& store, Clock& clock, const HouseModel& house, QWidget* parent)
    : QMainWindow(parent), m_store(store), m_clock(clock), m_house(house)
{
    setWindowTitle(tr("Teach Me - Show Me: %1").arg(house.name));
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    m_clockLabel = new QLabel(central);
    QFont big = m_clockLabel->font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    m_clockLabel->setFont(big);
    layout->addWidget(m_clockLabel);

    auto* sensors = new QTableView(central);
    sensors->setModel(new SensorTableModel(m_store, m_house, sensors));
    sensors->horizontalHeader()->setStretchLastSection(true);
    sensors->setSelectionBehavior(QAbstractItemView::SelectRows);
    sensors->setAccessibleName(tr("Sensors in the house"));
    sensors->resizeColumnsToContents();
    layout->addWidget(sensors);
    setCentralWidget(central);
    resize(1000, 700);

    m_timer = new QTimer(this);
    connect(m_timer, &QTimer::timeout, this, &MainWindow::updateClock);
    m_timer->start(250);
    updateClock();
}

void MainWindow::updateClock()
{
    const QDateTime now = m_clock.dateTime();
    m_clockLabel->setText(tr("%1, %2").arg(QLocale().dayName(now.date().dayOfWeek()),
                                          now.toString(QStringLiteral("d MMMM yyyy, HH:mm:ss"))));
}

} // namespace ts::gui
