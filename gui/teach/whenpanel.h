#pragma once
// WhenPanel: the details of one kind of condition on Teach Me's "When" page (the house's things, what
// I am doing, a place, the diary). The page shows one panel at a time, beside the kinds to choose from,
// and only collects: it asks the shown panel for the condition its details describe ("Learn it",
// "Change it") and hands each panel a condition of the draft to show ("Change it" shows the
// behaviour's own condition). A panel keeps its choices' meanings as its lists' item data, never as
// their positions, and builds conditions only through core's typed builders (conditionjson.h).

#include "gui/teach/draft.h"

#include <QWidget>

namespace ts::gui {

class WhenPanel : public QWidget
{
    Q_OBJECT
public:
    using QWidget::QWidget;

    /// The condition the details describe; what is missing, in plain words, when they are incomplete.
    virtual Result<DraftCondition> condition() const = 0;
    /// Shows `c` in the details when it is a condition of this panel's kind; false, and nothing
    /// changed, when it is not.
    virtual bool load(const DraftCondition& c) = 0;
    /// Fills the lists again from the house, keeping the choices that are still there.
    virtual void refill() {}

signals:
    /// Enter in one of the panel's fields: learn the condition ("Learn it").
    void learnWanted();
};

} // namespace ts::gui
