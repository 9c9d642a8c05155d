#pragma once
// ShowMePanel: "Show me" (the paper's III-C2, Figs. 6-7), a panel of the main window. The person
// types what they are doing, presses the big green "Start showing me" and does it in the house; a
// sub-activity can be started inside it (three levels at most), shown as an indented list with the
// time each level has run; the big red "I have finished" ends the innermost level. "Record what I am
// NOT doing" gathers the moments to tell activities apart from. Recordings are listed, renamed and
// deleted; "Learn it" (also started by itself after a recording) learns every activity, with a
// progress bar and "Stop learning", then says how well it recognises each activity (its check on the
// person's own recordings, learn::selfCheck); "Test me" shows the live bars. Every refusal is a plain
// sentence in the panel and changes nothing.

#include "core/learning/activitystore.h"

#include <QWidget>
#include <functional>

class QLabel;
class QLineEdit;
class QListView;
class QProgressBar;
class QScrollArea;
class QPushButton;
class QStackedWidget;
class QTreeWidget;

namespace ts::gui {

class RecordingListModel;
class ShowMe;
class TestView;

class ShowMePanel : public QWidget
{
    Q_OBJECT
public:
    explicit ShowMePanel(ShowMe& showMe, QWidget* parent = nullptr);

    /// Longest activity name accepted (a few words; longer ones are refused, not cut).
    static constexpr int kMaxName = learn::kMaxActivityName;

    /// Asked before a recording is deleted (a message box unless a test replaces it).
    std::function<bool(const QString& question)> confirm;
    /// Asked for a new name (an input box unless a test replaces it); empty: cancelled.
    std::function<QString(const QString& current)> askName;

    TestView* testView() const { return m_test; }
    bool isTesting() const;
    /// The refusal shown now (empty when none) and the last plain message.
    QString problem() const;
    QString message() const;
    RecordingListModel* recordings() const { return m_model; }

public slots:
    void showTest();
    void showRecording();

private:
    QWidget* makeShowPage();
    QWidget* makeFooter(QWidget* parent);
    void updateCheck();
    void startOrNest();
    void finish();
    void recordNegative();
    void showMore();
    void renameSelected();
    void deleteSelected();
    void learn();
    void openRules();
    void updateState();
    void updateLevels();
    void say(const QString& text);
    void refuse(const QString& text);
    int selectedRow() const;
    /// Why this name cannot be used to start (nest: inside what is being recorded); empty if it can.
    QString nameProblem(const QString& name, bool nest) const;

    ShowMe& m_showMe;
    QStackedWidget* m_pages;
    TestView* m_test;
    QLineEdit* m_name;
    QLabel* m_nameLabel;
    QLabel* m_now;
    QPushButton* m_start;
    QPushButton* m_finish;
    QPushButton* m_negative;
    QTreeWidget* m_levels;
    QLabel* m_status;
    QLabel* m_problem;
    QLabel* m_message;
    QLabel* m_checkLabel;
    QScrollArea* m_scroll;
    QListView* m_list;
    RecordingListModel* m_model;
    QPushButton* m_more;
    QPushButton* m_rename;
    QPushButton* m_delete;
    QPushButton* m_learn;
    QPushButton* m_rules;
    QPushButton* m_testButton;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
};

} // namespace ts::gui
