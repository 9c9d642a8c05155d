// The window fits the smallest screen (issue 12 item 2): on a 1366x768 screen (fit_main.cpp), in each of
// the seven languages and at Bigger text, the main window (each of its tabs), every Teach Me page and
// category, the technical view and the dialogs are no larger than the room the screen gives a window
// (1366x740 inside a title bar), no word is cut (a label, a button or a tab narrower than its text),
// nothing scrolls sideways, and the buttons that finish a step are inside the window.
#include "gui/history/historypanel.h"
#include "gui/history/messagesdialog.h"
#include "gui/history/whydialog.h"
#include "gui/i18n/language.h"
#include "gui/main/mainwindow.h"
#include "gui/main/settingsdialog.h"
#include "gui/main/windowhost.h"
#include "gui/session/session.h"
#include "gui/show/showme.h"
#include "gui/style/style.h"
#include "gui/teach/teachwizard.h"
#include "gui/teach/whatpage.h"
#include "gui/teach/whenpage.h"
#include "support/testdb.h"

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QApplication>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QListView>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QStyleOption>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <gtest/gtest.h>

namespace ts::gui {
namespace {

const QSize kScreen(1366, 768);
const QSize kRoom(1366, 740); // a window's inside on that screen, below its title bar

// The widest chain of children (by the width their layouts need), to say what makes `top` too wide.
QString widest(const QWidget* top)
{
    QStringList chain;
    const QWidget* w = top;
    for (int depth = 0; w && depth < 12; ++depth) {
        chain << QStringLiteral("%1 %2 (%3)")
                     .arg(QString::fromLatin1(w->metaObject()->className()), w->objectName())
                     .arg(w->minimumSizeHint().width());
        const QWidget* next = nullptr;
        if (auto* area = qobject_cast<const QScrollArea*>(w)) {
            w = area->widget();
            continue;
        }
        for (const QWidget* c : w->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
            if (c->isVisibleTo(top) && !c->isWindow() &&
                (!next || c->minimumSizeHint().width() > next->minimumSizeHint().width()))
                next = c;
        w = next;
    }
    return chain.join(QStringLiteral(" > "));
}

void settle()
{
    for (int i = 0; i < 4; ++i)
        QApplication::processEvents();
}

bool insideScrollArea(const QWidget* w, const QWidget* top)
{
    for (const QWidget* p = w->parentWidget(); p && p != top; p = p->parentWidget())
        if (qobject_cast<const QScrollArea*>(p))
            return true;
    return false;
}

bool shownIn(const QWidget* w, const QWidget* top)
{
    return w->isVisibleTo(top) && w->isVisible() && w->width() > 0;
}

// What is wrong with `top` as shown now, in plain words ("Cancel: the button is cut").
QStringList problems(QWidget* top, const QString& where)
{
    QStringList out;
    const QSize size = top->size();
    if (size.width() > kRoom.width() || size.height() > kRoom.height() ||
        top->frameGeometry().width() > kScreen.width())
        out << QStringLiteral("%1 is %2x%3, larger than a 1366x768 screen has room for; widest: %4")
                   .arg(where)
                   .arg(size.width())
                   .arg(size.height())
                   .arg(widest(top));
    for (QLabel* l : top->findChildren<QLabel*>()) {
        if (!shownIn(l, top) || l->wordWrap() || l->text().trimmed().isEmpty() || !l->pixmap().isNull())
            continue;
        if (l->width() + 1 < l->minimumSizeHint().width())
            out << QStringLiteral("%1: the words “%2” are cut (%3 of %4 px)")
                       .arg(where, l->text().left(60))
                       .arg(l->width())
                       .arg(l->minimumSizeHint().width());
    }
    for (QAbstractButton* b : top->findChildren<QAbstractButton*>()) {
        if (!shownIn(b, top) || b->text().isEmpty() || qobject_cast<QTabBar*>(b->parentWidget()))
            continue;
        if (b->width() + 1 < b->minimumSizeHint().width())
            out << QStringLiteral("%1: the button “%2” is cut (%3 of %4 px)")
                       .arg(where, b->text())
                       .arg(b->width())
                       .arg(b->minimumSizeHint().width());
        const QRect r(b->mapTo(top, QPoint(0, 0)), b->size());
        if (!insideScrollArea(b, top) && !top->rect().contains(r))
            out << QStringLiteral("%1: the button “%2” is outside the window").arg(where, b->text());
    }
    for (QComboBox* c : top->findChildren<QComboBox*>()) {
        if (!shownIn(c, top) || c->currentText().isEmpty())
            continue;
        QStyleOptionComboBox opt;
        opt.initFrom(c);
        opt.editable = c->isEditable();
        const int room =
            c->style()->subControlRect(QStyle::CC_ComboBox, &opt, QStyle::SC_ComboBoxEditField, c).width();
        const int need = c->fontMetrics().horizontalAdvance(c->currentText());
        if (room + 1 < need)
            out << QStringLiteral("%1: the list's choice “%2” is cut (%3 of %4 px)")
                       .arg(where, c->currentText())
                       .arg(room)
                       .arg(need);
    }
    for (QTabBar* bar : top->findChildren<QTabBar*>()) {
        if (!shownIn(bar, top))
            continue;
        for (int i = 0; i < bar->count(); ++i) {
            const QString text = QString(bar->tabText(i)).remove(QLatin1Char('&'));
            const int need = bar->fontMetrics().size(0, text).width(); // a name may be on two lines
            if (bar->tabRect(i).width() < need + 8)
                out << QStringLiteral("%1: the tab “%2” is cut (%3 of %4 px)")
                           .arg(where, text)
                           .arg(bar->tabRect(i).width())
                           .arg(need + 8);
            if (bar->tabRect(i).height() < bar->fontMetrics().size(0, text).height())
                out << QStringLiteral("%1: the tab “%2” is cut at the top and bottom (%3 of %4 px high)")
                           .arg(where, text)
                           .arg(bar->tabRect(i).height())
                           .arg(bar->fontMetrics().size(0, text).height());
            // What the style draws: QTabBar shortens the name to its room, and a name on two lines is
            // shortened as if it were one ("What I w…") unless nothing is shortened.
            QStyleOptionTab opt;
            opt.initFrom(bar);
            opt.rect = bar->tabRect(i);
            opt.text = bar->tabText(i);
            const QRect textRect = bar->style()->subElementRect(QStyle::SE_TabBarTabText, &opt, bar);
            const QString drawn = bar->fontMetrics().elidedText(opt.text, bar->elideMode(), textRect.width(),
                                                                Qt::TextShowMnemonic);
            if (drawn != opt.text)
                out << QStringLiteral("%1: the tab “%2” is drawn as “%3”")
                           .arg(where, text, QString(drawn).remove(QLatin1Char('&')));
        }
    }
    for (QAbstractScrollArea* a : top->findChildren<QAbstractScrollArea*>()) {
        if (!shownIn(a, top) || qobject_cast<QComboBox*>(a->parentWidget()))
            continue;
        if (a->horizontalScrollBar()->isVisible())
            out << QStringLiteral("%1: %2 scrolls sideways").arg(where, a->objectName());
        auto* table = qobject_cast<QTableView*>(a);
        if (table && table->horizontalHeader()->length() > table->viewport()->width() + 1)
            out << QStringLiteral("%1: the columns of %2 are cut (%3 of %4 px)")
                       .arg(where, a->objectName())
                       .arg(table->viewport()->width())
                       .arg(table->horizontalHeader()->length());
    }
    return out;
}

struct FitTest : testing::TestWithParam<std::tuple<const char*, bool>>
{
    FitTest()
        : house(test::at("2026-12-16 09:00")), session(*house.db, *house.store, house.clock, house.house)
    {
        EXPECT_TRUE(language.set(QString::fromLatin1(std::get<0>(GetParam()))).ok());
        if (std::get<1>(GetParam()))
            style::zoom(*qApp, 1); // View > Bigger text, once
        EXPECT_TRUE(session.open().ok());
        showMe = std::make_unique<ShowMe>(session);
        host = std::make_unique<WindowHost>(session, *showMe, language, QStringLiteral("none"));
        host->show();
        settle();
        // As large as the screen has room for, with the frame (the window manager's, here 2 px a side).
        const int frame = host->window()->frameGeometry().width() - host->window()->width();
        host->window()->resize(kRoom.width() - frame, kRoom.height());
        settle();
    }
    ~FitTest() override
    {
        host.reset();
        if (std::get<1>(GetParam()))
            style::zoom(*qApp, -1);
        EXPECT_TRUE(language.set(QStringLiteral("en")).ok());
    }

    void expectFits(QWidget* top, const QString& where)
    {
        settle();
        const QStringList p = problems(top, where);
        EXPECT_TRUE(p.isEmpty()) << p.join(QLatin1Char('\n')).toStdString();
    }

    test::HouseFixture house;
    Session session;
    Language language;
    std::unique_ptr<ShowMe> showMe;
    std::unique_ptr<WindowHost> host;
};

TEST_P(FitTest, TheMainWindowAndEachTab)
{
    MainWindow* w = host->window();
    for (int i = 0; i < w->panels()->count(); ++i) {
        w->panels()->setCurrentIndex(i);
        expectFits(w, QStringLiteral("the window, tab %1").arg(i + 1));
    }
}

TEST_P(FitTest, EveryTeachMePageAndCategory)
{
    TeachWizard* wizard = host->window()->openTeachMe();
    wizard->show();
    expectFits(wizard, QStringLiteral("Teach Me, first page"));
    auto* skills = wizard->findChild<QListView*>(QStringLiteral("skillList"));
    ASSERT_NE(skills, nullptr);
    for (int r = 0; r < skills->model()->rowCount(); ++r) {
        skills->setCurrentIndex(skills->model()->index(r, 0));
        expectFits(wizard, QStringLiteral("Teach Me, step %1").arg(r + 1));
    }
    skills->setCurrentIndex(skills->model()->index(1, 0));
    ASSERT_TRUE(wizard->whatPage()->learnIt());
    wizard->next();
    ASSERT_EQ(wizard->currentId(), TeachWizard::When);
    for (int c = WhenPage::House; c <= WhenPage::Asked; ++c) {
        auto* b = wizard->currentPage()->findChild<QAbstractButton*>(QStringLiteral("category%1").arg(c));
        ASSERT_NE(b, nullptr);
        b->click();
        expectFits(wizard, QStringLiteral("Teach Me, “When should I do it?”, kind %1").arg(c + 1));
    }
    ASSERT_TRUE(wizard->whenPage()->learnIt());
    wizard->next();
    ASSERT_EQ(wizard->currentId(), TeachWizard::Review);
    expectFits(wizard, QStringLiteral("Teach Me, the last page"));
    auto* technical = wizard->currentPage()->findChild<QAbstractButton*>(QStringLiteral("technicalSwitch"));
    ASSERT_NE(technical, nullptr);
    technical->click();
    expectFits(wizard, QStringLiteral("Teach Me, the last page with the technical details"));
    wizard->close();
}

TEST_P(FitTest, TheTechnicalView)
{
    host->window()->setTechnicalVisible(true);
    QWidget* technical = host->window()->technicalView();
    ASSERT_NE(technical, nullptr);
    expectFits(technical, QStringLiteral("The technical details"));
    host->window()->setTechnicalVisible(false);
}

TEST_P(FitTest, TheDialogs)
{
    SettingsDialog* settings = host->window()->openSettings();
    expectFits(settings, QStringLiteral("Settings"));
    settings->close();
    MessagesDialog* messages = host->window()->openMessages();
    expectFits(messages, QStringLiteral("Messages to carers"));
    messages->close();
    WhyDialog* why = host->window()->historyPanel()->openWhy();
    ASSERT_NE(why, nullptr);
    expectFits(why, QStringLiteral("Why did it not do it?"));
    why->close();
}

INSTANTIATE_TEST_SUITE_P(Languages, FitTest,
                         testing::Combine(testing::Values("en", "fr", "nl", "de", "es", "it", "nb"),
                                          testing::Bool()),
                         [](const testing::TestParamInfo<FitTest::ParamType>& info) {
                             return std::string(std::get<0>(info.param)) +
                                    (std::get<1>(info.param) ? "_bigger" : "");
                         });

} // namespace
} // namespace ts::gui
