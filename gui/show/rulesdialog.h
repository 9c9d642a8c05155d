#pragma once
// RulesDialog: what the robot has learnt, in plain words. For each learnt activity its rules, each once
// (BoostedModel::readableRules: "IF Microwave = On THEN Preparing food [80%]", then what it answers when
// none fits), the same lines "Why?" quotes; the technical details (every boosting trial, how many
// moments it learnt from) are behind a tick box.

#include <QDialog>

class QCheckBox;
class QTextEdit;

namespace ts::gui {

class ShowMe;

class RulesDialog : public QDialog
{
    Q_OBJECT
public:
    explicit RulesDialog(ShowMe& showMe, QWidget* parent = nullptr);

    /// The text shown (plain), for tests.
    QString text() const;
    void setDetails(bool on);

private:
    void fill();

    ShowMe& m_showMe;
    QTextEdit* m_text;
    QCheckBox* m_details;
};

} // namespace ts::gui
