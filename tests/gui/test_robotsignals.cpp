// The robot's light, torso and screen in the window, and File > Export / Import behaviours…: the
// answer buttons for a question on the robot's screen, what the picture shows, and moving behaviours
// between two homes through a file.
#include "core/import/uhdump.h"
#include "core/import/uhimporter.h"
#include "gui/main/behaviourfiles.h"
#include "gui/models/technicalmodel.h"
#include "guifixture.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

const char* kAsk = R"({"format": "teachshow-behaviours", "version": 1, "behaviours": [
    {"name": "Ask about the TV", "conditions": [{"kind": "sensor", "sensor": "TV", "value": "Off"}],
     "actions": [{"do": "light", "colour": "red"}, {"do": "gesture", "gesture": "look_down"},
                 {"do": "ask", "question": "Shall I put the TV on?",
                  "answers": [{"text": "No, thank you", "sensor": "Living room lamp"}, {"text": "Yes please", "sensor": "TV"}]}]}]})";

} // namespace

struct RobotSignalsGuiTest : testing::Test
{
    GuiFixture f{at("2026-12-14 10:00")};
};

TEST_F(RobotSignalsGuiTest, TheQuestionHasAnswerButtonsThatSetTheSensor)
{
    auto* bar = f.window().findChild<QWidget*>(QStringLiteral("questionBar"));
    ASSERT_NE(bar, nullptr);
    EXPECT_TRUE(bar->isHidden());
    const QImage before = QImage::fromData(f.session().picture());
    auto n = f.session().behaviours().importJson(kAsk, QStringLiteral("ask.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    f.session().runFor(5 * kSecond);
    EXPECT_FALSE(bar->isHidden());
    auto* question = bar->findChild<QLabel*>(QStringLiteral("question"));
    ASSERT_NE(question, nullptr);
    EXPECT_EQ(question->text(), QStringLiteral("The robot asks: Shall I put the TV on?"));
    auto* yes = bar->findChild<QPushButton*>(QStringLiteral("answer2"));
    ASSERT_NE(yes, nullptr);
    // Keyboard: reachable with Tab, and Alt+2.
    EXPECT_TRUE(yes->focusPolicy() & Qt::TabFocus);
    EXPECT_EQ(yes->shortcut(), QKeySequence(Qt::ALT | Qt::Key_2));
    // The red light and the question are drawn: the picture changed.
    EXPECT_NE(QImage::fromData(f.session().picture()), before);
    yes->click();
    EXPECT_EQ(f.house.store->value(64).value_or(-1), 0);
    EXPECT_EQ(f.house.store->value(49).value_or(-1), 1); // "Yes please" set the TV's sensor
    EXPECT_TRUE(bar->isHidden());
}

TEST_F(RobotSignalsGuiTest, ExportAndImportBehavioursThroughAFile)
{
    bool menus = false;
    for (QAction* a : f.window().findChildren<QAction*>())
        menus = menus || a->objectName() == QLatin1String("exportBehavioursAction");
    EXPECT_TRUE(menus);
    EXPECT_NE(f.window().findChild<QAction*>(QStringLiteral("importBehavioursAction")), nullptr);
    ASSERT_TRUE(f.session().behaviours().importJson(kAsk, QStringLiteral("ask.json")).ok());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("mine.json"));
    gui::BehaviourFiles files(f.session());
    const auto out = files.exportTo(path);
    ASSERT_TRUE(out.ok) << out.message.toStdString();
    EXPECT_TRUE(QFile::exists(path));

    GuiFixture other(at("2026-12-14 10:00"));
    gui::BehaviourFiles into(other.session());
    const auto in = into.importFrom(path);
    ASSERT_TRUE(in.ok) << in.message.toStdString();
    other.session().runFor(5 * kSecond);
    ASSERT_TRUE(other.world().simRobot().question().has_value());
    EXPECT_EQ(other.world().simRobot().question()->text, QStringLiteral("Shall I put the TV on?"));

    // A file naming what the house lacks: the list, and nothing imported.
    QFile bad(dir.filePath(QStringLiteral("bad.json")));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"format": "teachshow-behaviours", "version": 1, "behaviours": [{"name": "Gate",
        "conditions": [{"kind": "sensor", "sensor": "Garden gate", "value": 1}], "actions": [{"do": "say", "text": "Hi"}]}]})");
    bad.close();
    const qsizetype before = other.session().behaviours().behaviours()->size();
    const auto refused = into.importFrom(bad.fileName());
    EXPECT_FALSE(refused.ok);
    EXPECT_TRUE(refused.message.contains(QStringLiteral("- the sensor “Garden gate” (used by “Gate”)")))
        << refused.message.toStdString();
    EXPECT_EQ(other.session().behaviours().behaviours()->size(), before);
}

TEST_F(RobotSignalsGuiTest, TheTechnicalViewSaysWhyAnImportedBehaviourIsOff)
{
    auto d = uh::loadDump(QStringLiteral(TEACHSHOW_TEST_DATA "/uh/robot-house-2013.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    auto saved = uh::save(uh::mapDump(*d, f.session().houseIndex(), f.session().sensors()),
                          f.session().database(), f.session().sensors(), f.session().houseIndex());
    ASSERT_TRUE(saved.ok()) << saved.error().toStdString();
    gui::TechnicalModel model(f.session().behaviours(), f.session().houseIndex());
    QAbstractItemModelTester tester(&model);
    bool found = false;
    for (int r = 0; r < model.rowCount(); ++r) {
        const QModelIndex name = model.index(r, gui::TechnicalModel::Name);
        // The ZUYD robot set a cup down with its arm: that is not imported faithfully here.
        if (model.data(name).toString() != QLatin1String("s2_depositCup"))
            continue;
        found = true;
        EXPECT_EQ(model.data(model.index(r, gui::TechnicalModel::Enabled), Qt::CheckStateRole).toInt(),
                  Qt::Unchecked);
        const QString why = model.data(name, Qt::ToolTipRole).toString();
        EXPECT_TRUE(why.contains(QStringLiteral("Switched off on import")));
        EXPECT_TRUE(why.contains(QStringLiteral("arm takes no direct commands"))) << why.toStdString();
    }
    EXPECT_TRUE(found);
}
