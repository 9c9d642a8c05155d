#pragma once
// MessagesDialog: "Messages to carers", what the robot's "tell a carer" steps sent: when, to whom, what,
// which behaviour asked for it, and whether it went. It follows the running house while it is open.

#include <QDialog>

class QLabel;
class QTableView;

namespace ts::gui {

class OutboxModel;
class Session;

class MessagesDialog : public QDialog
{
    Q_OBJECT
public:
    explicit MessagesDialog(Session& session, QWidget* parent = nullptr);

    OutboxModel* model() const { return m_model; }
    QTableView* table() const { return m_table; }

private:
    void updateSummary();

    OutboxModel* m_model;
    QTableView* m_table;
    QLabel* m_summary;
};

} // namespace ts::gui
