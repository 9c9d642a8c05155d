#include "teach/whenpage.h"

#include "behaviour/condition.h"
#include "behaviour/houseindex.h"
#include "models/draftlistmodels.h"
#include "session/session.h"
#include "style/style.h"
#include "teach/draftwarnings.h"
#include "teach/enterkey.h"
#include "teach/fieldkeys.h"
#include "teach/pagebody.h"
#include "teach/teachwizard.h"
#include "util/plaintext.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace ts::gui {

namespace {

QComboBox* unitCombo(QWidget* parent, const QString& name)
{
    auto* c = new QComboBox(parent);
    c->setObjectName(name);
    c->addItem(QCoreApplication::translate("ts::gui::WhenPage", "seconds"), qlonglong(kSecond));
    c->addItem(QCoreApplication::translate("ts::gui::WhenPage", "minutes"), qlonglong(kMinute));
    c->addItem(QCoreApplication::translate("ts::gui::WhenPage", "hours"), qlonglong(kHour));
    c->setCurrentIndex(1);
    return c;
}

QSpinBox* amountSpin(QWidget* parent, const QString& name, int value)
{
    auto* s = new QSpinBox(parent);
    s->setObjectName(name);
    s->setRange(0, 999);
    s->setValue(value);
    return s;
}

} // namespace

