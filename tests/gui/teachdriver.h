#pragma once
// TeachDriver: uses the main window and Teach Me as a person would (finds widgets by name, clicks
// buttons with QTest, types into fields) and counts what that costs: every click (a button, a list
// row, a tick box; choosing from a drop-down list is two: open it, pick) and every key pressed.

#include "gui/main/mainwindow.h"
#include "gui/models/skilllistmodel.h"
#include "gui/teach/teachwizard.h"
#include "gui/teach/whenpage.h"

#include <QString>

class QAbstractButton;

namespace ts::test {

class TeachDriver
{
public:
    explicit TeachDriver(gui::MainWindow& window) : m_window(window) {}

    int clicks = 0;
    int keys = 0;
    void resetCounts() { clicks = keys = 0; }

    /// Presses "Teach me something new".
    gui::TeachWizard& openNew();
    /// Selects the behaviour in the list and presses "Change it".
    gui::TeachWizard& openEdit(int userBehaviourId);
    gui::TeachWizard& wizard() const;

    // WHAT
    void pick(gui::SkillListModel::Kind kind, const QString& skill = {});
    void goTo(const QString& place);
    void comeToMe();
    /// Types the words and presses Enter (which learns them).
    void say(const QString& words);
    void tray(bool up);
    /// "Bring me …", "Take … to …", "Carry … to the table": the object (and place) chosen, learnt.
    void bring(const QString& object);
    void take(const QString& object, const QString& place);
    void serve(const QString& object, const QString& table);
    void waitMinutes(int minutes);
    void learnStep();

    // WHEN
    void category(gui::WhenPage::Category c);
    /// House: room, thing, state; then the timing (radio name: timingWhile, timingHappens, timingFor,
    /// timingWithin) with an amount in `unit` for For / Within and "again every" minutes.
    void houseThing(const QString& room, const QString& thing, const QString& state,
                    const char* timing = "timingWhile", int amount = 0, const QString& unit = {},
                    int every = 0);
    /// Diary "at this time": the time typed, the days ticked (1 = Monday), "remind again after".
    void diaryAt(const QString& time, const QList<int>& days = {}, int repeatMinutes = 0);
    /// Diary with another mode (after, before, in the afternoon ...), and a time when it needs one.
    void diary(gui::WhenPage::DiaryMode mode, const QString& time = {});
    void place(bool robot, const QString& where, int forMinutes = 0);
    void orWithAbove();
    void learnCondition();

    /// Presses Next; returns whether the wizard moved on.
    bool next();
    /// Presses "Make me do this from now on"; returns whether the wizard closed (saved).
    bool finish();
    /// The refusal shown on the current page (empty when none).
    QString problem() const;

    // Low level, counted.
    void click(QAbstractButton* b);
    void clickNamed(const char* name);
    void type(const char* lineEditName, const QString& text);
    void choose(const char* comboName, const QString& text);
    void setSpin(const char* spinName, int value);
    void tick(const char* name, bool on = true);

    template <typename T> T* find(const char* name) const;

private:
    gui::MainWindow& m_window;
};

} // namespace ts::test
