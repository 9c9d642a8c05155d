#pragma once
// PlacePanel: "When you or I are in a place": who (you, or I the robot; the list holds a Who as its
// data), where (the rooms and the places each can be at, by the names a carer reads, their location ids
// as the data), chosen from the list or by pointing at the house, and "for more than" a while.

#include "gui/teach/whenpanel.h"

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace ts::gui {

class Session;

class PlacePanel : public WhenPanel
{
    Q_OBJECT
public:
    enum class Who { You, Robot };

    PlacePanel(Session& session, QWidget* parent);

    Result<DraftCondition> condition() const override;
    bool load(const DraftCondition& c) override;
    void refill() override;
    /// Chooses the place the person pointed at; false, and nothing changed, when it is not in the list.
    bool pick(int placeId);

signals:
    /// The person wants to point at the house ("Show me on the house"), for a place of the robot's or theirs.
    void placeWanted(bool forRobot);

private:
    Who who() const;

    Session& m_session;
    QComboBox* m_who;
    QComboBox* m_where;
    QCheckBox* m_placeFor;
    QSpinBox* m_placeForAmount;
    QComboBox* m_placeForUnit;
};

} // namespace ts::gui
