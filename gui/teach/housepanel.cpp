#include "gui/teach/housepanel.h"

#include "core/behaviour/condition.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/whenfields.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QRadioButton>
#include <QSpinBox>

namespace ts::gui {

using namespace whenfields;

HousePanel::HousePanel(Session& session, QWidget* parent) : WhenPanel(parent), m_session(session)
{
    auto* form = new QFormLayout(this);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a long label goes above its field, not beside
    m_room = new QComboBox(this);
    m_room->setObjectName(QStringLiteral("roomCombo"));
    m_sensor = new QComboBox(this);
    m_sensor->setObjectName(QStringLiteral("sensorCombo"));
    m_sensor->setToolTip(tr("The thing in the room: a door, a light, the TV, a seat …"));
    m_state = new QComboBox(this);
    m_state->setObjectName(QStringLiteral("stateCombo"));
    form->addRow(tr("In the r&oom:"), m_room);
    form->addRow(tr("The t&hing:"), m_sensor);
    form->addRow(tr("&Is:"), m_state);

    m_while = new QRadioButton(tr("while it is so"), this);
    m_while->setObjectName(QStringLiteral("timingWhile"));
    m_happens = new QRadioButton(tr("the moment it happens (once each time)"), this);
    m_happens->setObjectName(QStringLiteral("timingHappens"));
    m_for = new QRadioButton(tr("for more than"), this);
    m_for->setObjectName(QStringLiteral("timingFor"));
    m_within = new QRadioButton(tr("at some time within the last"), this);
    m_within->setObjectName(QStringLiteral("timingWithin"));
    m_within->setToolTip(tr("For things that happen only for a moment, like the doorbell"));
    m_while->setChecked(true);
    m_forAmount = amountSpin(this, QStringLiteral("forAmount"), 30);
    m_forUnit = unitCombo(this, QStringLiteral("forUnit"));
    m_everyMinutes = amountSpin(this, QStringLiteral("everyMinutes"), 0);
    style::minutesSuffix(m_everyMinutes);
    m_everyMinutes->setSpecialValueText(tr("never"));
    m_everyMinutes->setToolTip(tr("If it is still so, I do it again after this long. “never”: only once."));
    m_withinAmount = amountSpin(this, QStringLiteral("withinAmount"), 30);
    m_withinUnit = unitCombo(this, QStringLiteral("withinUnit"), kSecond);

    auto* timing = new QGridLayout;
    timing->addWidget(m_while, 0, 0, 1, 3);
    timing->addWidget(m_happens, 1, 0, 1, 3);
    timing->addWidget(m_for, 2, 0);
    timing->addWidget(m_forAmount, 2, 1);
    timing->addWidget(m_forUnit, 2, 2);
    auto* everyLabel = new QLabel(tr("    and &again every"), this);
    everyLabel->setBuddy(m_everyMinutes);
    timing->addWidget(everyLabel, 3, 0);
    timing->addWidget(m_everyMinutes, 3, 1, 1, 2);
    // "within the last" on a line of its own, its amount under it: long in French and Spanish.
    timing->addWidget(m_within, 4, 0, 1, 3);
    timing->addWidget(m_withinAmount, 5, 1);
    timing->addWidget(m_withinUnit, 5, 2);
    timing->setColumnStretch(3, 1);
    form->addRow(timing); // the whole width: beside a label it would not fit in French
    for (QComboBox* c : {m_room, m_sensor, m_state})
        narrow(c);

    connect(m_room, &QComboBox::currentIndexChanged, this, &HousePanel::fillSensors);
    connect(m_sensor, &QComboBox::currentIndexChanged, this, &HousePanel::fillStates);
    for (QRadioButton* b : {m_while, m_happens, m_for, m_within})
        connect(b, &QRadioButton::toggled, this, &HousePanel::updateTiming);
    for (QSpinBox* s : {m_forAmount, m_withinAmount})
        connect(s, &QSpinBox::valueChanged, this,
                [this, s] { (s == m_forAmount ? m_for : m_within)->setChecked(true); });
}

void HousePanel::updateTiming()
{
    m_everyMinutes->setEnabled(m_for->isChecked());
}

void HousePanel::refill()
{
    const int current = m_room->currentData().toInt();
    QSignalBlocker block(m_room);
    m_room->clear();
    const HouseIndex& house = m_session.houseIndex();
    const HouseModel& names = m_session.house(); // the labels a carer reads
    QSet<int> withSensors;
    for (const SensorState& s : m_session.sensors().all())
        if (s.kind == SensorKind::Physical)
            withSensors.insert(s.locationId);
    // The whole house (every thing, outdoors too) first, then the rooms by the names a carer knows.
    QList<Location> rooms;
    for (const Location& r : house.rooms())
        if (withSensors.contains(r.id))
            rooms << r;
    std::sort(rooms.begin(), rooms.end(), [&names](const Location& a, const Location& b) {
        return names.placeLabel(a.id).localeAwareCompare(names.placeLabel(b.id)) < 0;
    });
    m_room->addItem(tr("The whole house"), 0);
    for (const Location& r : rooms)
        m_room->addItem(names.placeLabel(r.id), r.id);
    const int i = m_room->findData(current);
    m_room->setCurrentIndex(i >= 0 ? i : std::min(1, m_room->count() - 1)); // the first room
    fillSensors();
    updateTiming();
}

void HousePanel::fillSensors()
{
    const int room = m_room->currentData().toInt();
    QSignalBlocker block(m_sensor);
    m_sensor->clear();
    const HouseModel& names = m_session.house(); // the labels a carer reads
    QList<SensorState> sensors;
    for (const SensorState& s : m_session.sensors().all())
        if (s.kind == SensorKind::Physical && (room == 0 || s.locationId == room))
            sensors << s;
    std::sort(sensors.begin(), sensors.end(), [&names](const SensorState& a, const SensorState& b) {
        return names.sensorLabel(a.id).localeAwareCompare(names.sensorLabel(b.id)) < 0;
    });
    for (const SensorState& s : sensors)
        m_sensor->addItem(names.sensorLabel(s.id), s.id);
    fillStates();
}

void HousePanel::fillStates()
{
    m_state->clear();
    const SensorState* s = m_session.sensors().find(m_sensor->currentData().toInt());
    if (!s)
        return;
    // The house's value words in the window's language ("On" is "an" in German).
    m_state->addItem(s->wordFor(1.0), 1.0);
    m_state->addItem(s->wordFor(0.0), 0.0);
    // Each thing starts with its own natural timing: the doorbell's "the moment it happens" is not
    // carried over to the TV chosen next (issue 12, item 4: a state that then never fires).
    if (s->momentary)
        m_happens->setChecked(true);
    else if (m_happens->isChecked())
        m_while->setChecked(true);
}

Result<DraftCondition> HousePanel::condition() const
{
    const int sensor = m_sensor->currentData().toInt();
    if (sensor == 0)
        return fail(tr("Please choose the thing in the room."));
    const QJsonObject json = conditionjson::sensor(sensor, m_state->currentData().toDouble());
    if (m_happens->isChecked())
        return DraftCondition::sensor(json, DraftCondition::Timing::Happens);
    if (m_for->isChecked()) {
        auto d = duration(m_forAmount, m_forUnit);
        if (!d)
            return fail(d.error());
        return DraftCondition::sensor(json, DraftCondition::Timing::For, *d,
                                      Millis(m_everyMinutes->value()) * kMinute);
    }
    if (m_within->isChecked()) {
        auto d = duration(m_withinAmount, m_withinUnit);
        if (!d)
            return fail(d.error());
        return DraftCondition::sensor(conditionjson::within(*d, json));
    }
    return DraftCondition::sensor(json);
}

bool HousePanel::load(const DraftCondition& c)
{
    if (c.type != DraftCondition::Type::Sensor)
        return false;
    QJsonObject sensor = c.json;
    Millis within = 0;
    if (conditionjson::isWithin(c.json)) {
        sensor = conditionjson::inner(c.json);
        if (auto w = parseDuration(c.json.value(QStringLiteral("within")), QStringLiteral("within")))
            within = *w;
    }
    if (!conditionjson::isSensor(sensor))
        return false;
    const SensorState* s = m_session.sensors().find(sensor.value(QStringLiteral("sensor")).toInt());
    if (!s)
        return true;               // a thing the house no longer has: the panel is shown as it was
    choose(m_room, s->locationId); // fills the things
    choose(m_sensor, s->id);       // fills the states
    choose(m_state, sensor.value(QStringLiteral("value")).toDouble());
    if (within > 0) {
        showDuration(m_withinAmount, m_withinUnit, within);
        m_within->setChecked(true);
    } else if (c.timing == DraftCondition::Timing::For) {
        showDuration(m_forAmount, m_forUnit, c.duration);
        m_everyMinutes->setValue(int(c.every / kMinute));
        m_for->setChecked(true);
    } else {
        (c.timing == DraftCondition::Timing::Happens ? m_happens : m_while)->setChecked(true);
    }
    return true;
}

} // namespace ts::gui
