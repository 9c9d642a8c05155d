#include "showfixture.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

namespace ts::test {

ShowFixture::ShowFixture(Millis start) : house(start)
{
    m_session = std::make_unique<gui::Session>(*house.db, *house.store, house.clock, house.house);
    const Status s = m_session->open();
    EXPECT_TRUE(s.ok()) << s.error().toStdString();
    m_showMe = std::make_unique<gui::ShowMe>(*m_session);
    QObject::connect(m_session.get(), &gui::Session::said, m_session.get(), [this](const QString& words) {
        said.append({house.clock.now(), words});
    });
}

ShowFixture::~ShowFixture() = default;

int ShowFixture::place(const QString& name) const
{
    for (const HousePlace& p : house.house.places)
        if (p.name == name)
            return p.id;
    ADD_FAILURE() << "no place " << name.toStdString();
    return 0;
}

int ShowFixture::sensor(const QString& name) const
{
    const int id = house.store->idByName(name);
    EXPECT_NE(id, 0) << "no sensor " << name.toStdString();
    return id;
}

void ShowFixture::apply(ScriptEvent::Action action, int placeOrSensor, double value)
{
    ScriptEvent e;
    e.action = action;
    e.at = now();
    e.placeId = placeOrSensor;
    e.sensorId = placeOrSensor;
    e.value = value;
    e.source = QStringLiteral("test");
    const Status s = m_session->world().apply(e);
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
}

void ShowFixture::walkTo(const QString& placeName)
{
    const int id = place(placeName);
    apply(ScriptEvent::Action::Walk, id);
    EXPECT_TRUE(m_session->runUntil([&] { return house.store->value(sensorid::kPersonPlace) == double(id); },
                                    2 * kMinute))
        << "the person did not reach " << placeName.toStdString();
}

void ShowFixture::sit(const QString& placeName)
{
    const int id = place(placeName);
    apply(ScriptEvent::Action::Sit, id);
    EXPECT_TRUE(m_session->runUntil([&] { return house.store->value(sensorid::kPersonPlace) == double(id); },
                                    2 * kMinute))
        << "the person did not sit on " << placeName.toStdString();
    run(5 * kSecond);
}

void ShowFixture::stand()
{
    apply(ScriptEvent::Action::Stand, 0);
    run(3 * kSecond);
}

void ShowFixture::set(const QString& sensorName, bool on)
{
    apply(ScriptEvent::Action::Set, sensor(sensorName), on ? 1 : 0);
    run(kSecond);
}

bool ShowFixture::activityOn(const QString& activityName) const
{
    const auto a = m_showMe->activities().findByName(activityName);
    return a && house.store->value(a->sensorId).value_or(0) != 0;
}

bool ShowFixture::robotAt(const QString& placeName) const
{
    return house.store->value(sensorid::kRobotPlace) == double(place(placeName));
}

int ShowFixture::teach(const QByteArray& json)
{
    const QJsonObject o = QJsonDocument::fromJson(json).object();
    auto spec = TemplateSpec::fromJson(o, m_session->houseIndex());
    EXPECT_TRUE(spec.ok()) << spec.error().toStdString();
    if (!spec)
        return 0;
    auto id = m_session->behaviours().create(*spec);
    EXPECT_TRUE(id.ok()) << id.error().toStdString();
    return id ? *id : 0;
}

Millis ShowFixture::saidAt(const QString& words, Millis from) const
{
    for (const auto& [at, text] : said)
        if (at >= from && text.contains(words, Qt::CaseInsensitive))
            return at;
    return 0;
}

} // namespace ts::test