WhenPage::WhenPage(TeachWizard& wizard) : QWizardPage(&wizard), m_wizard(wizard)
{
    setObjectName(QStringLiteral("whenPage"));
    setTitle(tr("When should I do it?"));
    setSubTitle(tr("Choose what should make me do it, fill in the details and press “Learn it”. "
                   "If you teach me several things, I wait until they are all so."));

    auto* categoryBox = new QWidget(this);
    auto* cl = new QVBoxLayout(categoryBox);
    cl->setContentsMargins(0, 0, 0, 0);
    m_categories = new QButtonGroup(this);
    const QList<std::pair<QString, QString>> categories = {
        {tr("When something &happens in the house"), tr("A door opens, the TV is on, the doorbell rings …")},
        {tr("When I am &doing something"), tr("Something you have shown me in “Show Me”, like preparing food")},
        {tr("When you or I are in a &place"), tr("Where you are, or where I am")},
        {tr("At a &time or on a day"), tr("Like a diary: a time, some days, or a part of the day")},
        {tr("&Only when I tell you"), tr("I learn it as a new skill and do it when you ask, or as part of "
                                         "something else you teach me")},
    };
    for (int i = 0; i < categories.size(); ++i) {
        auto* b = new QRadioButton(categories[i].first, categoryBox);
        b->setObjectName(QStringLiteral("category%1").arg(i));
        b->setToolTip(categories[i].second);
        m_categories->addButton(b, i);
        cl->addWidget(b);
    }
    m_categories->button(House)->setChecked(true);

    m_panels = new QStackedWidget(this);
    m_panels->setObjectName(QStringLiteral("whenDetails"));
    m_panels->addWidget(makeHousePanel());
    m_panels->addWidget(makeDoingPanel());
    m_panels->addWidget(makePlacePanel());
    m_panels->addWidget(makeDiaryPanel());
    m_panels->addWidget(style::note(tr("I will not do it by myself. I will keep it in my list of things I can "
                                       "do, so you can use it in other things you teach me, and you can "
                                       "ask me to do it with “Test it” in the main window."),
                                    m_panels));

    m_or = new QCheckBox(tr("O&r: another way it can be"), this);
    m_or->setObjectName(QStringLiteral("orCheck"));
    m_or->setToolTip(tr("Tick this when either this or the condition above should be enough"));
    m_learn = style::bigButton(tr("&Learn it"), this, true);
    m_learn->setObjectName(QStringLiteral("learnCondition"));
    m_learn->setToolTip(tr("Put this condition into my memory"));

    m_conditions = new ConditionListModel(wizard.draft(), wizard.session().houseIndex(), this);
    m_conditionList = new QListView(this);
    m_conditionList->setObjectName(QStringLiteral("conditionList"));
    m_conditionList->setModel(m_conditions);
    m_conditionList->setAccessibleName(tr("When I will do it"));
    m_conditionList->setWordWrap(true);
    m_remove = style::bigButton(tr("Re&move"), this);
    m_remove->setObjectName(QStringLiteral("conditionRemove"));
    m_remove->setToolTip(tr("Forget the condition that is selected"));
    m_change = style::bigButton(tr("Chan&ge it"), this);
    m_change->setObjectName(QStringLiteral("conditionChange"));
    m_change->setToolTip(tr("Put the details above in the place of the condition that is selected"));
    m_problem = style::problemLabel(this);
    m_warnings = style::note(QString(), this);
    m_warnings->setObjectName(QStringLiteral("warnings"));
    m_warnings->setProperty("role", QStringLiteral("problem"));
    m_warnings->hide();

    auto* grid = new QGridLayout(scrollingBody(this)); // scrolls up and down on a small screen
    grid->setContentsMargins(0, 0, 4, 0);              // the page has its margins already
    // Left, the kind of condition and under it what is learnt so far; right, the details and "Learn
    // it": side by side, the page stays low enough for a 768 px screen (decisions.md 141).
    auto* listLabel = new QLabel(tr("I will do it &when:"), this);
    listLabel->setBuddy(m_conditionList);
    auto* left = new QVBoxLayout;
    left->addWidget(categoryBox);
    left->addWidget(listLabel);
    left->addWidget(m_conditionList, 1);
    auto* listButtons = new QHBoxLayout;
    listButtons->addWidget(m_change);
    listButtons->addWidget(m_remove);
    listButtons->addStretch();
    left->addLayout(listButtons);
    auto* right = new QVBoxLayout;
    right->addWidget(m_panels, 1);
    auto* learnRow = new QHBoxLayout;
    learnRow->addWidget(m_or, 1);
    learnRow->addWidget(m_learn);
    right->addLayout(learnRow);
    grid->addLayout(left, 0, 0);
    grid->addLayout(right, 0, 1);
    grid->addWidget(m_warnings, 1, 0, 1, 2);
    grid->addWidget(m_problem, 2, 0, 1, 2);
    grid->setColumnStretch(1, 1);
    grid->setRowStretch(0, 1);
    // Lists of long names (places, things, a diary's choices) do not widen the page: a list is as
    // wide as the page gives it, and shows its whole names when opened.
    for (QComboBox* c : {m_room, m_sensor, m_state, m_who, m_where, m_activity, m_diaryMode}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(10);
    }

    connect(m_categories, &QButtonGroup::idClicked, this, [this](int id) {
        m_panels->setCurrentIndex(id);
        style::showProblem(m_problem, {});
    });
    connect(m_learn, &QPushButton::clicked, this, &WhenPage::learnIt);
    connect(m_change, &QPushButton::clicked, this, &WhenPage::changeIt);
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (m_conditionList->currentIndex().isValid())
            m_wizard.draft().removeCondition(m_conditionList->currentIndex().row());
    });
    auto refresh = [this] {
        const auto& d = m_wizard.draft().draft();
        m_or->setEnabled(!d.conditions.isEmpty());
        if (d.conditions.isEmpty())
            m_or->setChecked(false);
        m_remove->setEnabled(m_conditionList->currentIndex().isValid());
        m_change->setEnabled(m_conditionList->currentIndex().isValid());
        // What will surprise, said while teaching (issue 12, item 5); it does not stop the person.
        const QStringList warnings = draftWarnings(d, m_wizard.session().houseIndex(), m_wizard.session().sensors());
        m_warnings->setText(warnings.join(QLatin1Char('\n')));
        m_warnings->setVisible(!warnings.isEmpty());
        emit completeChanged();
    };
    connect(&wizard.draft(), &DraftEdit::changed, this, refresh);
    connect(m_conditionList->selectionModel(), &QItemSelectionModel::currentChanged, this, refresh);
    connect(m_conditionList->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid())
                    loadCondition(current.row());
            });
    refresh();
}

