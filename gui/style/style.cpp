#include "gui/style/style.h"

#include <QApplication>
#include <QCoreApplication>
#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QScreen>
#include <QSpinBox>
#include <cstdlib>

namespace ts::gui::style {

namespace {
double g_scale = 1.0;
QSize g_screenRoom; // empty: the real screen's

QString sheet()
{
    const int target = kMinTarget;
    return QStringLiteral(
               "QPushButton, QToolButton, QComboBox, QLineEdit, QSpinBox, QTimeEdit { min-height: %1px; }"
               "QPushButton { padding: 4px 14px; }"
               "QPushButton[primary=\"true\"] { background: #1b6e2a; color: white; font-weight: bold;"
               "  border: 2px solid #0d3d16; border-radius: 6px; padding: 6px 18px; }"
               "QPushButton[primary=\"true\"]:focus { border: 3px solid #ffbf00; }"
               "QPushButton[primary=\"true\"]:disabled { background: #9bb59f; }"
               "QRadioButton, QCheckBox { min-height: %2px; spacing: 10px; }"
               "QRadioButton::indicator, QCheckBox::indicator { width: 22px; height: 22px; }"
               "QTableView::indicator { width: 26px; height: 26px; }"
               "QSpinBox { min-width: 90px; }"
               "QLabel[role=\"heading\"] { font-weight: bold; }"
               "QLabel[role=\"problem\"] { color: #a00000; font-weight: bold; }"
               "QLabel[role=\"note\"] { color: #303030; }"
               "*:focus { outline: 2px solid #ffbf00; }")
        .arg(target)
        .arg(target - 10);
}
} // namespace

void apply(QApplication& app, double scale)
{
    g_scale = scale;
    QFont f = app.font();
    f.setPointSizeF(kBasePoint * scale);
    app.setFont(f);
    QPalette p = app.palette();
    p.setColor(QPalette::Window, QColor(0xf4, 0xf4, 0xf0));
    p.setColor(QPalette::WindowText, Qt::black);
    p.setColor(QPalette::Base, Qt::white);
    p.setColor(QPalette::AlternateBase, QColor(0xe8, 0xee, 0xf4));
    p.setColor(QPalette::Text, Qt::black);
    p.setColor(QPalette::Button, QColor(0xe0, 0xe0, 0xe0));
    p.setColor(QPalette::ButtonText, Qt::black);
    p.setColor(QPalette::Highlight, QColor(0x00, 0x4f, 0x9e));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::ToolTipBase, QColor(0xff, 0xff, 0xdc));
    p.setColor(QPalette::ToolTipText, Qt::black);
    // setColor(role) sets every group: give the disabled one its own, so what cannot be used looks it
    // (grey text, still readable: 4.5:1 on the lighter button).
    const QColor greyText(0x6b, 0x6b, 0x6b);
    for (QPalette::ColorRole r : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, r, greyText);
    p.setColor(QPalette::Disabled, QPalette::Button, QColor(0xee, 0xee, 0xec));
    app.setPalette(p);
    app.setStyleSheet(sheet());
}

double scale()
{
    return g_scale;
}

double zoom(QApplication& app, int steps)
{
    const double next = std::clamp(g_scale + 0.125 * steps, 0.75, 2.0);
    apply(app, next);
    return next;
}

QSize screenRoom(const QWidget* w)
{
    if (!g_screenRoom.isEmpty())
        return g_screenRoom;
    if (const QScreen* s = w ? w->screen() : nullptr)
        return s->availableGeometry().size();
    return {1366, 768};
}

void setScreenRoom(QSize size)
{
    g_screenRoom = size;
}

QString onTwoLines(const QString& name)
{
    const int middle = int(name.size()) / 2;
    int best = -1;
    for (int i = 0; i < name.size(); ++i)
        if (name[i] == QLatin1Char(' ') && (best < 0 || std::abs(i - middle) < std::abs(best - middle)))
            best = i;
    if (best < 0)
        return name;
    QString two = name;
    two[best] = QLatin1Char('\n');
    return two;
}

QLabel* heading(const QString& text, QWidget* parent)
{
    auto* l = new QLabel(text, parent);
    l->setProperty("role", QStringLiteral("heading"));
    l->setTextFormat(Qt::PlainText); // texts here may hold the person's own words: never markup
    l->setWordWrap(true);
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * 1.25);
    f.setBold(true);
    l->setFont(f);
    return l;
}

QLabel* note(const QString& text, QWidget* parent)
{
    auto* l = new QLabel(text, parent);
    l->setProperty("role", QStringLiteral("note"));
    l->setTextFormat(Qt::PlainText);
    l->setWordWrap(true);
    return l;
}

QLabel* problemLabel(QWidget* parent)
{
    auto* l = new QLabel(parent);
    l->setProperty("role", QStringLiteral("problem"));
    l->setTextFormat(Qt::PlainText);
    l->setWordWrap(true);
    l->setObjectName(QStringLiteral("problem"));
    l->hide();
    return l;
}

void showProblem(QLabel* label, const QString& text)
{
    label->setText(text);
    label->setVisible(!text.isEmpty());
}

QPushButton* bigButton(const QString& text, QWidget* parent, bool primary)
{
    auto* b = new QPushButton(text, parent);
    b->setMinimumHeight(kMinTarget);
    if (primary)
        b->setProperty("primary", true);
    return b;
}

void minutesSuffix(QSpinBox* spin)
{
    // "1 minutes", "1 Minuten" (issue 12, item 10): the word follows the number. The window's seven
    // languages all say the one form for 1 and the other for more (0 shows the special text).
    auto update = [spin](int n) {
        spin->setSuffix(n == 1 ? QCoreApplication::translate("ts::gui::style", " minute")
                               : QCoreApplication::translate("ts::gui::style", " minutes"));
    };
    QObject::connect(spin, &QSpinBox::valueChanged, spin, update);
    update(spin->value());
}

} // namespace ts::gui::style
