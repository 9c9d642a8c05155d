#include "gui/teach/whenfields.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QSpinBox>

namespace ts::gui::whenfields {

QComboBox* unitCombo(QWidget* parent, const QString& name, Millis unit)
{
    auto* c = new QComboBox(parent);
    c->setObjectName(name);
    c->addItem(QCoreApplication::translate("ts::gui::WhenPage", "seconds"), qlonglong(kSecond));
    c->addItem(QCoreApplication::translate("ts::gui::WhenPage", "minutes"), qlonglong(kMinute));
    c->addItem(QCoreApplication::translate("ts::gui::WhenPage", "hours"), qlonglong(kHour));
    c->setCurrentIndex(c->findData(qlonglong(unit)));
    return c;
}

QSpinBox* amountSpin(QWidget* parent, const QString& name, int value)
{
    auto* s = new QSpinBox(parent);
    s->setObjectName(name);
    s->setRange(0, 999);
    s->setValue(value);
    return s;
}

Result<Millis> duration(const QSpinBox* amount, const QComboBox* unit)
{
    const Millis d = Millis(amount->value()) * unit->currentData().toLongLong();
    if (d <= 0)
        return fail(QCoreApplication::translate("ts::gui::WhenPage",
                                                "How long? Please give a time longer than nothing."));
    return d;
}

void showDuration(QSpinBox* amount, QComboBox* unit, Millis d)
{
    for (int i = unit->count() - 1; i >= 0; --i) {
        const Millis u = unit->itemData(i).toLongLong();
        if (u > 0 && d % u == 0 && d / u <= amount->maximum()) {
            unit->setCurrentIndex(i);
            amount->setValue(int(d / u));
            return;
        }
    }
    choose(unit, qlonglong(kSecond));
    amount->setValue(int(std::min<Millis>(d / kSecond, amount->maximum())));
}

void choose(QComboBox* c, const QVariant& data)
{
    const int i = c->findData(data);
    if (i >= 0)
        c->setCurrentIndex(i);
}

void narrow(QComboBox* c)
{
    c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    c->setMinimumContentsLength(10);
}

} // namespace ts::gui::whenfields
