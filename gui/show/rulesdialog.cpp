#include "gui/show/rulesdialog.h"

#include "gui/show/showme.h"
#include "gui/style/style.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QTextEdit>
#include <QVBoxLayout>

namespace ts::gui {

RulesDialog::RulesDialog(ShowMe& showMe, QWidget* parent) : QDialog(parent), m_showMe(showMe)
{
    setObjectName(QStringLiteral("rulesDialog"));
    setWindowTitle(tr("What I have learnt"));
    auto* l = new QVBoxLayout(this);
    l->addWidget(
        style::note(tr("These are the rules I use to recognise each activity. The figure in brackets is "
                       "how often the rule was right in what you showed me."),
                    this));
    m_text = new QTextEdit(this);
    m_text->setObjectName(QStringLiteral("rulesText"));
    m_text->setReadOnly(true);
    m_text->setAccessibleName(tr("The rules"));
    l->addWidget(m_text, 1);
    m_details = new QCheckBox(tr("Show the &technical details"), this);
    m_details->setObjectName(QStringLiteral("rulesDetails"));
    m_details->setToolTip(tr("Every rule set of the boosted C4.5 model, and what it learnt from"));
    l->addWidget(m_details);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    l->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_details, &QCheckBox::toggled, this, &RulesDialog::fill);
    resize(820, 600);
    fill();
}

void RulesDialog::setDetails(bool on)
{
    m_details->setChecked(on);
}

QString RulesDialog::text() const
{
    return m_text->toPlainText();
}

void RulesDialog::fill()
{
    const bool details = m_details->isChecked();
    learn::ActivityTrainer trainer(m_showMe.activities());
    QStringList out;
    for (const learn::ActivityModel& m : trainer.loadAll()) {
        const auto a = m_showMe.activities().find(m.activityId);
        if (!a)
            continue;
        out << QStringLiteral("%1").arg(a->name);
        const auto& trials = m.model.trials();
        if (trials.empty())
            continue;
        const auto& attrs = m.model.attributes();
        const QStringList& classes = m.model.classes();
        if (!details) {
            // Every rule once and the one answer when none fits: the lines "Why?" quotes.
            for (const QString& rule : m.model.readableRules())
                out << QStringLiteral("    ") + rule;
        } else {
            out << tr("    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:")
                       .arg(m.positives)
                       .arg(m.negatives)
                       .arg(trials.size());
            for (size_t t = 0; t < trials.size(); ++t) {
                out << tr("    Trial %1").arg(t + 1);
                for (const QString& rule : trials[t].describeAll(attrs, classes))
                    out << QStringLiteral("        ") + rule;
            }
        }
        out << QString();
    }
    if (out.isEmpty())
        out << tr("I have not learnt anything yet. Show me an activity, then press “Learn it”.");
    m_text->setPlainText(out.join(QLatin1Char('\n')));
}

} // namespace ts::gui
