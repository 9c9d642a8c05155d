#pragma once
// onEnter: makes Enter in a field do `f` ("Learn it") and stop there, instead of also pressing the
// wizard's default button and leaving the page before the person has seen what was learnt.

#include <QEvent>
#include <QKeyEvent>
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

inline void onEnter(QObject* field, std::function<void()> f)
{
    field->installEventFilter(new EnterFilter(field, std::move(f)));
}

} // namespace ts::gui
