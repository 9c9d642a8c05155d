#pragma once
// SettingsDialog: the few choices a person or a carer makes about the program itself. Today one:
// how long the detailed sensor log is kept (7 days, 30 days, 90 days, a year or for ever). OK saves
// the choice in the house's database and applies it at once; Cancel changes nothing.

#include <QDialog>

class QComboBox;
class QLabel;

namespace ts::gui {

class Session;

class SettingsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit SettingsDialog(Session& session, QWidget* parent = nullptr);

    void accept() override;
    /// The period chosen in the list (0: for ever).
    qint64 chosenPeriod() const;

private:
    Session& m_session;
    QComboBox* m_keep;
    QLabel* m_problem;
};

} // namespace ts::gui
