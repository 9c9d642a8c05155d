#pragma once
// ConfidenceBar: one activity's live confidence as a bar with its percentage, as the paper's Fig. 6:
// green above 50 % (the activity is recognised), grey at or below. Painted, so it looks the same on
// every platform style; the percentage is also its accessible text.

#include <QWidget>

namespace ts::gui {

class ConfidenceBar : public QWidget
{
    Q_OBJECT
public:
    explicit ConfidenceBar(QWidget* parent = nullptr);

    /// 0..1; hasModel false shows "not learnt yet" instead of a figure.
    void setConfidence(double value, bool hasModel = true);
    double confidence() const { return m_value; }
    bool isRecognised() const { return m_hasModel && m_value > 0.5; }

    static QColor green();
    static QColor grey();

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double m_value = 0;
    bool m_hasModel = false;
};

} // namespace ts::gui
