#include "gui/teach/whatpage.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/util/plaintext.h"
#include "gui/models/draftlistmodels.h"
#include "gui/models/skilllistmodel.h"
#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/draft.h"
#include "gui/teach/enterkey.h"
#include "gui/teach/fetchdetails.h"
#include "gui/teach/fieldkeys.h"
#include "gui/teach/pagebody.h"
#include "gui/teach/teachwizard.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <algorithm>

namespace ts::gui {

namespace {

constexpr int kSkillPage = 5, kFetchPage = 6;

/// The details page of a kind: the basic steps' own, one for the taught skills, one for fetching.
int detailsPage(SkillListModel::Kind kind)
{
    switch (kind) {
    case SkillListModel::Kind::Bring:
    case SkillListModel::Kind::Take:
    case SkillListModel::Kind::Serve:
        return kFetchPage;
    case SkillListModel::Kind::Skill:
        return kSkillPage;
    default:
        return int(kind);
    }
}

} // namespace

WhatPage::WhatPage(TeachWizard& wizard) : QWizardPage(&wizard), m_wizard(wizard)
{
    setObjectName(QStringLiteral("whatPage"));
    setTitle(tr("What should I do?"));
    setSubTitle(tr("These are the things I can already do. Pick one, fill in the details and press "
                   "“Learn it”. You can teach me several steps, one after the other."));
    Session& s = wizard.session();

    m_skills = new SkillListModel(s.behaviours(), this);
    m_skillList = new QListView(this);
    m_skillList->setObjectName(QStringLiteral("skillList"));
    m_skillList->setModel(m_skills);
    m_skillList->setAccessibleName(tr("Things I can do"));
    m_skillList->setMinimumWidth(420);
    m_skillList->setSpacing(3);
    m_skillList->setWordWrap(true);
    m_skillList->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_skillList->setMinimumHeight(260);

    m_details = new QStackedWidget(this);
    m_details->setObjectName(QStringLiteral("details"));
    // 0: go to a place
    auto* placePage = new QWidget(m_details);
    auto* pl = new QVBoxLayout(placePage);
    auto* placeLabel = new QLabel(tr("Where should I go?"), placePage);
    m_place = new QComboBox(placePage);
    m_place->setObjectName(QStringLiteral("placeCombo"));
    m_place->setToolTip(tr("Choose a place in the house from the list"));
    placeLabel->setBuddy(m_place);
    m_pickPlace = style::bigButton(tr("Show me on the &house"), placePage);
    m_pickPlace->setObjectName(QStringLiteral("pickPlace"));
    m_pickPlace->setToolTip(tr("Click this, then click the place on the picture of the house"));
    pl->addWidget(placeLabel);
    pl->addWidget(m_place);
    pl->addWidget(m_pickPlace);
    pl->addStretch();
    m_details->addWidget(placePage);
    // 1: come to me
    m_details->addWidget(style::note(tr("I will come to wherever you are at the time."), m_details));
    // 2: say something
    auto* sayPage = new QWidget(m_details);
    auto* sl = new QVBoxLayout(sayPage);
    auto* wordsLabel = new QLabel(tr("&What should I say?"), sayPage);
    m_words = new QLineEdit(sayPage);
    m_words->setObjectName(QStringLiteral("wordsEdit"));
    m_words->setPlaceholderText(tr("For example: It's time for your medicine"));
    m_words->setToolTip(tr("Type the words I should say, then press Enter or “Learn it”"));
    m_words->setClearButtonEnabled(true);
    wordsLabel->setBuddy(m_words);
    sl->addWidget(wordsLabel);
    sl->addWidget(m_words);
    sl->addStretch();
    registerField(QString::fromLatin1(field::kWords), m_words);
    m_details->addWidget(sayPage);
    // 3: tray
    auto* trayPage = new QWidget(m_details);
    auto* tl = new QVBoxLayout(trayPage);
    m_trayUp = new QRadioButton(tr("Raise my tray (to carry something)"), trayPage);
    m_trayUp->setObjectName(QStringLiteral("trayUp"));
    m_trayDown = new QRadioButton(tr("Lower my tray"), trayPage);
    m_trayDown->setObjectName(QStringLiteral("trayDown"));
    m_trayUp->setChecked(true);
    tl->addWidget(m_trayUp);
    tl->addWidget(m_trayDown);
    tl->addStretch();
    m_details->addWidget(trayPage);
    // 4: wait
    auto* waitPage = new QWidget(m_details);
    auto* wl = new QHBoxLayout(waitPage);
    auto* waitLabel = new QLabel(tr("Wait for"), waitPage);
    m_waitMinutes = new QSpinBox(waitPage);
    m_waitMinutes->setObjectName(QStringLiteral("waitMinutes"));
    m_waitMinutes->setRange(1, 240);
    m_waitMinutes->setValue(1);
    style::minutesSuffix(m_waitMinutes);
    waitLabel->setBuddy(m_waitMinutes);
    wl->addWidget(waitLabel);
    wl->addWidget(m_waitMinutes);
    wl->addStretch();
    m_details->addWidget(waitPage);
    // 5: a taught skill
    m_skillNote = style::note(QString(), m_details);
    m_details->addWidget(m_skillNote);
    // 6: bring, take, carry to the table
    m_fetch = new FetchDetails(s, m_details);
    m_details->addWidget(m_fetch);

    m_learn = style::bigButton(tr("&Learn it"), this, true);
    m_learn->setObjectName(QStringLiteral("learnStep"));
    m_learn->setToolTip(tr("Put this step into my memory"));

    m_steps = new StepListModel(wizard.draft(), s.houseIndex(), this);
    m_stepList = new QListView(this);
    m_stepList->setObjectName(QStringLiteral("stepList"));
    m_stepList->setModel(m_steps);
    m_stepList->setAccessibleName(tr("Your steps, in order"));
    m_up = style::bigButton(tr("Move &up"), this);
    m_up->setObjectName(QStringLiteral("stepUp"));
    m_down = style::bigButton(tr("Move &down"), this);
    m_down->setObjectName(QStringLiteral("stepDown"));
    m_remove = style::bigButton(tr("&Remove"), this);
    m_remove->setObjectName(QStringLiteral("stepRemove"));
    m_remove->setToolTip(tr("Forget the step that is selected"));
    m_change = style::bigButton(tr("Chan&ge it"), this);
    m_change->setObjectName(QStringLiteral("stepChange"));
    m_change->setToolTip(tr("Put the details above in the place of the step that is selected"));
    m_problem = style::problemLabel(this);

    auto* grid = new QGridLayout(scrollingBody(this)); // scrolls up and down on a small screen
    auto* canLabel = new QLabel(tr("I &can:"), this);
    canLabel->setBuddy(m_skillList);
    grid->addWidget(canLabel, 0, 0);
    grid->addWidget(m_skillList, 1, 0, 2, 1);
    grid->addWidget(style::note(tr("Details:"), this), 0, 1);
    grid->addWidget(m_details, 1, 1);
    grid->addWidget(m_learn, 2, 1, Qt::AlignRight | Qt::AlignBottom);
    auto* stepsLabel = new QLabel(tr("Your steps, in the &order I will do them:"), this);
    stepsLabel->setBuddy(m_stepList);
    grid->addWidget(stepsLabel, 3, 0, 1, 2);
    auto* steps = new QHBoxLayout;
    steps->addWidget(m_stepList, 1);
    auto* buttons = new QGridLayout; // two by two: the page stays low enough for a 768 px screen
    buttons->addWidget(m_change, 0, 0);
    buttons->addWidget(m_up, 0, 1);
    buttons->addWidget(m_remove, 1, 0);
    buttons->addWidget(m_down, 1, 1);
    buttons->setRowStretch(2, 1);
    steps->addLayout(buttons);
    grid->addLayout(steps, 4, 0, 1, 2);
    grid->addWidget(m_problem, 5, 0, 1, 2);
    grid->setColumnStretch(1, 1);
    grid->setRowStretch(1, 3);
    grid->setRowStretch(4, 2);

    connect(m_skillList->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &WhatPage::showDetails);
    connect(m_skills, &QAbstractItemModel::modelReset, this, &WhatPage::showDetails);
    connect(m_learn, &QPushButton::clicked, this, &WhatPage::learnIt);
    undoPassesThrough(m_words);
    onEnter(m_words, [this] { learnIt(); });
    connect(m_pickPlace, &QPushButton::clicked, this, [this] { emit m_wizard.placeWanted(true); });
    connect(m_up, &QPushButton::clicked, this, [this] {
        const int row = selectedStep();
        m_wizard.draft().moveStep(row, -1);
        m_stepList->setCurrentIndex(m_steps->index(std::max(0, row - 1)));
    });
    connect(m_down, &QPushButton::clicked, this, [this] {
        const int row = selectedStep();
        m_wizard.draft().moveStep(row, 1);
        m_stepList->setCurrentIndex(m_steps->index(std::min(m_steps->rowCount() - 1, row + 1)));
    });
    connect(m_remove, &QPushButton::clicked, this, [this] { m_wizard.draft().removeStep(selectedStep()); });
    connect(&wizard.draft(), &DraftEdit::changed, this, [this] {
        updateButtons();
        emit completeChanged();
    });
    connect(m_stepList->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &WhatPage::updateButtons);
    connect(m_stepList->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid() && !m_learning)
                    loadStep(current.row());
            });
    connect(m_change, &QPushButton::clicked, this, &WhatPage::changeIt);

    setTabOrder(m_skillList, m_place);
    setTabOrder(m_place, m_pickPlace);
    setTabOrder(m_pickPlace, m_words);
    setTabOrder(m_words, m_fetch->objectCombo());
    setTabOrder(m_fetch->objectCombo(), m_fetch->placeCombo());
    setTabOrder(m_fetch->placeCombo(), m_learn);
    setTabOrder(m_learn, m_stepList);
    setTabOrder(m_stepList, m_change);
    setTabOrder(m_change, m_up);
    setTabOrder(m_up, m_down);
    setTabOrder(m_down, m_remove);
}

