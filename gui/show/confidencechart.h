#pragma once
// ConfidenceChart: the confidence of each learnt activity over the last minutes, one line each, with
// the 50 % line drawn across: above it the activity is recognised. Painted with QPainter.

#include "core/util/timeutil.h"

#include <QWidget>
#include <vector>

namespace ts::gui {

class ConfidenceChart : public QWidget
{
    Q_OBJECT
public:
    struct Series
    {
        QString name;
        std::vector<std::pair<Millis, double>> points;
    };

    explicit ConfidenceChart(QWidget* parent = nullptr);

    /// The lines to draw and the time at the right edge; `window` is how far back the chart looks.
    void setSeries(QList<Series> series, Millis now, Millis window);
    const QList<Series>& series() const { return m_series; }

    QSize sizeHint() const override { return {420, 220}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QList<Series> m_series;
    Millis m_now = 0;
    Millis m_window = 5 * kMinute;
};

} // namespace ts::gui
