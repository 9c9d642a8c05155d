#pragma once
// DraftEdit: the wizard's draft and its undo stack. Every change the person makes (a step learnt,
// moved or removed, a condition learnt or removed, the name) is pushed as one DraftCommand holding
// the draft before and after, so Ctrl+Z / Ctrl+Shift+Z walk back and forth through the teaching.
// The item models and pages listen to changed(); nothing else writes the draft.

#include "gui/teach/draft.h"

#include <QObject>
#include <QUndoCommand>
#include <QUndoStack>

namespace ts::gui {

class DraftEdit : public QObject
{
    Q_OBJECT
public:
    explicit DraftEdit(QObject* parent = nullptr);

    const Draft& draft() const { return m_draft; }
    QUndoStack* undoStack() { return &m_undo; }

    /// Starts over with `draft` (no undo history).
    void reset(const Draft& draft);
    /// Replaces the draft with `next` as one undoable edit named `what` (nothing when unchanged).
    void apply(const Draft& next, const QString& what);

    // The edits the pages make.
    void addStep(const ActionPtr& step);
    void removeStep(int row);
    void moveStep(int row, int by);
    void addCondition(const DraftCondition& c);
    void removeCondition(int row);
    /// Puts `step` / `c` in the place of the one at `row` (edited where it is, issue 12 item 4).
    void replaceStep(int row, const ActionPtr& step);
    void replaceCondition(int row, const DraftCondition& c);
    void setOnlyWhenAsked(bool on);
    void setName(const QString& name);

    /// Used by DraftCommand only.
    void set(const Draft& draft);

signals:
    void changed();

private:
    Draft m_draft;
    QUndoStack m_undo;
};

/// One undoable edit of the draft: the whole draft before and after (drafts are small).
class DraftCommand : public QUndoCommand
{
public:
    enum MergeId { NameTyping = 1 };
    DraftCommand(DraftEdit& edit, Draft before, Draft after, const QString& text, int mergeId = -1);

    void undo() override { m_edit.set(m_before); }
    void redo() override { m_edit.set(m_after); }
    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    DraftEdit& m_edit;
    Draft m_before, m_after;
    int m_mergeId;
};

} // namespace ts::gui