QWidget* WhenPage::makeHousePanel()
{
    auto* w = new QWidget(m_panels);
    auto* form = new QFormLayout(w);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a long label goes above its field, not beside
    m_room = new QComboBox(w);
    m_room->setObjectName(QStringLiteral("roomCombo"));
    m_sensor = new QComboBox(w);
    m_sensor->setObjectName(QStringLiteral("sensorCombo"));
    m_sensor->setToolTip(tr("The thing in the room: a door, a light, the TV, a seat …"));
    m_state = new QComboBox(w);
    m_state->setObjectName(QStringLiteral("stateCombo"));
    form->addRow(tr("In the r&oom:"), m_room);
    form->addRow(tr("The t&hing:"), m_sensor);
    form->addRow(tr("&Is:"), m_state);

    m_while = new QRadioButton(tr("while it is so"), w);
    m_while->setObjectName(QStringLiteral("timingWhile"));
    m_happens = new QRadioButton(tr("the moment it happens (once each time)"), w);
    m_happens->setObjectName(QStringLiteral("timingHappens"));
    m_for = new QRadioButton(tr("for more than"), w);
    m_for->setObjectName(QStringLiteral("timingFor"));
    m_within = new QRadioButton(tr("at some time within the last"), w);
    m_within->setObjectName(QStringLiteral("timingWithin"));
    m_within->setToolTip(tr("For things that happen only for a moment, like the doorbell"));
    m_while->setChecked(true);
    m_forAmount = amountSpin(w, QStringLiteral("forAmount"), 30);
    m_forUnit = unitCombo(w, QStringLiteral("forUnit"));
    m_everyMinutes = amountSpin(w, QStringLiteral("everyMinutes"), 0);
    style::minutesSuffix(m_everyMinutes);
    m_everyMinutes->setSpecialValueText(tr("never"));
    m_everyMinutes->setToolTip(tr("If it is still so, I do it again after this long. “never”: only once."));
    m_withinAmount = amountSpin(w, QStringLiteral("withinAmount"), 30);
    m_withinUnit = unitCombo(w, QStringLiteral("withinUnit"));
    m_withinUnit->setCurrentIndex(0);

    auto* timing = new QGridLayout;
    timing->addWidget(m_while, 0, 0, 1, 3);
    timing->addWidget(m_happens, 1, 0, 1, 3);
    timing->addWidget(m_for, 2, 0);
    timing->addWidget(m_forAmount, 2, 1);
    timing->addWidget(m_forUnit, 2, 2);
    auto* everyLabel = new QLabel(tr("    and &again every"), w);
    everyLabel->setBuddy(m_everyMinutes);
    timing->addWidget(everyLabel, 3, 0);
    timing->addWidget(m_everyMinutes, 3, 1, 1, 2);
    // "within the last" on a line of its own, its amount under it: long in French and Spanish.
    timing->addWidget(m_within, 4, 0, 1, 3);
    timing->addWidget(m_withinAmount, 5, 1);
    timing->addWidget(m_withinUnit, 5, 2);
    timing->setColumnStretch(3, 1);
    form->addRow(timing); // the whole width: beside a label it would not fit in French

    connect(m_room, &QComboBox::currentIndexChanged, this, &WhenPage::fillSensors);
    connect(m_sensor, &QComboBox::currentIndexChanged, this, &WhenPage::fillStates);
    for (QRadioButton* b : {m_while, m_happens, m_for, m_within})
        connect(b, &QRadioButton::toggled, this, &WhenPage::updateTiming);
    for (QSpinBox* s : {m_forAmount, m_withinAmount})
        connect(s, &QSpinBox::valueChanged, this, [this, s] { (s == m_forAmount ? m_for : m_within)->setChecked(true); });
    return w;
}

QWidget* WhenPage::makeDoingPanel()
{
    auto* w = new QWidget(m_panels);
    auto* l = new QVBoxLayout(w);
    auto* label = new QLabel(tr("When I &see you:"), w);
    m_activity = new QComboBox(w);
    m_activity->setObjectName(QStringLiteral("activityCombo"));
    label->setBuddy(m_activity);
    m_noActivities = style::note(tr("You have not shown me anything you do yet. Use “Show Me” in the main "
                                    "window to show me, for example, how you prepare food; then it "
                                    "appears here."),
                                 w);
    m_noActivities->setObjectName(QStringLiteral("noActivities"));
    l->addWidget(label);
    l->addWidget(m_activity);
    l->addWidget(m_noActivities);
    l->addStretch();
    return w;
}

