#pragma once
// ThingsPanel: "Things in this room", beside the house: a choice of room (the resident's at first, or
// the whole house) and the ThingsModel list whose check boxes switch the things, for the keyboard and
// screen readers (Space switches the current row; every row reads as "Kettle: Off"). It also holds the
// "Show names on the house" switch of the house picture.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QListView;

namespace ts::gui {

class HouseWidget;
class Session;
class ThingsModel;

class ThingsPanel : public QWidget
{
    Q_OBJECT
public:
    ThingsPanel(Session& session, HouseWidget& house, QWidget* parent = nullptr);

    ThingsModel* model() const { return m_model; }
    QListView* list() const { return m_list; }
    QComboBox* rooms() const { return m_rooms; }
    QCheckBox* namesSwitch() const { return m_names; }

signals:
    void message(const QString& text);

private:
    void fillRooms(int select);

    Session& m_session;
    ThingsModel* m_model;
    QComboBox* m_rooms;
    QListView* m_list;
    QCheckBox* m_names;
};

} // namespace ts::gui
