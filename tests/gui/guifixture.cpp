#include "guifixture.h"

#include <gtest/gtest.h>

namespace ts::test {

GuiFixture::GuiFixture(Millis start) : house(start)
{
    m_session = std::make_unique<gui::Session>(*house.db, *house.store, house.clock, house.house);
    Status s = m_session->open();
    EXPECT_TRUE(s.ok()) << s.error().toStdString();
    QObject::connect(m_session.get(), &gui::Session::said, [this](const QString& words) {
        said.append({house.clock.now(), words});
    });
    m_window = std::make_unique<gui::MainWindow>(*m_session);
    m_window->show();
}

GuiFixture::~GuiFixture()
{
    m_window.reset();
    m_session.reset();
}

Millis GuiFixture::saidAt(const QString& words, Millis from) const
{
    for (const Said& s : said)
        if (s.at >= from && s.words == words)
            return s.at;
    return 0;
}

int GuiFixture::timesSaid(const QString& words) const
{
    return int(std::count_if(said.begin(), said.end(), [&](const Said& s) { return s.words == words; }));
}

bool GuiFixture::robotAt(int place) const
{
    const auto v = house.store->value(sensorid::kRobotPlace);
    return v && int(*v) == place;
}

void GuiFixture::apply(ScriptEvent::Action action, int placeOrSensor, double value)
{
    ScriptEvent e;
    e.action = action;
    e.at = house.clock.now();
    if (action == ScriptEvent::Action::Set || action == ScriptEvent::Action::Press)
        e.sensorId = placeOrSensor;
    else
        e.placeId = placeOrSensor;
    e.value = value;
    Status s = m_session->world().apply(e);
    EXPECT_TRUE(s.ok()) << s.error().toStdString();
}

int placeId(const HouseModel& house, const QString& name)
{
    for (const HousePlace& p : house.places)
        if (p.name == name)
            return p.id;
    for (const HouseRoom& r : house.rooms)
        if (r.name == name)
            return r.id;
    ADD_FAILURE() << "no place " << name.toStdString();
    return 0;
}

int sensorId(const HouseModel& house, const QString& name)
{
    for (const HouseSensor& s : house.sensors)
        if (s.name == name)
            return s.id;
    ADD_FAILURE() << "no sensor " << name.toStdString();
    return 0;
}

} // namespace ts::test
