#pragma once
// TestView: "Test me" (the paper's Fig. 6). While the person repeats an activity, one live bar per
// activity shows how sure the robot is that it is going on, green above 50 %; "Why?" beside a bar
// shows the rules behind its answer in plain words, and a chart shows the last minutes.

#include <QHash>
#include <QWidget>

class QGridLayout;
class QLabel;
class QPushButton;

namespace ts::gui {

class ConfidenceBar;
class ConfidenceChart;
class ShowMe;

class TestView : public QWidget
{
    Q_OBJECT
public:
    explicit TestView(ShowMe& showMe, QWidget* parent = nullptr);

    /// The bar of an activity (nullptr when it has none).
    ConfidenceBar* bar(int activityId) const { return m_bars.value(activityId); }
    /// Shows the reasons for this activity's answer (what "Why?" does).
    void explain(int activityId);
    int explained() const { return m_explained; }
    ConfidenceChart* chart() const { return m_chart; }
    static constexpr int kChartMinutes = 5;

signals:
    void backRequested();

public slots:
    /// Rebuilds the rows (activities were added or removed).
    void rebuild();
    /// Updates the bars, the reasons and the chart from the recogniser (done after every batch of
    /// steps while the view is shown).
    void refresh();

private:
    ShowMe& m_showMe;
    QGridLayout* m_grid;
    QLabel* m_empty;
    QLabel* m_why;
    ConfidenceChart* m_chart;
    QHash<int, ConfidenceBar*> m_bars;
    QList<QWidget*> m_rowWidgets;
    int m_explained = 0;
};

} // namespace ts::gui