void WhatPage::initializePage()
{
    fillPlaces();
    m_fetch->fill();
    m_skills->setFetching(FetchDetails::offered(m_wizard.session()));
    m_skills->refresh();
    if (!m_skillList->currentIndex().isValid())
        m_skillList->setCurrentIndex(m_skills->index(0));
    showDetails();
    updateButtons();
    style::showProblem(m_problem, {});
}

void WhatPage::fillPlaces()
{
    const int current = m_place->currentData().toInt();
    m_place->clear();
    const HouseIndex& house = m_wizard.session().houseIndex();
    const HouseModel& names = m_wizard.session().house(); // the labels a carer reads
    QList<Location> places;
    for (const Location& l : house.places())
        if (l.robot)
            places << l;
    std::sort(places.begin(), places.end(), [&names](const Location& a, const Location& b) {
        return names.placeLabel(a.id).localeAwareCompare(names.placeLabel(b.id)) < 0;
    });
    for (const Location& l : places)
        m_place->addItem(names.placeLabel(l.id), l.id);
    const int i = m_place->findData(current);
    if (i >= 0)
        m_place->setCurrentIndex(i);
}

void WhatPage::showDetails()
{
    const int row = m_skillList->currentIndex().row();
    if (row < 0)
        return;
    const auto kind = m_skills->kindAt(row);
    m_details->setCurrentIndex(detailsPage(kind));
    if (detailsPage(kind) == kFetchPage)
        m_fetch->showKind(kind);
    if (kind == SkillListModel::Kind::Skill)
        m_skillNote->setText(tr("I will do everything you taught me as “%1”.").arg(m_skills->skillAt(row)));
    if (kind == SkillListModel::Kind::Say)
        m_words->setFocus();
    style::showProblem(m_problem, {});
}

