// Switching language in the running window: every word the window shows changes (nothing is left in
// English but the house's own names and the product's name), the house carries on, a recording in
// progress survives, and the switch is refused while Teach Me is open.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/houseindex.h"
#include "gui/i18n/language.h"
#include "gui/main/mainwindow.h"
#include "gui/main/windowhost.h"
#include "gui/session/session.h"
#include "gui/show/showme.h"
#include "gui/teach/teachwizard.h"
#include "gui/teach/whatpage.h"
#include "gui/teach/whenpage.h"
#include "support/testdb.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QGroupBox>
#include <QHash>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTabWidget>
#include <QTextDocument>
#include <QWizardPage>
#include <gtest/gtest.h>

namespace ts::gui {
namespace {

struct Text
{
    QString where;
    QString text;
};

QString plain(const QString& text)
{
    if (!Qt::mightBeRichText(text))
        return text;
    QTextDocument d;
    d.setHtml(text);
    return d.toPlainText();
}

// Every word a person can see or hear (accessible names, tooltips) in `top` and its children, in a
// fixed order: the same window built in two languages gives two lists of the same length.
QList<Text> textsOf(QWidget* top)
{
    QList<Text> out;
    auto add = [&](const QObject* o, const char* what, const QString& t) {
        if (!t.trimmed().isEmpty())
            out.append({QStringLiteral("%1 %2 (%3)")
                            .arg(QString::fromLatin1(o->metaObject()->className()), o->objectName(),
                                 QString::fromLatin1(what)),
                        plain(t)});
    };
    QList<QWidget*> widgets{top};
    widgets += top->findChildren<QWidget*>();
    for (QWidget* w : widgets) {
        if (w->isWindow())
            add(w, "title", w->windowTitle());
        add(w, "tooltip", w->toolTip());
        add(w, "accessible name", w->accessibleName());
        if (auto* l = qobject_cast<QLabel*>(w))
            add(w, "text", l->text());
        if (auto* b = qobject_cast<QAbstractButton*>(w))
            add(w, "text", b->text());
        if (auto* g = qobject_cast<QGroupBox*>(w))
            add(w, "title", g->title());
        if (auto* e = qobject_cast<QLineEdit*>(w))
            add(w, "placeholder", e->placeholderText());
        if (auto* p = qobject_cast<QWizardPage*>(w)) {
            add(w, "title", p->title());
            add(w, "subtitle", p->subTitle());
        }
        if (auto* t = qobject_cast<QTabWidget*>(w))
            for (int i = 0; i < t->count(); ++i) {
                add(w, "tab", t->tabText(i));
                add(w, "tab tooltip", t->tabToolTip(i));
            }
        if (auto* m = qobject_cast<QMenu*>(w))
            add(w, "menu", m->title());
        if (auto* v = qobject_cast<QAbstractItemView*>(w); v && v->model()) {
            const QAbstractItemModel* m = v->model();
            for (int c = 0; c < m->columnCount(); ++c)
                add(w, "column", m->headerData(c, Qt::Horizontal).toString());
            for (int r = 0; r < std::min(m->rowCount(), 40); ++r)
                for (int c = 0; c < m->columnCount(); ++c) {
                    add(w, "cell", m->index(r, c).data(Qt::DisplayRole).toString());
                    add(w, "cell tooltip", m->index(r, c).data(Qt::ToolTipRole).toString());
                }
        }
    }
    for (QAction* a : top->findChildren<QAction*>()) {
        add(a, "action", a->text());
        add(a, "action tooltip",
            a->toolTip() == a->text().remove(QLatin1Char('&')) ? QString() : a->toolTip());
    }
    return out;
}

// Words that are the same in every language: the house's own names (sensors, rooms, places, as the
// installer wrote them), the product's name, the languages' own names, numbers and times.
bool sameEverywhere(const QString& text, const QSet<QString>& houseNames)
{
    QString t = text;
    t.remove(QStringLiteral("Teach Me – Show Me"));
    for (const LanguageInfo& l : Language::available())
        t.remove(l.nativeName);
    // What the person typed is quoted: “It's time for your medicine”.
    static const QRegularExpression typed(QStringLiteral("“[^”]*”"));
    t.remove(typed);
    // Longest first: "Microwave opened" (a behaviour) before "Microwave" (a sensor).
    QStringList longestFirst(houseNames.begin(), houseNames.end());
    std::sort(longestFirst.begin(), longestFirst.end(),
              [](const QString& a, const QString& b) { return a.size() > b.size(); });
    for (const QString& n : longestFirst)
        if (n.size() > 1)
            t.remove(n);
    static const QRegularExpression letters(QStringLiteral("\\p{L}{2,}"));
    return !t.contains(letters);
}

// Words a language really writes as English does (checked with the translators): the whole text.
bool sameInLanguage(const QString& code, const QString& text)
{
    static const QHash<QString, QStringList> same{
        {QStringLiteral("de"), {QStringLiteral("Name"), QStringLiteral("Sensor")}},
        {QStringLiteral("nl"), {QStringLiteral("Sensor")}},
        {QStringLiteral("es"), {QStringLiteral("Sensor")}},
        {QStringLiteral("fr"), {QStringLiteral("minutes")}},
        {QStringLiteral("it"), {QStringLiteral("&File")}},
        {QStringLiteral("nb"), {QStringLiteral("Sensor"), QStringLiteral("&Pause")}},
    };
    return same.value(code).contains(text);
}

struct SwitchTest : testing::Test
{
    SwitchTest()
        : house(test::at("2026-12-14 09:00")), session(*house.db, *house.store, house.clock, house.house)
    {
        EXPECT_TRUE(session.open().ok());
        // Something taught, so the list shows core's sentences: every scenario of the product.
        const QDir scenarios(QStringLiteral(TEACHSHOW_SOURCE_DIR "/resources/scenarios"));
        for (const QString& name : scenarios.entryList({QStringLiteral("*.behaviours.json")})) {
            QFile f(scenarios.filePath(name));
            EXPECT_TRUE(f.open(QIODevice::ReadOnly));
            const auto made = session.behaviours().importJson(f.readAll(), name);
            EXPECT_TRUE(made.ok()) << name.toStdString() << ": " << made.error().toStdString();
        }
        showMe = std::make_unique<ShowMe>(session);
        host = std::make_unique<WindowHost>(session, *showMe, language, QStringLiteral("none"));
        host->show();
        for (const SensorState& s : house.store->all())
            names.insert(s.name);
        for (const auto& r : house.house.rooms)
            names.insert(r.name);
        for (const auto& p : house.house.places)
            names.insert(p.name);
        // The house's labels are its names too, some the same in two languages ("Sofa" in German).
        for (const auto& r : house.house.rooms)
            for (const QString& l : r.labels)
                names.insert(l);
        for (const auto& p : house.house.places)
            for (const QString& l : p.labels)
                names.insert(l);
        for (const auto& s : house.house.sensors)
            for (const QString& l : s.labels)
                names.insert(l);
        names.insert(house.house.name);
        const auto taught = session.behaviours().userBehaviours();
        EXPECT_TRUE(taught.ok());
        for (const UserBehaviour& b : *taught)
            names.insert(b.name);
    }
    ~SwitchTest() override
    {
        host.reset();
        EXPECT_TRUE(language.set(QStringLiteral("en")).ok());
    }

