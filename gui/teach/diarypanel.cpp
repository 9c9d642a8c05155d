#include "gui/teach/diarypanel.h"

#include "core/behaviour/condition.h"
#include "core/behaviour/conditionjson.h"
#include "core/util/plaintext.h"
#include "gui/style/style.h"
#include "gui/teach/enterkey.h"
#include "gui/teach/whenfields.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSpinBox>

namespace ts::gui {

namespace {

// The parts of the day and the words the time condition stores for them.
const std::pair<DiaryPanel::Mode, const char*> kPeriods[] = {{DiaryPanel::DiaryMorning, "morning"},
                                                             {DiaryPanel::DiaryAfternoon, "afternoon"},
                                                             {DiaryPanel::DiaryEvening, "evening"},
                                                             {DiaryPanel::DiaryNight, "night"}};

QString periodWord(DiaryPanel::Mode m)
{
    for (const auto& [period, word] : kPeriods)
        if (period == m)
            return QLatin1String(word);
    return {};
}

} // namespace

DiaryPanel::DiaryPanel(QWidget* parent) : WhenPanel(parent)
{
    auto* form = new QFormLayout(this);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a long label goes above its field, not beside
    m_mode = new QComboBox(this);
    m_mode->setObjectName(QStringLiteral("diaryMode"));
    const std::pair<QString, Mode> modes[] = {
        {tr("At this time (a reminder)"), DiaryAt}, {tr("After this time"), DiaryAfter},
        {tr("Before this time"), DiaryBefore},      {tr("Between two times"), DiaryBetween},
        {tr("In the morning"), DiaryMorning},       {tr("In the afternoon"), DiaryAfternoon},
        {tr("In the evening"), DiaryEvening},       {tr("At night"), DiaryNight},
        {tr("Only on some days"), DiaryDays},
    };
    for (const auto& [text, mode] : modes)
        m_mode->addItem(text, QVariant::fromValue(mode));
    m_time = new QLineEdit(this);
    m_time->setObjectName(QStringLiteral("timeEdit"));
    m_time->setPlaceholderText(tr("for example 17:00 or 5pm"));
    m_time->setToolTip(tr("Type a time like 17:00, 5pm or 12:30pm"));
    m_time2Label = new QLabel(tr("and"), this);
    m_time2 = new QLineEdit(this);
    m_time2->setObjectName(QStringLiteral("time2Edit"));
    m_time2->setPlaceholderText(tr("for example 18:00"));
    auto* timeRow = new QHBoxLayout;
    timeRow->addWidget(m_time);
    timeRow->addWidget(m_time2Label);
    timeRow->addWidget(m_time2);
    timeRow->addStretch();

    m_days = new QWidget(this);
    auto* dl = new QHBoxLayout(m_days);
    dl->setContentsMargins(0, 0, 0, 0);
    for (int d = 1; d <= 7; ++d) {
        auto* box = new QCheckBox(QLocale().dayName(d, QLocale::ShortFormat), m_days);
        box->setObjectName(QStringLiteral("day%1").arg(d));
        box->setToolTip(QLocale().dayName(d));
        m_dayBoxes << box;
        dl->addWidget(box);
    }
    dl->addStretch();
    m_repeatRow = new QWidget(this);
    auto* rl = new QHBoxLayout(m_repeatRow);
    rl->setContentsMargins(0, 0, 0, 0);
    m_repeatMinutes = whenfields::amountSpin(m_repeatRow, QStringLiteral("repeatMinutes"), 0);
    style::minutesSuffix(m_repeatMinutes);
    m_repeatMinutes->setSpecialValueText(tr("do not remind again"));
    m_repeatMinutes->setToolTip(tr("If you have not answered, I say it again after this long"));
    rl->addWidget(m_repeatMinutes);
    rl->addStretch();

    // The choice on a line of its own, under its label: its words are long in German and French.
    auto* modeLabel = new QLabel(tr("&When:"), this);
    modeLabel->setBuddy(m_mode);
    form->addRow(modeLabel);
    form->addRow(m_mode);
    auto* timeLabel = new QLabel(tr("&Time:"), this);
    timeLabel->setBuddy(m_time);
    form->addRow(timeLabel, timeRow);
    form->addRow(tr("On these days\n(none ticked: every day):"), m_days);
    auto* repeatLabel = new QLabel(tr("Remind again &after:"), this);
    repeatLabel->setBuddy(m_repeatMinutes);
    form->addRow(repeatLabel, m_repeatRow);
    whenfields::narrow(m_mode);
    connect(m_mode, &QComboBox::currentIndexChanged, this, &DiaryPanel::updateFields);
    for (QLineEdit* e : {m_time, m_time2}) {
        undoPassesThrough(e);
        onEnter(e, [this] { emit learnWanted(); });
    }
    updateFields();
}

DiaryPanel::Mode DiaryPanel::mode() const
{
    return m_mode->currentData().value<Mode>();
}

void DiaryPanel::setMode(Mode m)
{
    whenfields::choose(m_mode, QVariant::fromValue(m));
}

void DiaryPanel::updateFields()
{
    const Mode m = mode();
    const bool between = m == DiaryBetween;
    m_time->setEnabled(m == DiaryAt || m == DiaryAfter || m == DiaryBefore || between);
    m_time2->setVisible(between);
    m_time2Label->setVisible(between);
    m_days->setEnabled(m == DiaryAt || m == DiaryDays);
    m_repeatRow->setEnabled(m == DiaryAt);
}

Result<Millis> DiaryPanel::timeOf(const QLineEdit* edit) const
{
    const QString text = edit->text().trimmed();
    if (text.isEmpty())
        return fail(tr("Please type the time, for example 17:00 or 5pm."));
    auto t = housetime::parseTimeOfDay(text);
    if (!t)
        return fail(tr("There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.")
                        .arg(plaintext::shown(text, 20)));
    return *t;
}

Result<DraftCondition> DiaryPanel::condition() const
{
    QSet<int> days;
    for (int d = 1; d <= 7; ++d)
        if (m_dayBoxes[d - 1]->isChecked())
            days.insert(d);
    const Mode m = mode();
    switch (m) {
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
        return DraftCondition::sensor(m == DiaryAfter ? conditionjson::timeAfter(*t)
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
            return fail(
                tr("The two times are the same. Please give a time to start and a later time to end."));
        return DraftCondition::sensor(conditionjson::timeBetween(*a, *b));
    }
    case DiaryDays: {
        if (days.isEmpty())
            return fail(tr("Please tick the days."));
        return DraftCondition::sensor(conditionjson::weekdays(days));
    }
    case DiaryMorning:
    case DiaryAfternoon:
    case DiaryEvening:
    case DiaryNight:
        break;
    }
    return DraftCondition::sensor(conditionjson::timePeriod(periodWord(m)));
}

bool DiaryPanel::load(const DraftCondition& c)
{
    if (c.type == DraftCondition::Type::Diary) {
        setMode(DiaryAt);
        m_time->setText(housetime::formatTimeOfDay(c.time).left(5));
        for (int day = 1; day <= 7; ++day)
            m_dayBoxes[day - 1]->setChecked(c.weekdays.contains(day));
        m_repeatMinutes->setValue(int(c.repeatAfter / kMinute));
        return true;
    }
    if (conditionjson::isWeekdays(c.json)) {
        setMode(DiaryDays);
        auto parsed = weekdaysFromJson(c.json.value(QStringLiteral("days")), QStringLiteral("days"));
        const QSet<int> days = parsed ? *parsed : QSet<int>{};
        for (int day = 1; day <= 7; ++day)
            m_dayBoxes[day - 1]->setChecked(days.contains(day));
        return true;
    }
    if (!conditionjson::isTime(c.json))
        return false;
    const QString period = c.json.value(QStringLiteral("period")).toString();
    for (const auto& [mode, word] : kPeriods)
        if (period == QLatin1String(word))
            setMode(mode);
    if (c.json.contains(QStringLiteral("after")) || c.json.contains(QStringLiteral("before"))) {
        const bool after = c.json.contains(QStringLiteral("after"));
        setMode(after ? DiaryAfter : DiaryBefore);
        m_time->setText(c.json.value(after ? QStringLiteral("after") : QStringLiteral("before")).toString());
    } else if (c.json.contains(QStringLiteral("from"))) {
        setMode(DiaryBetween);
        m_time->setText(c.json.value(QStringLiteral("from")).toString());
        m_time2->setText(c.json.value(QStringLiteral("to")).toString());
    }
    return true;
}

} // namespace ts::gui
