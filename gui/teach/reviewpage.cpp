#include "gui/teach/reviewpage.h"

#include "core/behaviour/houseindex.h"
#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/draftwarnings.h"
#include "gui/teach/enterkey.h"
#include "gui/teach/fieldkeys.h"
#include "gui/teach/planpreview.h"
#include "gui/teach/teachwizard.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace ts::gui {

ReviewPage::ReviewPage(TeachWizard& wizard) : QWizardPage(&wizard), m_wizard(wizard)
{
    setObjectName(QStringLiteral("reviewPage"));
    setTitle(tr("Is this right?"));
    setSubTitle(tr("This is what you have taught me. Press “Back” to change something, or "
                   "“Make me do this from now on” when you are happy with it."));
    setFinalPage(true);

    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("summary"));
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::PlainText); // the person's words, shown as typed (issue 12, item 9)
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setFrameShape(QFrame::StyledPanel);
    m_summary->setMargin(14);
    m_summary->setAutoFillBackground(true);
    m_summary->setStyleSheet(QStringLiteral("QLabel#summary { background: white; }"));
    QFont f = m_summary->font();
    f.setPointSizeF(f.pointSizeF() * 1.15);
    m_summary->setFont(f);

    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("nameEdit"));
    m_name->setToolTip(tr("The name I show in the list of things I have been taught"));
    registerField(QString::fromLatin1(field::kName), m_name);
    auto* nameRow = new QFormLayout;
    nameRow->addRow(tr("&Call it:"), m_name);

    m_technicalSwitch = new QCheckBox(tr("Show the &technical details"), this);
    m_technicalSwitch->setObjectName(QStringLiteral("technicalSwitch"));
    m_technicalSwitch->setToolTip(
        tr("For installers: the behaviours, memory flags and database queries I will use"));
    m_technical = new QPlainTextEdit(this);
    m_technical->setObjectName(QStringLiteral("technicalText"));
    m_technical->setReadOnly(true);
    m_technical->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    QFont mono(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::Monospace);
    mono.setPointSizeF(m_technical->font().pointSizeF() * 0.8);
    m_technical->setFont(mono);
    m_technical->hide();
    m_problem = style::problemLabel(this);
    m_warnings = style::note(QString(), this);
    m_warnings->setObjectName(QStringLiteral("warnings"));
    m_warnings->setProperty("role", QStringLiteral("problem"));
    m_warnings->hide();

    auto* l = new QVBoxLayout(this);
    l->addWidget(style::note(tr("What you have taught me:"), this));
    l->addWidget(m_summary);
    l->addWidget(m_warnings);
    l->addLayout(nameRow);
    l->addWidget(m_problem);
    l->addWidget(m_technicalSwitch);
    l->addWidget(m_technical, 1);
    l->addStretch();

    undoPassesThrough(m_name);
    connect(m_technicalSwitch, &QCheckBox::toggled, this, &ReviewPage::updateTechnical);
    connect(m_name, &QLineEdit::textEdited, this, [this](const QString& t) { m_wizard.draft().setName(t); });
    connect(&wizard.draft(), &DraftEdit::changed, this, [this] {
        if (m_name->text() != m_wizard.draft().draft().name && !m_wizard.draft().draft().name.isEmpty())
            m_name->setText(m_wizard.draft().draft().name);
    });
}

QString ReviewPage::summary() const
{
    return m_summary->text();
}

void ReviewPage::initializePage()
{
    style::showProblem(m_problem, {});
    const Draft& d = m_wizard.draft().draft();
    HouseIndex& house = m_wizard.session().houseIndex();
    QStringList sentences;
    if (d.onlyWhenAsked) {
        QStringList steps;
        for (const ActionPtr& a : d.steps)
            steps << stepText(a, house);
        sentences << tr("When you tell me: %1.").arg(steps.join(tr(", then ")));
    } else if (auto spec = d.toSpec(house)) {
        sentences = m_wizard.session().behaviours().render(*spec);
    } else {
        style::showProblem(m_problem, spec.error());
    }
    sentences << PlanPreview::sentences(d, m_wizard.session()); // what a fetch would do now
    m_summary->setText(sentences.join(QLatin1Char('\n')));
    const QStringList warnings =
        d.onlyWhenAsked ? QStringList() : draftWarnings(d, house, m_wizard.session().sensors());
    m_warnings->setText(warnings.join(QLatin1Char('\n')));
    m_warnings->setVisible(!warnings.isEmpty());
    m_name->setText(d.name.isEmpty() ? d.suggestedName(house) : d.name);
    updateTechnical();
}

