#include "gui/teach/pagebody.h"

#include <QEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

namespace ts::gui {

namespace {

class VerticalScrollArea : public QScrollArea
{
public:
    explicit VerticalScrollArea(QWidget* parent) : QScrollArea(parent)
    {
        setObjectName(QStringLiteral("pageBody"));
        setFrameShape(QFrame::NoFrame);
        setWidgetResizable(true);
        setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }

    // As wide as the contents need (and room for the bar), as high as a few lines: the rest scrolls.
    QSize minimumSizeHint() const override
    {
        if (!widget())
            return QScrollArea::minimumSizeHint();
        const QSize inner = widget()->minimumSizeHint();
        return {inner.width() + verticalScrollBar()->sizeHint().width() + 2 * frameWidth(),
                std::min(inner.height(), 240)};
    }
    QSize sizeHint() const override
    {
        if (!widget())
            return QScrollArea::sizeHint();
        const QSize inner = widget()->sizeHint().expandedTo(widget()->minimumSizeHint());
        return {inner.width() + verticalScrollBar()->sizeHint().width() + 2 * frameWidth(),
                inner.height() + 2 * frameWidth()};
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        // The contents changed what they need (a panel shown, a language, Bigger text): tell the page.
        if (watched == widget() && event->type() == QEvent::LayoutRequest)
            updateGeometry();
        return QScrollArea::eventFilter(watched, event);
    }
};

} // namespace

QWidget* scrollingBody(QWidget* page)
{
    auto* outer = new QVBoxLayout(page);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* area = new VerticalScrollArea(page);
    auto* body = new QWidget(area);
    body->setObjectName(QStringLiteral("pageContents"));
    area->setWidget(body);
    outer->addWidget(area);
    return body;
}

} // namespace ts::gui
