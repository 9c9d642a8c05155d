#pragma once
// HousePanel: "When something happens in the house": a room (or the whole house), one of its things,
// the state it is in, and how that is timed: while it is so, the moment it happens, for more than a
// while (and again every so often), or at some time within the last while. The lists hold the ids of
// the rooms and things and the state's value as their data, so they can be sorted by the names a
// carer reads.

#include "gui/teach/whenpanel.h"

class QComboBox;
class QRadioButton;
class QSpinBox;

namespace ts::gui {

class Session;

class HousePanel : public WhenPanel
{
    Q_OBJECT
public:
    HousePanel(Session& session, QWidget* parent);

    Result<DraftCondition> condition() const override;
    bool load(const DraftCondition& c) override;
    void refill() override;

private:
    void fillSensors();
    void fillStates();
    void updateTiming();

    Session& m_session;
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
};

} // namespace ts::gui