QWidget* WhenPage::makePlacePanel()
{
    auto* w = new QWidget(m_panels);
    auto* form = new QFormLayout(w);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a long label goes above its field, not beside
    m_who = new QComboBox(w);
    m_who->setObjectName(QStringLiteral("whoCombo"));
    m_who->addItem(tr("you are"), 0);
    m_who->addItem(tr("I (the robot) am"), 1);
    m_where = new QComboBox(w);
    m_where->setObjectName(QStringLiteral("whereCombo"));
    auto* pick = style::bigButton(tr("Show me on the house"), w);
    pick->setObjectName(QStringLiteral("pickWhere"));
    pick->setToolTip(tr("Click this, then click the place on the picture of the house"));
    m_placeFor = new QCheckBox(tr("for more than"), w);
    m_placeFor->setObjectName(QStringLiteral("placeFor"));
    m_placeForAmount = amountSpin(w, QStringLiteral("placeForAmount"), 30);
    m_placeForUnit = unitCombo(w, QStringLiteral("placeForUnit"));
    auto* forRow = new QHBoxLayout;
    forRow->addWidget(m_placeFor);
    forRow->addWidget(m_placeForAmount);
    forRow->addWidget(m_placeForUnit);
    forRow->addStretch();
    form->addRow(tr("&When:"), m_who);
    form->addRow(tr("In or &at:"), m_where);
    form->addRow(QString(), pick);
    form->addRow(QString(), forRow);
    connect(m_who, &QComboBox::currentIndexChanged, this, &WhenPage::fillPlaces);
    connect(pick, &QPushButton::clicked, this, [this] { emit m_wizard.placeWanted(m_who->currentData().toInt() == 1); });
    connect(m_placeForAmount, &QSpinBox::valueChanged, this, [this] { m_placeFor->setChecked(true); });
    return w;
}

QWidget* WhenPage::makeDiaryPanel()
{
    auto* w = new QWidget(m_panels);
    auto* form = new QFormLayout(w);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a long label goes above its field, not beside
    m_diaryMode = new QComboBox(w);
    m_diaryMode->setObjectName(QStringLiteral("diaryMode"));
    m_diaryMode->addItem(tr("At this time (a reminder)"));
    m_diaryMode->addItem(tr("After this time"));
    m_diaryMode->addItem(tr("Before this time"));
    m_diaryMode->addItem(tr("Between two times"));
    m_diaryMode->addItem(tr("In the morning"));
    m_diaryMode->addItem(tr("In the afternoon"));
    m_diaryMode->addItem(tr("In the evening"));
    m_diaryMode->addItem(tr("At night"));
    m_diaryMode->addItem(tr("Only on some days"));
    m_time = new QLineEdit(w);
    m_time->setObjectName(QStringLiteral("timeEdit"));
    m_time->setPlaceholderText(tr("for example 17:00 or 5pm"));
    m_time->setToolTip(tr("Type a time like 17:00, 5pm or 12:30pm"));
    registerField(QString::fromLatin1(field::kTime), m_time);
    m_time2Label = new QLabel(tr("and"), w);
    m_time2 = new QLineEdit(w);
    m_time2->setObjectName(QStringLiteral("time2Edit"));
    m_time2->setPlaceholderText(tr("for example 18:00"));
    auto* timeRow = new QHBoxLayout;
    timeRow->addWidget(m_time);
    timeRow->addWidget(m_time2Label);
    timeRow->addWidget(m_time2);
    timeRow->addStretch();

    m_days = new QWidget(w);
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
    m_repeatRow = new QWidget(w);
    auto* rl = new QHBoxLayout(m_repeatRow);
    rl->setContentsMargins(0, 0, 0, 0);
    m_repeatMinutes = amountSpin(m_repeatRow, QStringLiteral("repeatMinutes"), 0);
    style::minutesSuffix(m_repeatMinutes);
    m_repeatMinutes->setSpecialValueText(tr("do not remind again"));
    m_repeatMinutes->setToolTip(tr("If you have not answered, I say it again after this long"));
    rl->addWidget(m_repeatMinutes);
    rl->addStretch();

    // The choice on a line of its own, under its label: its words are long in German and French.
    auto* modeLabel = new QLabel(tr("&When:"), w);
    modeLabel->setBuddy(m_diaryMode);
    form->addRow(modeLabel);
    form->addRow(m_diaryMode);
    auto* timeLabel = new QLabel(tr("&Time:"), w);
    timeLabel->setBuddy(m_time);
    form->addRow(timeLabel, timeRow);
    form->addRow(tr("On these days\n(none ticked: every day):"), m_days);
    auto* repeatLabel = new QLabel(tr("Remind again &after:"), w);
    repeatLabel->setBuddy(m_repeatMinutes);
    form->addRow(repeatLabel, m_repeatRow);
    connect(m_diaryMode, &QComboBox::currentIndexChanged, this, &WhenPage::updateDiaryFields);
    undoPassesThrough(m_time);
    onEnter(m_time, [this] { learnIt(); });
    undoPassesThrough(m_time2);
    onEnter(m_time2, [this] { learnIt(); });
    updateDiaryFields();
    return w;
}

