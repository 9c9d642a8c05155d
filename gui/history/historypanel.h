#pragma once
// HistoryPanel: "What I did", the robot's memory for a carer (paper III-B1). A day chooser (the day
// before / after, a date field, today in house time), a behaviour filter, and the list of what the
// robot did, when and why; beside it the picture of the house at the chosen moment and its reason in
// full sentences. "Why didn't it do it?" opens the explainer; "Export to CSV…" saves what is listed.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QPushButton;
class QTableView;

namespace ts::gui {

class HistoryModel;
class Session;
class WhyDialog;

class HistoryPanel : public QWidget
{
    Q_OBJECT
public:
    explicit HistoryPanel(Session& session, QWidget* parent = nullptr);

    HistoryModel* model() const { return m_model; }
    QTableView* view() const { return m_view; }
    /// Shows the day that contains house time t.
    void showDay(Millis t);
    Millis day() const;
    /// Shows only user behaviour `id` (0: all).
    void setBehaviour(int id);
    /// Writes the listed rows to `path`; a plain reason when it cannot.
    Status exportTo(const QString& path);
    /// Opens "Why didn't it do it?" for the selected row's behaviour and time (or now).
    WhyDialog* openWhy();
    /// The picture shown for the selected entry (null pixmap when none).
    QLabel* pictureLabel() const { return m_picture; }
    QLabel* reasonLabel() const { return m_reason; }

signals:
    void message(const QString& text);

protected:
    void showEvent(QShowEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void fillBehaviours();
    void onDateChanged();
    void showSelected();
    void showPicture();
    void exportClicked();

    Session& m_session;
    HistoryModel* m_model;
    QDateEdit* m_date;
    QPushButton* m_before;
    QPushButton* m_after;
    QPushButton* m_today;
    QComboBox* m_behaviour;
    QCheckBox* m_helpers;
    QTableView* m_view;
    QLabel* m_picture;
    QLabel* m_reason;
    QPushButton* m_why;
    QPushButton* m_export;
    QByteArray m_png; // the selected entry's picture
    WhyDialog* m_whyDialog = nullptr;
    bool m_followToday = true;
};

} // namespace ts::gui
