#include "gui/teach/draftedit.h"

namespace ts::gui {

DraftEdit::DraftEdit(QObject* parent) : QObject(parent) {}

void DraftEdit::reset(const Draft& draft)
{
    m_undo.clear();
    set(draft);
}

void DraftEdit::set(const Draft& draft)
{
    m_draft = draft;
    emit changed();
}

void DraftEdit::apply(const Draft& next, const QString& what)
{
    if (next == m_draft)
        return;
    m_undo.push(new DraftCommand(*this, m_draft, next, what));
}

void DraftEdit::addStep(const ActionPtr& step)
{
    Draft d = m_draft;
    d.steps.append(step);
    apply(d, tr("learn a step"));
}

void DraftEdit::removeStep(int row)
{
    if (row < 0 || row >= m_draft.steps.size())
        return;
    Draft d = m_draft;
    d.steps.removeAt(row);
    apply(d, tr("remove a step"));
}

void DraftEdit::moveStep(int row, int by)
{
    const int to = row + by;
    if (row < 0 || row >= m_draft.steps.size() || to < 0 || to >= m_draft.steps.size())
        return;
    Draft d = m_draft;
    d.steps.move(row, to);
    apply(d, tr("move a step"));
}

void DraftEdit::addCondition(const DraftCondition& c)
{
    Draft d = m_draft;
    d.conditions.append(c);
    d.onlyWhenAsked = false;
    apply(d, tr("learn a condition"));
}

void DraftEdit::removeCondition(int row)
{
    if (row < 0 || row >= m_draft.conditions.size())
        return;
    Draft d = m_draft;
    d.conditions.removeAt(row);
    if (row == 0 && !d.conditions.isEmpty())
        d.conditions[0].orWithPrevious = false;
    apply(d, tr("remove a condition"));
}

void DraftEdit::replaceStep(int row, const ActionPtr& step)
{
    if (row < 0 || row >= m_draft.steps.size() || !step)
        return;
    Draft d = m_draft;
    d.steps[row] = step;
    apply(d, tr("change a step"));
}

void DraftEdit::replaceCondition(int row, const DraftCondition& c)
{
    if (row < 0 || row >= m_draft.conditions.size())
        return;
    Draft d = m_draft;
    DraftCondition changed = c;
    changed.orWithPrevious = row > 0 && c.orWithPrevious;
    d.conditions[row] = changed;
    apply(d, tr("change a condition"));
}

void DraftEdit::setOnlyWhenAsked(bool on)
{
    Draft d = m_draft;
    d.onlyWhenAsked = on;
    if (on)
        d.conditions.clear();
    apply(d, on ? tr("only when asked") : tr("not only when asked"));
}

void DraftEdit::setName(const QString& name)
{
    if (name == m_draft.name)
        return;
    Draft d = m_draft;
    d.name = name;
    m_undo.push(new DraftCommand(*this, m_draft, d, tr("name it"), DraftCommand::NameTyping));
}

DraftCommand::DraftCommand(DraftEdit& edit, Draft before, Draft after, const QString& text, int mergeId)
    : QUndoCommand(text), m_edit(edit), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeId(mergeId)
{
}

bool DraftCommand::mergeWith(const QUndoCommand* other)
{
    if (other->id() != m_mergeId)
        return false;
    m_after = static_cast<const DraftCommand*>(other)->m_after;
    return true;
}

} // namespace ts::gui
