// WhenPage, continued: reading the person's choices into a condition (what "Learn it" adds). The page's
// layout and its lists are in whenpage.cpp.
#include "behaviour/condition.h"
#include "behaviour/conditionjson.h"
#include "behaviour/houseindex.h"
#include "session/session.h"
#include "teach/teachwizard.h"
#include "teach/whenpage.h"
#include "util/plaintext.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QJsonArray>
#include <QLineEdit>
#include <QRadioButton>
#include <QSpinBox>

namespace ts::gui {

Result<Millis> WhenPage::duration(QSpinBox* amount, QComboBox* unit) const
{
    const Millis d = Millis(amount->value()) * unit->currentData().toLongLong();
    if (d <= 0)
        return fail(tr("How long? Please give a time longer than nothing."));
    return d;
}

Result<DraftCondition> WhenPage::houseCondition() const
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
        return DraftCondition::sensor(json, DraftCondition::Timing::For, *d, Millis(m_everyMinutes->value()) * kMinute);
    }
    if (m_within->isChecked()) {
        auto d = duration(m_withinAmount, m_withinUnit);
        if (!d)
            return fail(d.error());
        return DraftCondition::sensor(conditionjson::within(*d, json));
    }
    return DraftCondition::sensor(json);
}

Result<DraftCondition> WhenPage::placeCondition() const
{
    const int where = m_where->currentData().toInt();
    const Location* l = m_wizard.session().houseIndex().location(where);
    if (!l)
        return fail(tr("Please choose the place."));
    const QJsonObject json = m_who->currentData().toInt() == 1  ? conditionjson::robotAt(where)
                             : l->kind == QLatin1String("room") ? conditionjson::personIn(where)
                                                                : conditionjson::personAt(where);
    if (m_placeFor->isChecked()) {
        auto d = duration(m_placeForAmount, m_placeForUnit);
        if (!d)
            return fail(d.error());
        return DraftCondition::sensor(json, DraftCondition::Timing::For, *d);
    }
    return DraftCondition::sensor(json);
}

Result<DraftCondition> WhenPage::doingCondition() const
{
    const int activity = m_activity->currentData().toInt();
    if (activity == 0)
        return fail(tr("You have not shown me anything you do yet, so I cannot wait for it."));
    return DraftCondition::sensor(conditionjson::activity(activity));
}

Result<DraftCondition> WhenPage::diaryCondition() const
{
    const int mode = m_diaryMode->currentIndex();
    auto timeOf = [this](QLineEdit* edit) -> Result<Millis> {
        const QString text = edit->text().trimmed();
        if (text.isEmpty())
            return fail(tr("Please type the time, for example 17:00 or 5pm."));
        auto t = housetime::parseTimeOfDay(text);
        if (!t)
            return fail(tr("There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.")
                            .arg(plaintext::shown(text, 20)));
        return *t;
    };
    QSet<int> days;
    for (int d = 1; d <= 7; ++d)
        if (m_dayBoxes[d - 1]->isChecked())
            days.insert(d);
    switch (mode) {
    case DiaryAt: {
        auto t = timeOf(m_time);
        if (!t)
            return fail(t.error());
        return DraftCondition::diary(*t, days, Millis(m_repeatMinutes->value()) * kMinute);
    }
    case DiaryAfter:
    case DiaryBefore: {
        auto t = timeOf(m_time);
        if (!t)
            return fail(t.error());
        return DraftCondition::sensor(mode == DiaryAfter ? conditionjson::timeAfter(*t)
                                                         : conditionjson::timeBefore(*t));
    }
    case DiaryBetween: {
        auto a = timeOf(m_time);
        if (!a)
            return fail(a.error());
        auto b = timeOf(m_time2);
        if (!b)
            return fail(b.error());
        if (*a == *b)
            return fail(tr("The two times are the same. Please give a time to start and a later time to end."));
        return DraftCondition::sensor(conditionjson::timeBetween(*a, *b));
    }
    case DiaryDays: {
        if (days.isEmpty())
            return fail(tr("Please tick the days."));
        return DraftCondition::sensor(conditionjson::weekdays(days));
    }
    default: {
        static const char* const periods[] = {"morning", "afternoon", "evening", "night"};
        return DraftCondition::sensor(conditionjson::timePeriod(QLatin1String(periods[mode - DiaryMorning])));
    }
    }
}

} // namespace ts::gui