    // The window and Teach Me's pages, as a person would see them.
    QList<Text> everything()
    {
        QList<Text> all = textsOf(host->window());
        TeachWizard* w = host->window()->openTeachMe();
        all += textsOf(w);
        // On to the When page with one step ("come to where you are"), so its lists are filled too.
        auto* skills = w->findChild<QListView*>(QStringLiteral("skillList"));
        EXPECT_NE(skills, nullptr);
        if (skills) {
            skills->setCurrentIndex(skills->model()->index(1, 0));
            EXPECT_TRUE(w->whatPage()->learnIt());
            w->next();
            EXPECT_EQ(w->currentPage(), static_cast<QWizardPage*>(w->whenPage()));
            all += textsOf(w);
        }
        w->close();
        return all;
    }

    test::HouseFixture house;
    Session session;
    Language language;
    std::unique_ptr<ShowMe> showMe;
    std::unique_ptr<WindowHost> host;
    QSet<QString> names;
};

TEST_F(SwitchTest, NothingIsLeftInEnglishInAnyLanguage)
{
    const QList<Text> english = everything();
    ASSERT_GT(english.size(), 100);
    for (const LanguageInfo& l : Language::available()) {
        if (l.code == QLatin1String("en"))
            continue;
        ASSERT_TRUE(language.set(l.code).ok());
        const QList<Text> other = everything();
        if (other.size() != english.size()) {
            // Say where the two windows part, so the difference can be found.
            qsizetype i = 0;
            while (i < std::min(other.size(), english.size()) && other[i].where == english[i].where)
                ++i;
            ADD_FAILURE() << l.code.toStdString() << ": the window was built differently, from "
                          << (i < english.size() ? english[i].where : QString()).toStdString() << " / "
                          << (i < other.size() ? other[i].where + QStringLiteral(": ") + other[i].text
                                               : QString())
                                 .toStdString();
            return;
        }
        int left = 0;
        for (qsizetype i = 0; i < english.size(); ++i) {
            if (other[i].text != english[i].text || sameEverywhere(english[i].text, names) ||
                sameInLanguage(l.code, english[i].text))
                continue;
            if (++left <= 20)
                ADD_FAILURE() << l.code.toStdString() << ": still English at "
                              << english[i].where.toStdString() << ": \""
                              << english[i].text.left(80).toStdString() << "\"";
        }
        EXPECT_EQ(left, 0) << l.code.toStdString();
    }
}

TEST_F(SwitchTest, TheWindowIsRebuiltAndKeepsItsPlace)
{
    MainWindow* before = host->window();
    before->panels()->setCurrentIndex(2);
    before->setSpeaking(false);
    const QString englishTab = before->panels()->tabText(0);
    ASSERT_TRUE(language.set(QStringLiteral("de")).ok());
    MainWindow* after = host->window();
    ASSERT_NE(after, nullptr);
    EXPECT_NE(after, before);
    EXPECT_TRUE(after->isVisible());
    EXPECT_EQ(after->panels()->currentIndex(), 2);
    EXPECT_FALSE(after->speaking());
    EXPECT_NE(after->panels()->tabText(0), englishTab);
    // The Show Me panel is there again.
    EXPECT_EQ(after->panels()->count(), 4);
}

TEST_F(SwitchTest, TheWindowKeepsItsPlaceAndSizeOnTheScreen)
{
    // Issue 12, item 10: the person had moved and sized the window; a new language must not move it.
    MainWindow* before = host->window();
    // A size the window can have in every language (how small it may be is another matter: issue 12, item 2).
    before->move(60, 40);
    before->resize(1900, 1000);
    const QPoint place = before->pos();
    const QSize size = before->size();
    for (const char* code : {"fr", "de", "en"}) {
        ASSERT_TRUE(language.set(QString::fromLatin1(code)).ok());
        MainWindow* after = host->window();
        ASSERT_NE(after, nullptr);
        EXPECT_EQ(after->pos(), place) << code;
        EXPECT_EQ(after->size(), size) << code;
    }
}

TEST_F(SwitchTest, TheMenuSwitchesAndTicksTheLanguage)
{
    auto* french = host->window()->findChild<QAction*>(QStringLiteral("language_fr"));
    ASSERT_NE(french, nullptr);
    french->trigger();
    EXPECT_EQ(language.current(), QStringLiteral("fr"));
    auto* ticked = host->window()->findChild<QAction*>(QStringLiteral("language_fr"));
    ASSERT_NE(ticked, nullptr);
    EXPECT_TRUE(ticked->isChecked());
    EXPECT_FALSE(host->window()->findChild<QAction*>(QStringLiteral("language_en"))->isChecked());
}

TEST_F(SwitchTest, NotWhileTeachMeIsOpenSoNothingBeingTaughtIsLost)
{
    TeachWizard* w = host->window()->openTeachMe();
    ASSERT_TRUE(w->isVisible());
    MainWindow* before = host->window();
    before->findChild<QAction*>(QStringLiteral("language_it"))->trigger();
    EXPECT_EQ(language.current(), QStringLiteral("en"));
    EXPECT_EQ(host->window(), before);
    EXPECT_TRUE(w->isVisible());
    EXPECT_TRUE(before->findChild<QAction*>(QStringLiteral("language_en"))->isChecked());
}

TEST_F(SwitchTest, ARecordingCarriesOnThroughTheSwitch)
{
    ASSERT_TRUE(showMe->start(QStringLiteral("Preparing food")).ok());
    session.runFor(5 * kSecond);
    ASSERT_TRUE(language.set(QStringLiteral("es")).ok());
    session.runFor(5 * kSecond);
    EXPECT_TRUE(showMe->recorder().isRecording());
    EXPECT_TRUE(showMe->finishLevel().ok());
}

TEST_F(SwitchTest, MenuShortcutsStayDistinctInEveryLanguage)
{
    for (const LanguageInfo& l : Language::available()) {
        ASSERT_TRUE(language.set(l.code).ok());
        auto letters = [](const QList<QAction*>& actions) {
            QStringList seen, clashes;
            for (QAction* a : actions) {
                const QKeySequence k = QKeySequence::mnemonic(a->text());
                if (k.isEmpty())
                    continue;
                const QString s = k.toString();
                if (seen.contains(s))
                    clashes << a->text();
                seen << s;
            }
            return clashes;
        };
        QMenuBar* bar = host->window()->menuBar();
        EXPECT_TRUE(letters(bar->actions()).isEmpty())
            << l.code.toStdString() << ": menu bar " << letters(bar->actions()).join(", ").toStdString();
        for (QAction* m : bar->actions()) {
            if (m->menu()) {
                EXPECT_TRUE(letters(m->menu()->actions()).isEmpty())
                    << l.code.toStdString() << ": " << letters(m->menu()->actions()).join(", ").toStdString();
            }
        }
    }
}

TEST_F(SwitchTest, StartingInAnotherLanguageMakesNoSecondSetOfSkills)
{
    // Each start in another language added the robot's "go to" skills again, named in that language
    // ("zu Kitchen Entrance fahren"), and listed them as taught in the window.
    auto before = session.behaviours().skills();
    ASSERT_TRUE(before.ok());
    for (const char* code : {"de", "fr", "en"}) {
        ASSERT_TRUE(language.set(QString::fromLatin1(code)).ok());
        ASSERT_TRUE(session.behaviours().ensureBuiltInSkills().ok());
        auto after = session.behaviours().skills();
        ASSERT_TRUE(after.ok());
        EXPECT_EQ(after->size(), before->size()) << code;
    }
    const auto skills = session.behaviours().skills(); // kept: a loop over *skills() would dangle
    ASSERT_TRUE(skills.ok());
    for (const Behaviour& b : *skills)
        EXPECT_FALSE(b.name.contains(QStringLiteral("fahren")) ||
                     b.name.startsWith(QStringLiteral("aller à")))
            << b.name.toStdString();
}

TEST_F(SwitchTest, CopiesAnEarlierVersionMadeInAnotherLanguageGoUnlessInUse)
{
    // What an earlier version left after a start in German: a copy of each "go to" skill. One of them
    // is used by a skill taught since; a hand-made skill going to the same place has a name of its own.
    const HouseIndex& index = session.houseIndex();
    int kitchen = 0, hall = 0;
    for (const Location& l : index.places()) {
        if (l.name == QLatin1String("Kitchen Entrance"))
            kitchen = l.id;
        if (l.name == QLatin1String("Hall Entrance"))
            hall = l.id;
    }
    ASSERT_TRUE(kitchen && hall);
    ASSERT_TRUE(session.behaviours()
                    .saveSkill(QStringLiteral("zu Kitchen Entrance fahren"), {makeMoveTo(kitchen)})
                    .ok());
    ASSERT_TRUE(
        session.behaviours().saveSkill(QStringLiteral("zu Hall Entrance fahren"), {makeMoveTo(hall)}).ok());
    ASSERT_TRUE(
        session.behaviours().saveSkill(QStringLiteral("Visit the kitchen"), {makeMoveTo(kitchen)}).ok());
    ASSERT_TRUE(session.behaviours()
                    .saveSkill(QStringLiteral("Greet at the door"),
                               {makeSkill(QStringLiteral("zu Hall Entrance fahren")),
                                makeSay(QStringLiteral("Hello"))})
                    .ok());
    ASSERT_TRUE(session.behaviours().ensureBuiltInSkills().ok());
    QSet<QString> names;
    const auto skills = session.behaviours().skills();
    ASSERT_TRUE(skills.ok());
    for (const Behaviour& b : *skills)
        names.insert(b.name);
    EXPECT_FALSE(names.contains(QStringLiteral("zu Kitchen Entrance fahren")))
        << QStringList(names.begin(), names.end()).join(QStringLiteral(" | ")).toStdString();
    EXPECT_TRUE(names.contains(QStringLiteral("zu Hall Entrance fahren"))) << "in use: kept";
    EXPECT_TRUE(names.contains(QStringLiteral("Visit the kitchen"))) << "its own name: kept";
    EXPECT_TRUE(names.contains(QStringLiteral("Greet at the door")));
    EXPECT_TRUE(names.contains(QStringLiteral("go to the Kitchen Entrance")))
        << QStringList(names.begin(), names.end()).join(QStringLiteral(" | ")).toStdString();
}

} // namespace
} // namespace ts::gui