QString ReviewPage::technicalText() const
{
    const Draft& d = m_wizard.draft().draft();
    HouseIndex& house = m_wizard.session().houseIndex();
    QStringList out;
    if (d.onlyWhenAsked) {
        out << tr("A skill (a behaviour run by other behaviours), no preconditions.");
    } else if (auto spec = d.toSpec(house)) {
        out << tr("Template: %1, priority %2, %3")
                   .arg(templateKindName(spec->kind))
                   .arg(spec->priority)
                   .arg(spec->interruptible ? tr("interruptible") : tr("not interruptible"));
        auto conditionSql = [&](const QString& role, const ConditionPtr& c) {
            if (!c)
                return;
            out << tr("%1: %2").arg(role, c->text(house));
            out << QStringLiteral("    ") + c->sql().display();
        };
        conditionSql(tr("Trigger"), spec->trigger);
        for (const ConditionPtr& c : spec->conditions)
            conditionSql(tr("Precondition"), c);
        for (const ConditionPtr& c : spec->also)
            conditionSql(tr("Also"), c);
    }
    if (d.editingId > 0) {
        if (auto generated = m_wizard.session().behaviours().generatedBehaviours(d.editingId)) {
            out << QString() << tr("Saved now as these behaviours:");
            for (const Behaviour& b : *generated) {
                out << tr("• %1 (priority %2, %3)")
                           .arg(b.name, QString::number(b.priority),
                                b.interruptible ? tr("interruptible") : tr("not interruptible"));
                for (const ConditionPtr& c : b.preconditions)
                    out << QStringLiteral("    IF ") + c->sql().display();
                for (const ActionPtr& a : b.actions)
                    out << QStringLiteral("    DO ") + a->text(house);
            }
        }
        if (auto ub = m_wizard.session().behaviours().userBehaviour(d.editingId)) {
            QStringList sensors;
            for (int id : ub->sensorIds)
                sensors << QStringLiteral("%1 (%2)").arg(house.sensorName(id), QString::number(id));
            if (!sensors.isEmpty())
                out << tr("Memory flags (semantic sensors): %1").arg(sensors.join(QStringLiteral(", ")));
        }
    } else {
        out << QString()
            << tr("The templates also make the reset behaviours and memory flags when it is "
                  "saved; the technical view in the main window lists them.");
    }
    return out.join(QLatin1Char('\n'));
}

void ReviewPage::updateTechnical()
{
    m_technical->setVisible(m_technicalSwitch->isChecked());
    if (m_technicalSwitch->isChecked())
        m_technical->setPlainText(technicalText());
}

bool ReviewPage::validatePage()
{
    Session& s = m_wizard.session();
    Draft d = m_wizard.draft().draft();
    d.name = m_name->text().trimmed();
    if (d.name.isEmpty()) {
        // A cleared name is never silently replaced (issue 12, item 10): a changed behaviour keeps
        // the name it had; a new one is asked for.
        QString oldName;
        if (d.editingId > 0)
            if (auto old = s.behaviours().userBehaviour(d.editingId))
                oldName = old->name.trimmed();
        if (oldName.isEmpty()) {
            style::showProblem(m_problem,
                               tr("Please give it a name, so you can find it in the list (for example "
                                  "“%1”).")
                                   .arg(d.suggestedName(s.houseIndex())));
            m_name->setFocus();
            return false;
        }
        d.name = oldName;
        m_name->setText(d.name);
    }
    if (d.onlyWhenAsked) {
        auto id = s.behaviours().saveSkill(d.name, d.steps);
        if (!id) {
            style::showProblem(m_problem, id.error());
            return false;
        }
        m_wizard.setSavedId(*id);
        return true;
    }
    auto spec = d.toSpec(s.houseIndex());
    if (!spec) {
        style::showProblem(m_problem, spec.error());
        return false;
    }
    if (const QStringList problems = s.behaviours().problems(*spec); !problems.isEmpty()) {
        style::showProblem(m_problem, problems.join(QLatin1Char('\n')));
        return false;
    }
    int id = d.editingId;
    if (id > 0) {
        if (Status st = s.behaviours().update(id, *spec); !st) {
            style::showProblem(m_problem, st.error());
            return false;
        }
    } else {
        auto created = s.behaviours().create(*spec);
        if (!created) {
            style::showProblem(m_problem, created.error());
            return false;
        }
        id = *created;
    }
    if (Status st = s.behaviours().setEnabled(id, true); !st) {
        style::showProblem(m_problem, st.error());
        return false;
    }
    m_wizard.setSavedId(id);
    return true;
}

} // namespace ts::gui
