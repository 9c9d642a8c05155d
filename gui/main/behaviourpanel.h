#pragma once
// BehaviourPanel: "Things I've been taught". The person's behaviours with a switch each, and
// "Change it" (the wizard, filled in), "Test it" (does it now in the house) and "Forget it" (asks
// once, then deletes the whole group the templates made). Below them, what was taught "only when I
// tell you" (the taught skills, which have no conditions), each with "Do it now".

#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;
class QTableView;

namespace ts::gui {

class BehaviourListModel;
class Session;

class BehaviourPanel : public QWidget
{
    Q_OBJECT
public:
    explicit BehaviourPanel(Session& session, QWidget* parent = nullptr);

    BehaviourListModel* model() const { return m_model; }
    QTableView* view() const { return m_view; }
    int selectedId() const;
    void select(int id);

    /// Forgets the selected behaviour; `ask` shows the one question first.
    bool forgetSelected(bool ask = true);
    bool testSelected();
    /// The "Only when I tell you" behaviours (taught skills), with "Do it now".
    QListWidget* skillList() const { return m_skills; }
    /// Does the selected one of them now; false (with a message) when none is selected.
    bool doSkillNow();

signals:
    void editRequested(int userBehaviourId);
    void message(const QString& text);

private:
    void updateButtons();
    void fillSkills();

    Session& m_session;
    BehaviourListModel* m_model;
    QTableView* m_view;
    QLabel* m_empty;
    QPushButton* m_edit;
    QPushButton* m_test;
    QPushButton* m_forget;
    QLabel* m_skillsLabel;
    QListWidget* m_skills;
    QPushButton* m_doNow;
};

} // namespace ts::gui
