// WhenPage, continued: a condition of the draft shown in the details and changed where it is
// (issue 12, item 4: "Change it" shows the behaviour's own condition; the time of a diary reminder is
// changed without teaching it again). The page's layout is in whenpage.cpp, reading the details into a
// condition in whenconditions.cpp.
#include "behaviour/condition.h"
#include "behaviour/conditionjson.h"
#include "behaviour/houseindex.h"
#include "models/draftlistmodels.h"
#include "session/session.h"
#include "style/style.h"
#include "teach/teachwizard.h"
#include "teach/whenpage.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QJsonArray>
#include <QLineEdit>
#include <QListView>
#include <QRadioButton>
#include <QSpinBox>
#include <QStackedWidget>

namespace ts::gui {

namespace {

// Shows duration `d` in an amount and its unit (the largest unit it is a whole number of).
void showDuration(QSpinBox* amount, QComboBox* unit, Millis d)
{
    for (int i = unit->count() - 1; i >= 0; --i) {
        const Millis u = unit->itemData(i).toLongLong();
        if (u > 0 && d % u == 0 && d / u <= amount->maximum()) {
            unit->setCurrentIndex(i);
            amount->setValue(int(d / u));
            return;
        }
    }
    unit->setCurrentIndex(0);
    amount->setValue(int(std::min<Millis>(d / kSecond, amount->maximum())));
}

int comboIndex(QComboBox* c, const QVariant& data)
{
    const int i = c->findData(data);
    return i >= 0 ? i : c->currentIndex();
}

} // namespace

Result<DraftCondition> WhenPage::describedCondition() const
{
    return category() == House   ? houseCondition()
           : category() == Place ? placeCondition()
           : category() == Doing ? doingCondition()
                                 : diaryCondition();
}

bool WhenPage::changeIt()
{
    const int row = m_conditionList->currentIndex().isValid() ? m_conditionList->currentIndex().row() : -1;
    const Draft& d = m_wizard.draft().draft();
    if (row < 0 || row >= d.conditions.size()) {
        style::showProblem(m_problem, tr("First choose the condition to change in the list below."));
        return false;
    }
    if (category() == Asked) {
        m_wizard.draft().setOnlyWhenAsked(true);
        style::showProblem(m_problem, {});
        return true;
    }
    Result<DraftCondition> c = describedCondition();
    if (!c) {
        style::showProblem(m_problem, c.error());
        return false;
    }
    if (c->type == DraftCondition::Type::Diary && d.conditions.size() > 1) {
        style::showProblem(m_problem,
                           tr("A reminder at a time of day cannot be combined with other conditions yet. "
                              "Remove the others first, or teach it separately."));
        return false;
    }
    DraftCondition condition = *c;
    condition.orWithPrevious = d.conditions.at(row).orWithPrevious;
    m_wizard.draft().replaceCondition(row, condition);
    m_conditionList->setCurrentIndex(m_conditions->index(row));
    style::showProblem(m_problem, {});
    return true;
}

void WhenPage::loadCondition(int row)
{
    const Draft& d = m_wizard.draft().draft();
    if (row < 0 || row >= d.conditions.size())
        return;
    const DraftCondition c = d.conditions.at(row);
    auto choose = [this](Category cat) {
        m_categories->button(cat)->setChecked(true);
        m_panels->setCurrentIndex(cat);
    };
    style::showProblem(m_problem, {});
    if (c.type == DraftCondition::Type::Diary) {
        choose(Diary);
        m_diaryMode->setCurrentIndex(DiaryAt);
        m_time->setText(housetime::formatTimeOfDay(c.time).left(5));
        for (int day = 1; day <= 7; ++day)
            m_dayBoxes[day - 1]->setChecked(c.weekdays.contains(day));
        m_repeatMinutes->setValue(int(c.repeatAfter / kMinute));
        return;
    }
    QJsonObject sensor = c.json;
    Millis within = 0;
    if (conditionjson::isWithin(c.json)) {
        sensor = conditionjson::inner(c.json);
        if (auto w = parseDuration(c.json.value(QStringLiteral("within")), QStringLiteral("within")))
            within = *w;
    }
    if (conditionjson::isSensor(sensor)) {
        choose(House);
        const SensorState* s =
            m_wizard.session().sensors().find(sensor.value(QStringLiteral("sensor")).toInt());
        if (!s)
            return;
        m_room->setCurrentIndex(comboIndex(m_room, s->locationId)); // fills the things
        m_sensor->setCurrentIndex(comboIndex(m_sensor, s->id));     // fills the states
        m_state->setCurrentIndex(comboIndex(m_state, sensor.value(QStringLiteral("value")).toDouble()));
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
        return;
    }
    if (const auto where = conditionjson::where(c.json)) {
        choose(Place);
        m_who->setCurrentIndex(where->who == conditionjson::Where::Who::RobotPlace ? 1
                                                                                   : 0); // fills the places
        m_where->setCurrentIndex(comboIndex(m_where, where->location));
        if (c.timing == DraftCondition::Timing::For)
            showDuration(m_placeForAmount, m_placeForUnit, c.duration);
        m_placeFor->setChecked(c.timing == DraftCondition::Timing::For);
        return;
    }
    if (conditionjson::isActivity(c.json)) {
        choose(Doing);
        m_activity->setCurrentIndex(comboIndex(m_activity, c.json.value(QStringLiteral("activity")).toInt()));
        return;
    }
    if (conditionjson::isWeekdays(c.json)) {
        choose(Diary);
        m_diaryMode->setCurrentIndex(DiaryDays);
        auto parsed = weekdaysFromJson(c.json.value(QStringLiteral("days")), QStringLiteral("days"));
        const QSet<int> days = parsed ? *parsed : QSet<int>{};
        for (int day = 1; day <= 7; ++day)
            m_dayBoxes[day - 1]->setChecked(days.contains(day));
        return;
    }
    if (conditionjson::isTime(c.json)) {
        choose(Diary);
        static const char* const periods[] = {"morning", "afternoon", "evening", "night"};
        const QString period = c.json.value(QStringLiteral("period")).toString();
        for (int i = 0; i < 4; ++i)
            if (period == QLatin1String(periods[i]))
                m_diaryMode->setCurrentIndex(DiaryMorning + i);
        if (c.json.contains(QStringLiteral("after")) || c.json.contains(QStringLiteral("before"))) {
            const bool after = c.json.contains(QStringLiteral("after"));
            m_diaryMode->setCurrentIndex(after ? DiaryAfter : DiaryBefore);
            m_time->setText(
                c.json.value(after ? QStringLiteral("after") : QStringLiteral("before")).toString());
        } else if (c.json.contains(QStringLiteral("from"))) {
            m_diaryMode->setCurrentIndex(DiaryBetween);
            m_time->setText(c.json.value(QStringLiteral("from")).toString());
            m_time2->setText(c.json.value(QStringLiteral("to")).toString());
        }
    }
}

} // namespace ts::gui
