// Test main for the fit tests: a QApplication on an offscreen screen of 1366x768, the smallest screen
// the window is designed for (so what sizes itself by the screen does so as on that screen), and a
// settings folder of its own so the remembered language of the person running the tests is untouched.
#include "gui/style/style.h"

#include <QApplication>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toUtf8());
    const QString platform = qEnvironmentVariable("QT_QPA_PLATFORM");
    if (platform.isEmpty() || platform == QLatin1String("offscreen")) {
        const QString screens = config.filePath(QStringLiteral("screen.json"));
        QFile f(screens);
        if (!f.open(QIODevice::WriteOnly))
            return 2;
        f.write(R"({"windowFrameMargins": true, "screens": [{"name": "small", "x": 0, "y": 0, "width": 1366,
                    "height": 768, "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})");
        f.close();
        qputenv("QT_QPA_PLATFORM", ("offscreen:configfile=" + screens).toUtf8());
    }
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("teachshow-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("teachshow-tests"));
    ts::gui::style::apply(app);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
