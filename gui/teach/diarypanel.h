#pragma once
// DiaryPanel: "At a time or on a day", like a diary: a reminder at a time (on some days, said again
// after a while unless answered), after or before a time, between two times, a part of the day, or
// only on some days. The choice's list holds a Mode as each item's data; what a mode needs (a time,
// two times, the days, "remind again") follows from the mode, never from where it is in the list.

#include "gui/teach/whenpanel.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace ts::gui {

class DiaryPanel : public WhenPanel
{
    Q_OBJECT
public:
    enum Mode {
        DiaryAt,
        DiaryAfter,
        DiaryBefore,
        DiaryBetween,
        DiaryMorning,
        DiaryAfternoon,
        DiaryEvening,
        DiaryNight,
        DiaryDays
    };

    explicit DiaryPanel(QWidget* parent);

    Result<DraftCondition> condition() const override;
    bool load(const DraftCondition& c) override;
    /// The time typed in ("at this time", "after", "between" … and).
    QLineEdit* timeEdit() const { return m_time; }

private:
    Mode mode() const;
    void setMode(Mode m);
    void updateFields();
    Result<Millis> timeOf(const QLineEdit* edit) const;

    QComboBox* m_mode;
    QLineEdit* m_time;
    QLabel* m_time2Label;
    QLineEdit* m_time2;
    QWidget* m_days;
    QList<QCheckBox*> m_dayBoxes; ///< Monday (1) to Sunday (7)
    QWidget* m_repeatRow;
    QSpinBox* m_repeatMinutes;
};

} // namespace ts::gui
