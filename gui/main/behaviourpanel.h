#pragma once
// BehaviourPanel: "Things I've been taught". The person's behaviours with a switch each, and
// "Change it" (the wizard, filled in), "Test it" (does it now in the house) and "Forget it" (asks
// once, then deletes the whole group the templates made).

#include <QWidget>

class QLabel;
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

signals:
    void editRequested(int userBehaviourId);
    void message(const QString& text);

private:
    void updateButtons();

    Session& m_session;
    BehaviourListModel* m_model;
    QTableView* m_view;
    QLabel* m_empty;
    QPushButton* m_edit;
    QPushButton* m_test;
    QPushButton* m_forget;
};

} // namespace ts::gui
