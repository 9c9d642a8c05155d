// libFuzzer target: any bytes given as a database file either open as a database of ours or are
// refused with a plain message naming the file, and a refused file keeps its exact bytes (issue 11).
#include "core/store/database.h"

#include <QCoreApplication>
#include <QFile>
#include <QTemporaryDir>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static int argc = 1;
    static char name[] = "fuzz_database";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv); // Qt Sql finds its driver through the application
    static QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("fuzz.db"));
    QFile::remove(path);
    QFile::remove(path + QStringLiteral("-wal"));
    QFile::remove(path + QStringLiteral("-shm"));
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            return 0;
    }
    auto db = ts::Database::open(path);
    if (!db.ok()) {
        if (!db.error().contains(path))
            std::abort(); // every refusal names the file
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly) || f.readAll() != bytes)
            std::abort(); // and leaves it as it was
    }
    return 0;
}
