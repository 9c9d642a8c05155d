#pragma once
// WhyDialog: "Why didn't it do it?" The person chooses one of their behaviours and a time; the dialog
// lists that behaviour's conditions as they were then, each with a tick or a cross, and the verdict
// ("At 12:00 it did not run because: the person was not in the Living Room."). Answers come from
// core's Explainer, which rebuilds the house at that time from the sensor log.

#include "core/util/timeutil.h"

#include <QDialog>

class QComboBox;
class QDateTimeEdit;
class QLabel;
class QListWidget;

namespace ts::gui {

class Session;

class WhyDialog : public QDialog
{
    Q_OBJECT
public:
    explicit WhyDialog(Session& session, QWidget* parent = nullptr);

    /// Chooses user behaviour `id` (the first when 0 or unknown) and house time `at`, and explains.
    void ask(int userBehaviourId, Millis at);
    void explain();

    QListWidget* checks() const { return m_checks; }
    QLabel* verdict() const { return m_verdict; }

private:
    void fillBehaviours();

    Session& m_session;
    QComboBox* m_behaviour;
    QDateTimeEdit* m_time;
    QListWidget* m_checks;
    QLabel* m_verdict;
};

} // namespace ts::gui