int WhatPage::selectedStep() const
{
    return m_stepList->currentIndex().isValid() ? m_stepList->currentIndex().row() : -1;
}

void WhatPage::updateButtons()
{
    const int row = selectedStep();
    const int n = m_steps->rowCount();
    m_up->setEnabled(row > 0);
    m_down->setEnabled(row >= 0 && row < n - 1);
    m_remove->setEnabled(row >= 0);
    m_change->setEnabled(row >= 0);
}

QString WhatPage::unreachable(int placeId) const
{
    Session& s = m_wizard.session();
    const Location* l = s.houseIndex().location(placeId);
    if (!l || !l->robot)
        return tr("I cannot go there. Please choose one of the places in the list.");
    sim::PlanOptions options;
    options.radius = s.world().simRobot().radius();
    options.goalSnap = 0.3;
    const sim::Plan plan =
        s.world().planner().plan(s.world().simRobot().position(), QPointF(l->x, l->y), options);
    if (!plan.ok())
        return tr("I cannot reach the %1 from where I am: the way is blocked. Please choose another place.")
            .arg(s.houseIndex().shownLocationName(placeId));
    return {};
}

ActionPtr WhatPage::describedStep()
{
    const int row = m_skillList->currentIndex().row();
    if (row < 0) {
        style::showProblem(m_problem, tr("First pick one of the things I can do, on the left."));
        return {};
    }
    ActionPtr step;
    switch (m_skills->kindAt(row)) {
    case SkillListModel::Kind::GoToPlace: {
        const int place = m_place->currentData().toInt();
        if (place == 0) {
            style::showProblem(m_problem, tr("Please choose where I should go."));
            return {};
        }
        if (const QString why = unreachable(place); !why.isEmpty()) {
            style::showProblem(m_problem, why);
            return {};
        }
        step = makeMoveTo(place);
        break;
    }
    case SkillListModel::Kind::ComeToMe:
        step = makeGoToPerson();
        break;
    case SkillListModel::Kind::Say: {
        // Kept exactly as typed: the words are the person's own.
        const QString words = m_words->text();
        if (words.trimmed().isEmpty()) {
            style::showProblem(m_problem, tr("Please type the words I should say."));
            m_words->setFocus();
            return {};
        }
        if (words.size() > plaintext::kMaxWords) {
            style::showProblem(m_problem,
                               tr("Those words are too long for me to say (%1 letters). Please use at "
                                  "most %2 letters.")
                                   .arg(words.size())
                                   .arg(plaintext::kMaxWords));
            m_words->setFocus();
            return {};
        }
        if (plaintext::hasUnshowable(words, true)) {
            style::showProblem(m_problem, tr("The words have a character I cannot say (such as a control "
                                             "character). Please type them again."));
            m_words->setFocus();
            return {};
        }
        step = makeSay(words);
        m_words->setText(QString()); // also forgets the field's own undo, so Ctrl+Z undoes the step
        break;
    }
    case SkillListModel::Kind::Tray:
        step = makeTray(m_trayUp->isChecked());
        break;
    case SkillListModel::Kind::Wait:
        step = makeWait(m_waitMinutes->value() * kMinute);
        break;
    case SkillListModel::Kind::Bring:
    case SkillListModel::Kind::Take:
    case SkillListModel::Kind::Serve: {
        const auto kind = m_skills->kindAt(row);
        if (m_fetch->object() == 0) {
            style::showProblem(m_problem, tr("Please choose which thing I should fetch or carry."));
            return {};
        }
        const int place = kind == SkillListModel::Kind::Bring ? 0 : m_fetch->place();
        if (kind != SkillListModel::Kind::Bring) {
            if (place == 0) {
                style::showProblem(m_problem, tr("Please choose where I should take it."));
                return {};
            }
            if (const QString why = unreachable(place); !why.isEmpty()) {
                style::showProblem(m_problem, why);
                return {};
            }
        }
        step = makePlanned(FetchDetails::actionKind(kind), m_wizard.session().houseIndex(), m_fetch->object(),
                           place);
        break;
    }
    case SkillListModel::Kind::Skill:
        step = makeSkill(m_skills->skillAt(row));
        break;
    }
    style::showProblem(m_problem, {});
    return step;
}

