// Test main for the Show Me GUI tests: a QApplication (offscreen unless a platform is chosen) with the
// program's large-type style, so the panel is tested as people see it.
#include "gui/style/style.h"

#include <QApplication>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ts::gui::style::apply(app);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
