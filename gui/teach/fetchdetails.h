#pragma once
// FetchDetails: the WHAT page's details for fetching and carrying (issue 15): which of the house's
// objects ("Bring me …"), and for "Take … to …" and "Carry … to the table" where to. The choices are
// the house's objects by name and its places by their labels, as the rest of the wizard shows them;
// "Carry … to the table" offers the places at a table. It also says which of these the robot can be
// taught at all: only those the house's objects and planning domains allow.

#include "core/behaviour/action.h"
#include "gui/models/skilllistmodel.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QLabel;

namespace ts::gui {

class Session;

class FetchDetails : public QWidget
{
    Q_OBJECT
public:
    using Kind = SkillListModel::Kind;

    FetchDetails(Session& session, QWidget* parent = nullptr);

    /// Bring, Take and Serve as far as the house has objects and its domains have the task.
    static QList<Kind> offered(Session& session);
    /// The action kind of Bring, Take, Serve ("bring" ...).
    static QString actionKind(Kind kind);

    /// Re-reads the objects and places (keeping what is chosen).
    void fill();
    /// Shows the fields `kind` needs.
    void showKind(Kind kind);
    int object() const;
    int place() const;
    /// Shows the object and place of a planned step; the kind it is, or nullopt for another step.
    std::optional<Kind> load(const ActionPtr& step);

    QComboBox* objectCombo() const { return m_object; }
    QComboBox* placeCombo() const { return m_place; }

private:
    Session& m_session;
    Kind m_kind = Kind::Bring;
    QLabel* m_objectLabel;
    QComboBox* m_object;
    QLabel* m_placeLabel;
    QComboBox* m_place;
    QLabel* m_note;
};

} // namespace ts::gui