void WhenPage::updateDiaryFields()
{
    const int mode = m_diaryMode->currentIndex();
    const bool time = mode <= DiaryBetween;
    m_time->setEnabled(time);
    m_time2->setVisible(mode == DiaryBetween);
    m_time2Label->setVisible(mode == DiaryBetween);
    m_days->setEnabled(mode == DiaryAt || mode == DiaryDays);
    m_repeatRow->setEnabled(mode == DiaryAt);
}

void WhenPage::updateTiming()
{
    m_everyMinutes->setEnabled(m_for->isChecked());
}

void WhenPage::initializePage()
{
    fillRooms();
    fillPlaces();
    fillActivities();
    updateTiming();
    style::showProblem(m_problem, {});
    if (m_wizard.draft().draft().onlyWhenAsked) {
        m_categories->button(Asked)->setChecked(true);
        m_panels->setCurrentIndex(Asked);
    } else if (!m_wizard.draft().draft().conditions.isEmpty() && !m_conditionList->currentIndex().isValid()) {
        // Changing a behaviour: its own first condition is shown, ready to be changed.
        m_conditionList->setCurrentIndex(m_conditions->index(0));
    }
}

void WhenPage::fillRooms()
{
    const int current = m_room->currentData().toInt();
    QSignalBlocker block(m_room);
    m_room->clear();
    const HouseIndex& house = m_wizard.session().houseIndex();
    const HouseModel& names = m_wizard.session().house(); // the labels a carer reads
    QSet<int> withSensors;
    for (const SensorState& s : m_wizard.session().sensors().all())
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
    m_room->setCurrentIndex(i >= 0 ? i : std::min(1, m_room->count() - 1));
    fillSensors();
}

void WhenPage::fillSensors()
{
    const int room = m_room->currentData().toInt();
    QSignalBlocker block(m_sensor);
    m_sensor->clear();
    const HouseModel& names = m_wizard.session().house(); // the labels a carer reads
    QList<SensorState> sensors;
    for (const SensorState& s : m_wizard.session().sensors().all())
        if (s.kind == SensorKind::Physical && (room == 0 || s.locationId == room))
            sensors << s;
    std::sort(sensors.begin(), sensors.end(), [&names](const SensorState& a, const SensorState& b) {
        return names.sensorLabel(a.id).localeAwareCompare(names.sensorLabel(b.id)) < 0;
    });
    for (const SensorState& s : sensors)
        m_sensor->addItem(names.sensorLabel(s.id), s.id);
    fillStates();
}

