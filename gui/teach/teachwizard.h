#pragma once
// TeachWizard: Teach Me (paper III-C1, Figs. 3-4). Three pages in the paper's order: WHAT the
// robot should do (it first shows what it can already do), WHEN it should do it, and a REVIEW of
// the whole behaviour in plain sentences, ending in "Make me do this from now on", which saves it
// through the templates and switches it on. Editing reopens it filled in. Every change is undoable
// (Ctrl+Z, Ctrl+Shift+Z). The wizard is not modal, so the person can point at the house.

#include "gui/teach/draftedit.h"

#include <QWizard>

namespace ts::gui {

class Session;
class WhatPage;
class WhenPage;
class ReviewPage;

class TeachWizard : public QWizard
{
    Q_OBJECT
public:
    enum PageId { What, When, Review };

    explicit TeachWizard(Session& session, QWidget* parent = nullptr);

    /// Starts a new behaviour.
    void teachNew();
    /// Opens user behaviour `id` for changing; false (with a message) when it cannot be.
    bool edit(int id);

    Session& session() { return m_session; }
    DraftEdit& draft() { return m_edit; }
    WhatPage* whatPage() const { return m_what; }
    WhenPage* whenPage() const { return m_when; }
    ReviewPage* reviewPage() const { return m_review; }
    /// The id saved by the last "Make me do this from now on" (0 before).
    int savedId() const { return m_savedId; }
    void setSavedId(int id);

    /// The house reports the place the person pointed at (0: not a place the robot can go to).
    void placePicked(int placeId);

signals:
    /// A page wants the person to point at the house; the window answers with placePicked().
    void placeWanted(bool forRobot);
    void saved(int userBehaviourId);

private:
    Session& m_session;
    DraftEdit m_edit;
    WhatPage* m_what;
    WhenPage* m_when;
    ReviewPage* m_review;
    int m_savedId = 0;
};

} // namespace ts::gui
