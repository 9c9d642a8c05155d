#include "gui/teach/whenpage.h"

#include "gui/models/draftlistmodels.h"
#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/doingpanel.h"
#include "gui/teach/draftwarnings.h"
#include "gui/teach/fieldkeys.h"
#include "gui/teach/housepanel.h"
#include "gui/teach/pagebody.h"
#include "gui/teach/placepanel.h"
#include "gui/teach/teachwizard.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QRadioButton>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace ts::gui {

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
    // Each button's id is its Category, whatever its place in the column.
    const struct
    {
        Category category;
        QString text;
        QString hint;
    } categories[] = {
        {House, tr("When something &happens in the house"),
         tr("A door opens, the TV is on, the doorbell rings …")},
        {Doing, tr("When I am &doing something"),
         tr("Something you have shown me in “Show Me”, like preparing food")},
        {Place, tr("When you or I are in a &place"), tr("Where you are, or where I am")},
        {Diary, tr("At a &time or on a day"), tr("Like a diary: a time, some days, or a part of the day")},
        {Asked, tr("&Only when I tell you"),
         tr("I learn it as a new skill and do it when you ask, or as part of "
            "something else you teach me")},
    };
    for (const auto& c : categories) {
        auto* b = new QRadioButton(c.text, categoryBox);
        b->setObjectName(QStringLiteral("category%1").arg(int(c.category)));
        b->setToolTip(c.hint);
        m_categories->addButton(b, int(c.category));
        cl->addWidget(b);
    }
    m_categories->button(House)->setChecked(true);

    m_panels = new QStackedWidget(this);
    m_panels->setObjectName(QStringLiteral("whenDetails"));
    // Made in the categories' order, the order Tab goes through them.
    auto* house = new HousePanel(wizard.session(), m_panels);
    auto* doing = new DoingPanel(wizard.session(), m_panels);
    m_place = new PlacePanel(wizard.session(), m_panels);
    m_diary = new DiaryPanel(m_panels);
    m_panelOf = {{House, house}, {Doing, doing}, {Place, m_place}, {Diary, m_diary}};
    for (WhenPanel* p : m_panelOf) {
        m_panels->addWidget(p);
        connect(p, &WhenPanel::learnWanted, this, &WhenPage::learnIt);
    }
    connect(m_place, &PlacePanel::placeWanted, &wizard, &TeachWizard::placeWanted);
    registerField(QString::fromLatin1(field::kTime), m_diary->timeEdit());
    m_askedNote = style::note(tr("I will not do it by myself. I will keep it in my list of things I can "
                                 "do, so you can use it in other things you teach me, and you can "
                                 "ask me to do it with “Test it” in the main window."),
                              m_panels);
    m_panels->addWidget(m_askedNote);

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
    connect(m_categories, &QButtonGroup::idClicked, this, [this](int id) {
        choose(Category(id));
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
        const QStringList warnings =
            draftWarnings(d, m_wizard.session().houseIndex(), m_wizard.session().sensors());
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

void WhenPage::choose(Category c)
{
    m_categories->button(c)->setChecked(true);
    m_panels->setCurrentWidget(c == Asked ? m_askedNote : m_panelOf.value(c));
}

WhenPage::Category WhenPage::category() const
{
    return Category(std::max(0, m_categories->checkedId()));
}

void WhenPage::initializePage()
{
    for (WhenPanel* p : m_panelOf)
        p->refill();
    style::showProblem(m_problem, {});
    if (m_wizard.draft().draft().onlyWhenAsked) {
        choose(Asked);
    } else if (!m_wizard.draft().draft().conditions.isEmpty() && !m_conditionList->currentIndex().isValid()) {
        // Changing a behaviour: its own first condition is shown, ready to be changed.
        m_conditionList->setCurrentIndex(m_conditions->index(0));
    }
}

Result<DraftCondition> WhenPage::describedCondition() const
{
    return m_panelOf.value(category())->condition();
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
        style::showProblem(m_problem,
                           tr("A reminder at a time of day cannot be combined with other conditions yet. "
                              "Remove the others first, or teach it separately."));
        return false;
    }
    if (d.hasDiary()) {
        style::showProblem(m_problem,
                           tr("A reminder at a time of day cannot be combined with other conditions yet."));
        return false;
    }
    m_wizard.draft().addCondition(condition);
    m_or->setChecked(false);
    style::showProblem(m_problem, {});
    return true;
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
    style::showProblem(m_problem, {});
    for (auto it = m_panelOf.cbegin(); it != m_panelOf.cend(); ++it) {
        if (it.value()->load(c)) {
            choose(it.key());
            return;
        }
    }
}

void WhenPage::placePicked(int placeId)
{
    if (!m_place->pick(placeId)) {
        style::showProblem(m_problem, tr("That is not one of the places I know. Please click nearer to a "
                                         "place or choose one from the list."));
        return;
    }
    choose(Place);
    style::showProblem(m_problem, {});
}

bool WhenPage::validatePage()
{
    const Draft& d = m_wizard.draft().draft();
    if (d.conditions.isEmpty() && !d.onlyWhenAsked) {
        // Details filled in but "Learn it" not pressed: learn them rather than refuse.
        if (category() == Asked ||
            (category() == Diary && !m_diary->timeEdit()->text().trimmed().isEmpty())) {
            if (!learnIt())
                return false;
        } else {
            style::showProblem(m_problem,
                               tr("Tell me when I should do it: choose, fill in the details and press "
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
