#include "teachdriver.h"

#include "gui/main/behaviourpanel.h"
#include "gui/models/behaviourlistmodel.h"
#include "gui/session/session.h"

#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableView>
#include <QTest>
#include <gtest/gtest.h>

namespace ts::test {

template <typename T> T* TeachDriver::find(const char* name) const
{
    QWidget* root = m_window.wizard() && m_window.wizard()->isVisible()
                        ? static_cast<QWidget*>(m_window.wizard())
                        : static_cast<QWidget*>(&m_window);
    // Prefer the widget on the wizard's current page.
    if (root == m_window.wizard()) {
        if (T* w = m_window.wizard()->currentPage()->findChild<T*>(QString::fromLatin1(name)))
            return w;
    }
    T* w = root->findChild<T*>(QString::fromLatin1(name));
    if (!w)
        w = m_window.findChild<T*>(QString::fromLatin1(name));
    EXPECT_NE(w, nullptr) << "no widget " << name;
    return w;
}

template QLabel* TeachDriver::find<QLabel>(const char*) const;
template QLineEdit* TeachDriver::find<QLineEdit>(const char*) const;
template QAbstractButton* TeachDriver::find<QAbstractButton>(const char*) const;
template QComboBox* TeachDriver::find<QComboBox>(const char*) const;
template QListView* TeachDriver::find<QListView>(const char*) const;

gui::TeachWizard& TeachDriver::wizard() const
{
    EXPECT_NE(m_window.wizard(), nullptr);
    return *m_window.wizard();
}

void TeachDriver::click(QAbstractButton* b)
{
    if (!b)
        return;
    EXPECT_TRUE(b->isEnabled()) << b->objectName().toStdString() << " is disabled";
    ++clicks;
    if (b->isVisible() && !qobject_cast<QRadioButton*>(b) && !qobject_cast<QCheckBox*>(b))
        QTest::mouseClick(b, Qt::LeftButton);
    else
        b->click();
}

void TeachDriver::clickNamed(const char* name)
{
    click(find<QAbstractButton>(name));
}

void TeachDriver::type(const char* name, const QString& text)
{
    QLineEdit* e = find<QLineEdit>(name);
    if (!e)
        return;
    ++clicks; // into the field
    e->setFocus();
    e->selectAll();
    QTest::keyClicks(e, text);
    keys += int(text.size());
}

void TeachDriver::choose(const char* name, const QString& text)
{
    QComboBox* c = find<QComboBox>(name);
    if (!c)
        return;
    int index = c->findText(text);
    for (int i = 0; index < 0 && i < c->count(); ++i)
        if (c->itemText(i).endsWith(text))
            index = i;
    // The lists show what a carer reads (the house's labels); a test may name a room, place or thing by
    // the house file's name.
    const HouseModel& house = m_window.session().house();
    QStringList shown;
    for (const HouseRoom& r : house.rooms)
        if (r.name == text)
            shown << house.roomLabel(r.id);
    for (const HousePlace& p : house.places)
        if (p.name == text)
            shown << house.placeLabel(p.id);
    for (const HouseSensor& s : house.sensors)
        if (s.name == text)
            shown << house.sensorLabel(s.id);
    for (const QString& label : shown)
        for (int i = 0; index < 0 && i < c->count(); ++i)
            if (c->itemText(i) == label || c->itemText(i).endsWith(label))
                index = i;
    ASSERT_GE(index, 0) << "no “" << text.toStdString() << "” in " << name;
    if (c->currentIndex() == index)
        return;  // already showing: nothing to do
    clicks += 2; // open the list, pick
    c->setCurrentIndex(index);
}

void TeachDriver::setSpin(const char* name, int value)
{
    QSpinBox* s = m_window.wizard()->currentPage()->findChild<QSpinBox*>(QString::fromLatin1(name));
    ASSERT_NE(s, nullptr) << name;
    if (s->value() == value)
        return;
    ++clicks; // into the box (the text is selected), then the digits
    keys += int(QString::number(value).size());
    s->setValue(value);
}

void TeachDriver::tick(const char* name, bool on)
{
    QAbstractButton* b = find<QAbstractButton>(name);
    if (b && b->isChecked() != on)
        click(b);
}

gui::TeachWizard& TeachDriver::openNew()
{
    clickNamed("teachMe");
    return wizard();
}

gui::TeachWizard& TeachDriver::openEdit(int id)
{
    gui::BehaviourPanel* panel = m_window.behaviourPanel();
    ++clicks; // the row
    panel->select(id);
    clickNamed("editBehaviour");
    return wizard();
}

void TeachDriver::pick(gui::SkillListModel::Kind kind, const QString& skill)
{
    QListView* list = find<QListView>("skillList");
    auto* model = static_cast<gui::SkillListModel*>(list->model());
    const int row = model->rowOf(kind, skill);
    ASSERT_GE(row, 0);
    if (list->currentIndex().row() == row)
        return;
    ++clicks;
    list->setCurrentIndex(model->index(row));
}

void TeachDriver::learnStep()
{
    clickNamed("learnStep");
}

void TeachDriver::goTo(const QString& place)
{
    pick(gui::SkillListModel::Kind::GoToPlace);
    choose("placeCombo", place);
    learnStep();
}

void TeachDriver::comeToMe()
{
    pick(gui::SkillListModel::Kind::ComeToMe);
    learnStep();
}

void TeachDriver::say(const QString& words)
{
    pick(gui::SkillListModel::Kind::Say);
    type("wordsEdit", words);
    ++keys; // Enter learns it
    QTest::keyClick(find<QLineEdit>("wordsEdit"), Qt::Key_Return);
}

void TeachDriver::tray(bool up)
{
    pick(gui::SkillListModel::Kind::Tray);
    tick(up ? "trayUp" : "trayDown");
    learnStep();
}

void TeachDriver::bring(const QString& object)
{
    pick(gui::SkillListModel::Kind::Bring);
    choose("objectCombo", object);
    learnStep();
}

void TeachDriver::take(const QString& object, const QString& place)
{
    pick(gui::SkillListModel::Kind::Take);
    choose("objectCombo", object);
    choose("fetchPlaceCombo", place);
    learnStep();
}

void TeachDriver::serve(const QString& object, const QString& table)
{
    pick(gui::SkillListModel::Kind::Serve);
    choose("objectCombo", object);
    choose("fetchPlaceCombo", table);
    learnStep();
}

void TeachDriver::waitMinutes(int minutes)
{
    pick(gui::SkillListModel::Kind::Wait);
    setSpin("waitMinutes", minutes);
    learnStep();
}

void TeachDriver::category(gui::WhenPage::Category c)
{
    QAbstractButton* b =
        find<QAbstractButton>(QStringLiteral("category%1").arg(int(c)).toLatin1().constData());
    if (b && !b->isChecked())
        click(b);
}

void TeachDriver::houseThing(const QString& room, const QString& thing, const QString& state,
                             const char* timing, int amount, const QString& unit, int every)
{
    category(gui::WhenPage::House);
    choose("roomCombo", room);
    choose("sensorCombo", thing);
    choose("stateCombo", state);
    tick(timing);
    const QString t = QString::fromLatin1(timing);
    if (t == QLatin1String("timingFor")) {
        setSpin("forAmount", amount);
        choose("forUnit", unit);
        setSpin("everyMinutes", every);
        tick("timingFor"); // typing the amount ticks it; keep it ticked
    } else if (t == QLatin1String("timingWithin")) {
        setSpin("withinAmount", amount);
        choose("withinUnit", unit);
    }
}

void TeachDriver::diaryAt(const QString& time, const QList<int>& days, int repeatMinutes)
{
    category(gui::WhenPage::Diary);
    choose("diaryMode", QStringLiteral("At this time (a reminder)"));
    type("timeEdit", time);
    for (int d : days)
        tick(QStringLiteral("day%1").arg(d).toLatin1().constData());
    if (repeatMinutes)
        setSpin("repeatMinutes", repeatMinutes);
}

void TeachDriver::diary(gui::WhenPage::DiaryMode mode, const QString& time)
{
    category(gui::WhenPage::Diary);
    QComboBox* c = find<QComboBox>("diaryMode");
    const int i = c->findData(QVariant::fromValue(mode)); // by what it means, wherever it is in the list
    if (c->currentIndex() != i) {
        clicks += 2;
        c->setCurrentIndex(i);
    }
    if (!time.isEmpty())
        type("timeEdit", time);
}

void TeachDriver::place(bool robot, const QString& where, int forMinutes)
{
    category(gui::WhenPage::Place);
    choose("whoCombo", robot ? QStringLiteral("I (the robot) am") : QStringLiteral("you are"));
    choose("whereCombo", where);
    if (forMinutes) {
        tick("placeFor");
        setSpin("placeForAmount", forMinutes);
        choose("placeForUnit", QStringLiteral("minutes"));
    }
}

void TeachDriver::orWithAbove()
{
    tick("orCheck");
}

void TeachDriver::learnCondition()
{
    clickNamed("learnCondition");
}

bool TeachDriver::next()
{
    const int before = wizard().currentId();
    click(wizard().button(QWizard::NextButton));
    return wizard().currentId() != before;
}

bool TeachDriver::finish()
{
    click(wizard().button(QWizard::FinishButton));
    return !wizard().isVisible();
}

QString TeachDriver::problem() const
{
    QLabel* l = m_window.wizard()->currentPage()->findChild<QLabel*>(QStringLiteral("problem"));
    return l && !l->isHidden() ? l->text() : QString();
}

} // namespace ts::test