bool WhatPage::learnIt()
{
    const ActionPtr step = describedStep();
    if (!step)
        return false;
    m_wizard.draft().addStep(step);
    m_learning = true;
    m_stepList->setCurrentIndex(m_steps->index(m_steps->rowCount() - 1));
    m_learning = false;
    return true;
}

bool WhatPage::changeIt()
{
    const int row = selectedStep();
    if (row < 0) {
        style::showProblem(m_problem, tr("First choose the step to change in the list below."));
        return false;
    }
    const ActionPtr step = describedStep();
    if (!step)
        return false;
    m_wizard.draft().replaceStep(row, step);
    m_learning = true;
    m_stepList->setCurrentIndex(m_steps->index(row));
    m_learning = false;
    return true;
}

void WhatPage::loadStep(int row)
{
    const Draft& d = m_wizard.draft().draft();
    if (row < 0 || row >= d.steps.size())
        return;
    const ActionPtr a = d.steps.at(row);
    const QJsonObject json = a->toJson();
    const QString kind = a->kind();
    auto pick = [this](SkillListModel::Kind k, const QString& name = {}) {
        const int r = m_skills->rowOf(k, name);
        if (r >= 0)
            m_skillList->setCurrentIndex(m_skills->index(r));
    };
    if (kind == QLatin1String("move_to")) {
        pick(SkillListModel::Kind::GoToPlace);
        const int i = m_place->findData(json.value(QStringLiteral("place")).toInt());
        if (i >= 0)
            m_place->setCurrentIndex(i);
    } else if (kind == QLatin1String("go_to_person")) {
        pick(SkillListModel::Kind::ComeToMe);
    } else if (kind == QLatin1String("say")) {
        pick(SkillListModel::Kind::Say);
        m_words->setText(sayText(a));
    } else if (kind == QLatin1String("tray")) {
        pick(SkillListModel::Kind::Tray);
        (json.value(QStringLiteral("position")).toString() == QLatin1String("down") ? m_trayDown : m_trayUp)
            ->setChecked(true);
    } else if (kind == QLatin1String("wait")) {
        pick(SkillListModel::Kind::Wait);
        if (auto w = parseDuration(json.value(QStringLiteral("for")), QStringLiteral("for")))
            m_waitMinutes->setValue(int(std::max<Millis>(1, *w / kMinute)));
    } else if (kind == QLatin1String("skill")) {
        pick(SkillListModel::Kind::Skill, json.value(QStringLiteral("skill")).toString());
    } else if (auto fetch = m_fetch->load(a)) {
        pick(*fetch);
        m_fetch->load(a); // picking showed the kind's fields afresh: the step's choices again
    }
    m_stepList->setFocus(); // the list keeps the keyboard: the details only show the step
}

