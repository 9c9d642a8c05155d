#pragma once
// DoingPanel: "When I am doing something": one of the activities the person has shown in Show Me (the
// list holds each activity's sensor id as its data), or a note saying how to show one when there is none.

#include "gui/teach/whenpanel.h"

class QComboBox;
class QLabel;

namespace ts::gui {

class Session;

class DoingPanel : public WhenPanel
{
    Q_OBJECT
public:
    DoingPanel(Session& session, QWidget* parent);

    Result<DraftCondition> condition() const override;
    bool load(const DraftCondition& c) override;
    void refill() override;

private:
    Session& m_session;
    QComboBox* m_activity;
    QLabel* m_noActivities;
};

} // namespace ts::gui
