#pragma once
// WhenPage: WHEN should the robot do it, in the paper's categories: when something happens in the
// house, when I am doing something (learnt activities), when you or I are in a place, at a time or on
// a day (the diary), or only when I tell you. "Learn it" adds the condition; several conditions must
// all hold, and "or" joins one to the one above.
//
// The page only chooses and collects: each category with details is a WhenPanel of its own
// (HousePanel, DoingPanel, PlacePanel, DiaryPanel), kept by its Category; the page shows the chosen
// one, asks it for the condition its details describe ("Learn it", "Change it"), and hands a
// condition of the draft to the panels until one shows it. The list of what is learnt so far, "or",
// and the warnings are the page's.

#include "gui/teach/diarypanel.h"
#include "gui/teach/draft.h"

#include <QMap>
#include <QWizardPage>

class QButtonGroup;
class QCheckBox;
class QLabel;
class QListView;
class QPushButton;
class QStackedWidget;

namespace ts::gui {

class TeachWizard;
class ConditionListModel;
class PlacePanel;

class WhenPage : public QWizardPage
{
    Q_OBJECT
public:
    /// The categories; each is its button's id (button "category<id>"), never its position.
    enum Category { House, Doing, Place, Diary, Asked };
    using DiaryMode = DiaryPanel::Mode;
    using enum DiaryPanel::Mode;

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
    void choose(Category c);
    Result<DraftCondition> describedCondition() const;

    TeachWizard& m_wizard;
    QButtonGroup* m_categories;
    QStackedWidget* m_panels;
    QMap<Category, WhenPanel*> m_panelOf; ///< the categories with details (all but Asked)
    QWidget* m_askedNote;
    DiaryPanel* m_diary;
    PlacePanel* m_place;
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
