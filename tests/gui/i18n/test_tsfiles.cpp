// The translation files: every message of every language finished and sound, and no source string the
// files do not have (lupdate run on the sources now finds nothing new).
#include "gui/i18n/language.h"
#include "tsfile.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts::test {
namespace {

QString tsPath(const QString& code)
{
    return QStringLiteral(TEACHSHOW_SOURCE_DIR "/translations/teachshow_%1.ts").arg(code);
}

QStringList translatedCodes()
{
    QStringList codes;
    for (const gui::LanguageInfo& l : gui::Language::available())
        if (l.code != QLatin1String("en"))
            codes << l.code;
    return codes;
}

TEST(TsFilesTest, SixTranslationsBesideTheEnglishSource)
{
    EXPECT_EQ(gui::Language::available().size(), 7);
    EXPECT_EQ(translatedCodes(), (QStringList{"fr", "nl", "de", "es", "it", "nb"}));
}

TEST(TsFilesTest, EveryMessageIsTranslatedAndKeepsItsPlaceholdersAndShortcut)
{
    for (const QString& code : translatedCodes()) {
        const TsFile f = readTs(tsPath(code));
        ASSERT_TRUE(f.error.isEmpty()) << f.error.toStdString();
        EXPECT_TRUE(f.language.startsWith(code)) << code.toStdString() << ": " << f.language.toStdString();
        EXPECT_GT(f.messages.size(), 300) << code.toStdString();
        int bad = 0;
        for (const TsMessage& m : f.messages) {
            const QString p = problemOf(m);
            if (!p.isEmpty() && ++bad <= 15)
                ADD_FAILURE() << code.toStdString() << " [" << m.context.toStdString() << "] \""
                              << m.source.left(70).toStdString() << "\": " << p.toStdString();
        }
        EXPECT_EQ(bad, 0) << code.toStdString() << ": " << bad << " message(s) need work";
    }
}

TEST(TsFilesTest, EveryLanguageHasTheSameMessages)
{
    auto keys = [](const TsFile& f) {
        QStringList k;
        for (const TsMessage& m : f.messages)
            k << m.context + QLatin1Char('|') + m.source;
        k.sort();
        return k;
    };
    const QStringList french = keys(readTs(tsPath(QStringLiteral("fr"))));
    for (const QString& code : translatedCodes())
        EXPECT_EQ(keys(readTs(tsPath(code))), french) << code.toStdString();
}

// A string added to the program without being translated fails here: lupdate, run on the sources
// into a copy of each file, must find nothing new and nothing gone.
TEST(TsFilesTest, TheFilesAreUpToDateWithTheSources)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QDir src(QStringLiteral(TEACHSHOW_SOURCE_DIR));
    for (const QString& code : translatedCodes()) {
        const QString copy = dir.filePath(QStringLiteral("teachshow_%1.ts").arg(code));
        ASSERT_TRUE(QFile::copy(tsPath(code), copy));
        QProcess lupdate;
        lupdate.setProcessChannelMode(QProcess::MergedChannels);
        lupdate.start(QStringLiteral(TEACHSHOW_LUPDATE),
                      {QStringLiteral("-locations"), QStringLiteral("none"), QStringLiteral("-no-obsolete"),
                       QStringLiteral("-I"),
                       src.absolutePath(), // includes name their layer: "core/util/words.h"
                       src.filePath(QStringLiteral("gui")), src.filePath(QStringLiteral("app")),
                       src.filePath(QStringLiteral("core")), src.filePath(QStringLiteral("sim")),
                       src.filePath(QStringLiteral("mqtt")), QStringLiteral("-ts"), copy});
        ASSERT_TRUE(lupdate.waitForFinished(120000)) << "lupdate did not finish";
        ASSERT_EQ(lupdate.exitCode(), 0) << lupdate.readAll().toStdString();
        const TsFile before = readTs(tsPath(code));
        const TsFile after = readTs(copy);
        int fresh = 0;
        for (const TsMessage& m : after.messages)
            if (m.type == QLatin1String("unfinished") && ++fresh <= 15)
                ADD_FAILURE() << code.toStdString() << ": not in translations/teachshow_"
                              << code.toStdString() << ".ts yet: [" << m.context.toStdString() << "] \""
                              << m.source.toStdString()
                              << "\" (build the target update_translations, then translate it)";
        EXPECT_EQ(fresh, 0);
        EXPECT_EQ(after.messages.size(), before.messages.size())
            << code.toStdString() << ": strings were removed from the program; run update_translations";
    }
}

TEST(TsFilesTest, TheChecksCatchWhatIsWrong)
{
    EXPECT_FALSE(
        problemOf({QStringLiteral("c"), QStringLiteral("&File"), QStringLiteral("Fichier"), {}}).isEmpty());
    EXPECT_FALSE(
        problemOf({QStringLiteral("c"), QStringLiteral("at %1"), QStringLiteral("à"), {}}).isEmpty());
    EXPECT_FALSE(problemOf({QStringLiteral("c"), QStringLiteral("x"), QString(), {}}).isEmpty());
    EXPECT_FALSE(problemOf({QStringLiteral("c"), QStringLiteral("x"), QStringLiteral("y"),
                            QStringLiteral("unfinished")})
                     .isEmpty());
    EXPECT_TRUE(problemOf({QStringLiteral("c"), QStringLiteral("%1 at %2"), QStringLiteral("à %2, %1"), {}})
                    .isEmpty());
    EXPECT_TRUE(
        problemOf({QStringLiteral("c"), QStringLiteral("&File"), QStringLiteral("&Fichier"), {}}).isEmpty());
    EXPECT_EQ(mnemonics(QStringLiteral("Tom && Jerry & co")), 0);
    // A planning sentence's ?variables are filled in by name: a translated one must keep them all.
    EXPECT_FALSE(problemOf({QStringLiteral("ts::Planning"),
                            QStringLiteral("the ?object was at the ?place"),
                            QStringLiteral("?objet était à ?place"),
                            {}})
                     .isEmpty());
    EXPECT_TRUE(problemOf({QStringLiteral("ts::Planning"),
                           QStringLiteral("the ?object was at the ?place"),
                           QStringLiteral("?object était à ?place"),
                           {}})
                    .isEmpty());
    EXPECT_TRUE(problemOf({QStringLiteral("c"), QStringLiteral("Really?"), QStringLiteral("Vraiment ?"), {}})
                    .isEmpty());
}

} // namespace
} // namespace ts::test
