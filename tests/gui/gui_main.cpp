// Test main for the GUI tests: a QApplication (offscreen unless a platform is chosen) for the whole
// run, with the program's large-type style so sizes are tested as people see them.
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
