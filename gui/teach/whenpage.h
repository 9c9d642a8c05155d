#pragma once
// WhenPage: WHEN should the robot do it, in the paper's categories: when something happens in the
// house (room, then sensor, then its state; "for more than" and "within the last"), when I am doing
// something (learnt activities), when you or I are in a place, at a time or on a day (the diary:
// time, weekdays, remind again after), or only when I tell you. "Learn it" adds the condition;
// several conditions must all hold, and "or" joins one to the one above.

#include "teach/draft.h"

#include <QWizardPage>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QStackedWidget;

namespace ts::gui {

class TeachWizard;
class ConditionListModel;

class WhenPage : public QWizardPage
{
    Q_OBJECT
public:
    enum Category { House, Doing, Place, Diary, Asked };
    enum DiaryMode { DiaryAt, DiaryAfter, DiaryBefore, DiaryBetween, DiaryMorning, DiaryAfternoon, DiaryEvening,
                     DiaryNight, DiaryDays };

    explicit WhenPage(TeachWizard& wizard);

    void initializePage() override;
    bool validatePage() override;
    int nextId() const override;

    /// Learns the condition the details describe; false (with the reason shown) when they are incomplete.
    bool learnIt();
    /// Puts the details in the place of the condition selected in the list; false (with the reason).
    bool changeIt();
    /// Shows condition `row` of the draft in the details, to be changed where it is.
    void loadCondition(int row);
    void placePicked(int placeId);
    Category category() const;

private:
    QWidget* makeHousePanel();
    QWidget* makeDoingPanel();
    QWidget* makePlacePanel();
    QWidget* makeDiaryPanel();
    void fillRooms();
    void fillSensors();
    void fillStates();
    void fillPlaces();
    void fillActivities();
    void updateDiaryFields();
    void updateTiming();
    Result<DraftCondition> describedCondition() const;
    Result<DraftCondition> houseCondition() const;
    Result<DraftCondition> placeCondition() const;
    Result<DraftCondition> diaryCondition() const;
    Result<DraftCondition> doingCondition() const;
    Result<Millis> duration(QSpinBox* amount, QComboBox* unit) const;

    TeachWizard& m_wizard;
    QButtonGroup* m_categories;
    QStackedWidget* m_panels;
    // house
    QComboBox* m_room;
    QComboBox* m_sensor;
    QComboBox* m_state;
    QRadioButton* m_while;
    QRadioButton* m_happens;
    QRadioButton* m_for;
    QRadioButton* m_within;
    QSpinBox* m_forAmount;
    QComboBox* m_forUnit;
    QSpinBox* m_everyMinutes;
    QSpinBox* m_withinAmount;
    QComboBox* m_withinUnit;
    // doing
    QComboBox* m_activity;
    QLabel* m_noActivities;
    // place
    QComboBox* m_who;
    QComboBox* m_where;
    QCheckBox* m_placeFor;
    QSpinBox* m_placeForAmount;
    QComboBox* m_placeForUnit;
    // diary
    QComboBox* m_diaryMode;
    QLineEdit* m_time;
    QLabel* m_time2Label;
    QLineEdit* m_time2;
    QWidget* m_days;
    QList<QCheckBox*> m_dayBoxes;
    QWidget* m_repeatRow;
    QSpinBox* m_repeatMinutes;
    // common
    QCheckBox* m_or;
    QPushButton* m_learn;
    ConditionListModel* m_conditions;
    QListView* m_conditionList;
    QPushButton* m_remove;
    QPushButton* m_change;
    QLabel* m_warnings;
    QLabel* m_problem;
};

} // namespace ts::gui
