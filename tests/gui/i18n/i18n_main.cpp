// Test main for the language tests: a QApplication (offscreen), and a settings folder of its own so the
// remembered language of the person running the tests is neither read nor changed.
#include "gui/style/style.h"

#include <QApplication>
#include <QTemporaryDir>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toUtf8());
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("teachshow-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("teachshow-tests"));
    ts::gui::style::apply(app);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
