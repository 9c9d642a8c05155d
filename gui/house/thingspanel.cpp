#include "gui/house/thingspanel.h"

#include "gui/house/housewidget.h"
#include "gui/models/thingsmodel.h"
#include "gui/session/session.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QListView>
#include <QSettings>
#include <QVBoxLayout>
#include <algorithm>

namespace ts::gui {

namespace {
const char* kNamesKey = "house/showNames";
}

ThingsPanel::ThingsPanel(Session& session, HouseWidget& house, QWidget* parent)
    : QWidget(parent), m_session(session)
{
    setObjectName(QStringLiteral("things"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* title = new QLabel(tr("&Things in this room:"), this);
    title->setWordWrap(true);
    m_rooms = new QComboBox(this);
    m_rooms->setObjectName(QStringLiteral("thingsRoom"));
    m_rooms->setAccessibleName(tr("Room"));
    m_rooms->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_rooms->setMinimumContentsLength(10);
    title->setBuddy(m_rooms);
    m_model = new ThingsModel(session, this);
    m_list = new QListView(this);
    m_list->setObjectName(QStringLiteral("thingsList"));
    m_list->setModel(m_model);
    m_list->setAccessibleName(tr("Things in this room"));
    m_list->setToolTip(tr("Tick a thing to switch it on or open it; Space switches the one selected."));
    m_list->setWordWrap(true);
    m_list->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_list->setUniformItemSizes(false);
    m_names = new QCheckBox(tr("Show &names on the house"), this);
    m_names->setObjectName(QStringLiteral("showNames"));
    m_names->setToolTip(tr("Write every thing's name under its picture"));
    m_names->setChecked(QSettings().value(QLatin1String(kNamesKey), false).toBool());
    house.setShowNames(m_names->isChecked());
    layout->addWidget(title);
    layout->addWidget(m_rooms);
    layout->addWidget(m_list, 1);
    layout->addWidget(m_names);
    // No fixed minimum: the layout's own keeps the switch's words whole.
    setMaximumWidth(std::max(240, m_names->sizeHint().width()));

    const sim::SimWorld& world = session.world();
    fillRooms(session.house().roomAt(world.person().position()));
    connect(m_rooms, &QComboBox::currentIndexChanged, this,
            [this] { m_model->setRoom(m_rooms->currentData().toInt()); });
    connect(m_names, &QCheckBox::toggled, this, [&house](bool on) {
        house.setShowNames(on);
        QSettings().setValue(QLatin1String(kNamesKey), on);
    });
    connect(m_model, &ThingsModel::message, this, &ThingsPanel::message);
}

void ThingsPanel::fillRooms(int select)
{
    // Rooms with something to switch, by name; the whole house (outdoors too) first.
    const HouseModel& house = m_session.house();
    QList<int> rooms;
    for (const sim::Device& d : m_session.world().appliances().devices())
        if (const HouseSensor* s = house.sensor(d.sensorId); s && s->roomId && !rooms.contains(s->roomId))
            rooms.append(s->roomId);
    std::sort(rooms.begin(), rooms.end(), [&house](int a, int b) {
        return house.roomLabel(a).localeAwareCompare(house.roomLabel(b)) < 0;
    });
    m_rooms->addItem(tr("The whole house"), 0);
    for (int id : rooms)
        m_rooms->addItem(house.roomLabel(id), id);
    const int i = m_rooms->findData(select);
    m_rooms->setCurrentIndex(std::max(0, i));
    m_model->setRoom(m_rooms->currentData().toInt());
}

} // namespace ts::gui
