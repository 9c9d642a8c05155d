// Test main for every GoogleTest executable: a QCoreApplication exists for the whole run, so Qt Sql
// can load its SQLite driver and Qt's locale and time zone code behaves as in the program.
#include <QCoreApplication>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