void WhatPage::placePicked(int placeId)
{
    const int i = m_place->findData(placeId);
    if (placeId == 0 || i < 0) {
        style::showProblem(m_problem, tr("That is not a place I can go to. Please click nearer to a place "
                                         "(a chair, the sofa, a doorway) or choose one from the list."));
        return;
    }
    m_skillList->setCurrentIndex(m_skills->index(m_skills->rowOf(SkillListModel::Kind::GoToPlace)));
    m_place->setCurrentIndex(i);
    style::showProblem(m_problem, {});
}

bool WhatPage::validatePage()
{
    // Words typed but not learnt yet: learn them rather than lose them.
    const int row = m_skillList->currentIndex().row();
    // (Not the words of a step shown to be changed: those are learnt already.)
    const int step = selectedStep();
    const bool shown = step >= 0 && step < m_wizard.draft().draft().steps.size() &&
                       sayText(m_wizard.draft().draft().steps.at(step)) == m_words->text();
    if (row >= 0 && m_skills->kindAt(row) == SkillListModel::Kind::Say &&
        !m_words->text().trimmed().isEmpty() && !shown)
        learnIt();
    if (m_wizard.draft().draft().steps.isEmpty()) {
        style::showProblem(m_problem, tr("Teach me at least one thing to do: pick it, fill in the details, "
                                         "then press “Learn it”."));
        return false;
    }
    style::showProblem(m_problem, {});
    return true;
}

int WhatPage::nextId() const
{
    return TeachWizard::When;
}

} // namespace ts::gui
