#pragma once
// WhatPage: WHAT should the robot do. The robot first lists what it can already do (basic steps and
// the skills it was taught, the paper's co-learning); the person picks one, fills in its details
// (a place from the list or by pointing at the house, the words to say, tray up or down, how long
// to wait, what to bring or carry where) and presses "Learn it". The learnt steps can be moved up and
// down, removed, and changed where they are.

#include "core/behaviour/action.h"

#include <QWizardPage>

class QButtonGroup;
class QComboBox;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QStackedWidget;

namespace ts::gui {

class FetchDetails;
class TeachWizard;
class SkillListModel;
class StepListModel;

class WhatPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit WhatPage(TeachWizard& wizard);

    void initializePage() override;
    bool validatePage() override;
    int nextId() const override;

    /// Learns the step described by the details; false (with the reason shown) when they are incomplete.
    bool learnIt();
    /// Puts the step the details describe in the place of the selected step; false (with the reason).
    bool changeIt();
    void placePicked(int placeId);

private:
    void showDetails();
    /// The step the details describe; null (with the reason shown) when they are incomplete.
    ActionPtr describedStep();
    /// Shows step `row` of the draft in the details, to be changed where it is.
    void loadStep(int row);
    void fillPlaces();
    void updateButtons();
    int selectedStep() const;
    QString unreachable(int placeId) const;

    TeachWizard& m_wizard;
    SkillListModel* m_skills;
    StepListModel* m_steps;
    QListView* m_skillList;
    QStackedWidget* m_details;
    QComboBox* m_place;
    QPushButton* m_pickPlace;
    QLineEdit* m_words;
    QRadioButton* m_trayUp;
    QRadioButton* m_trayDown;
    QSpinBox* m_waitMinutes;
    QLabel* m_skillNote;
    FetchDetails* m_fetch;
    QPushButton* m_learn;
    QListView* m_stepList;
    QPushButton* m_up;
    QPushButton* m_down;
    QPushButton* m_remove;
    QPushButton* m_change;
    QLabel* m_problem;
    bool m_learning = false; ///< a step just learnt is selected, not shown again in the details
};

} // namespace ts::gui
