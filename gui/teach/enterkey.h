#pragma once
// onEnter: makes Enter in a field do `f` ("Learn it") and stop there, instead of also pressing the
// wizard's default button and leaving the page before the person has seen what was learnt.

#include <QEvent>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>
#include <QObject>
#include <functional>

namespace ts::gui {

class EnterFilter : public QObject
{
public:
    EnterFilter(QObject* parent, std::function<void()> f) : QObject(parent), m_f(std::move(f)) {}

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::KeyPress) {
            const int key = static_cast<QKeyEvent*>(event)->key();
            if (key == Qt::Key_Return || key == Qt::Key_Enter) {
                m_f();
                return true;
            }
        }
        return QObject::eventFilter(watched, event);
    }

private:
    std::function<void()> m_f;
};

/// Lets Ctrl+Z / Ctrl+Shift+Z reach the wizard's undo when the field itself has nothing to undo
/// (right after "Learn it" emptied it), so undo works wherever the person is typing.
class UndoPassThrough : public QObject
{
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

inline void onEnter(QObject* field, std::function<void()> f)
{
    field->installEventFilter(new EnterFilter(field, std::move(f)));
}

inline bool UndoPassThrough::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        auto* edit = qobject_cast<QLineEdit*>(watched);
        const bool undo = key->matches(QKeySequence::Undo);
        const bool redo =
            key->matches(QKeySequence::Redo) ||
            key->keyCombination() == QKeyCombination(Qt::ControlModifier | Qt::ShiftModifier, Qt::Key_Z);
        if (edit && ((undo && !edit->isUndoAvailable()) || (redo && !edit->isRedoAvailable()))) {
            event->ignore();
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

/// Installs UndoPassThrough on a field.
inline void undoPassesThrough(QLineEdit* field)
{
    field->installEventFilter(new UndoPassThrough(field));
}

} // namespace ts::gui