void WhenPage::fillStates()
{
    m_state->clear();
    const SensorState* s = m_wizard.session().sensors().find(m_sensor->currentData().toInt());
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

void WhenPage::fillPlaces()
{
    const bool robot = m_who->currentData().toInt() == 1;
    const int current = m_where->currentData().toInt();
    m_where->clear();
    const HouseIndex& house = m_wizard.session().houseIndex();
    const HouseModel& names = m_wizard.session().house(); // the labels a carer reads
    auto byName = [&names](QList<Location> list) {
        std::sort(list.begin(), list.end(), [&names](const Location& a, const Location& b) {
            return names.placeLabel(a.id).localeAwareCompare(names.placeLabel(b.id)) < 0;
        });
        return list;
    };
    if (!robot)
        for (const Location& r : byName(house.rooms()))
            m_where->addItem(tr("in the %1").arg(names.placeLabel(r.id)), r.id);
    for (const Location& p : byName(house.places()))
        if ((robot && p.robot) || (!robot && p.person && p.kind != QLatin1String("room")))
            m_where->addItem(tr("at the %1").arg(names.placeLabel(p.id)), p.id);
    const int i = m_where->findData(current);
    if (i >= 0)
        m_where->setCurrentIndex(i);
}

void WhenPage::fillActivities()
{
    m_activity->clear();
    for (const SensorState& s : m_wizard.session().sensors().all())
        if (s.kind == SensorKind::Activity)
            m_activity->addItem(tr("“%1”").arg(s.name), s.id);
    const bool none = m_activity->count() == 0;
    m_activity->setVisible(!none);
    m_noActivities->setVisible(none);
}

WhenPage::Category WhenPage::category() const
{
    return Category(std::max(0, m_categories->checkedId()));
}

bool WhenPage::learnIt()
{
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
    DraftCondition condition = *c;
    const Draft& d = m_wizard.draft().draft();
    condition.orWithPrevious = m_or->isChecked() && !d.conditions.isEmpty();
    if (condition.type == DraftCondition::Type::Diary && !d.conditions.isEmpty()) {
        style::showProblem(m_problem, tr("A reminder at a time of day cannot be combined with other conditions yet. "
                                         "Remove the others first, or teach it separately."));
        return false;
    }
    if (d.hasDiary()) {
        style::showProblem(m_problem, tr("A reminder at a time of day cannot be combined with other conditions yet."));
        return false;
    }
    m_wizard.draft().addCondition(condition);
    m_or->setChecked(false);
    style::showProblem(m_problem, {});
    return true;
}

void WhenPage::placePicked(int placeId)
{
    const int i = m_where->findData(placeId);
    if (placeId == 0 || i < 0) {
        style::showProblem(m_problem, tr("That is not one of the places I know. Please click nearer to a "
                                         "place or choose one from the list."));
        return;
    }
    m_categories->button(Place)->setChecked(true);
    m_panels->setCurrentIndex(Place);
    m_where->setCurrentIndex(i);
    style::showProblem(m_problem, {});
}

bool WhenPage::validatePage()
{
    const Draft& d = m_wizard.draft().draft();
    if (d.conditions.isEmpty() && !d.onlyWhenAsked) {
        // Details filled in but "Learn it" not pressed: learn them rather than refuse.
        if (category() == Asked || (category() == Diary && !m_time->text().trimmed().isEmpty())) {
            if (!learnIt())
                return false;
        } else {
            style::showProblem(m_problem, tr("Tell me when I should do it: choose, fill in the details and press "
                                             "“Learn it”. Or choose “Only when I tell you”."));
            return false;
        }
    }
    const Draft& now = m_wizard.draft().draft();
    if (now.onlyWhenAsked)
        return true;
    auto spec = now.toSpec(m_wizard.session().houseIndex());
    if (!spec) {
        style::showProblem(m_problem, spec.error());
        return false;
    }
    const QStringList problems = m_wizard.session().behaviours().problems(*spec);
    if (!problems.isEmpty()) {
        style::showProblem(m_problem, problems.join(QLatin1Char('\n')));
        return false;
    }
    style::showProblem(m_problem, {});
    return true;
}

int WhenPage::nextId() const
{
    return TeachWizard::Review;
}

} // namespace ts::gui
