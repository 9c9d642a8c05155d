#pragma once
// ReviewPage: the whole behaviour in plain sentences (BehaviourService::render), a name for it, and
// "Make me do this from now on", which saves it through the templates and switches it on (or, for
// "only when I tell you", saves it as a skill). "Back" edits it. A "technical details" switch shows
// what the templates make of it: the generated behaviours, semantic sensors and SQL.

#include <QWizardPage>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace ts::gui {

class TeachWizard;

class ReviewPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit ReviewPage(TeachWizard& wizard);

    void initializePage() override;
    bool validatePage() override;
    int nextId() const override { return -1; }

    /// The sentences shown (for tests and screenshots).
    QString summary() const;

private:
    void updateTechnical();
    QString technicalText() const;

    TeachWizard& m_wizard;
    QLabel* m_summary;
    QLineEdit* m_name;
    QCheckBox* m_technicalSwitch;
    QPlainTextEdit* m_technical;
    QLabel* m_warnings;
    QLabel* m_problem;
};

} // namespace ts::gui
