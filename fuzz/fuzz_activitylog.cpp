// libFuzzer target: any bytes given as an activity data set (van Kasteren, UCI ADL or CASAS; the first
// byte picks the format, a line "=====" separates the sensor file from the activity file) are read or
// refused with a file's name. What is read is sound: every interval ends at or after its start and names
// a listed sensor or activity; strict reading succeeds only when tolerant reading skipped nothing.
#include "core/learning/eventlog.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cstdint>
#include <cstdlib>

using namespace ts::learn;

namespace {

const QTemporaryDir& dir()
{
    static const QTemporaryDir d;
    if (!d.isValid())
        std::abort();
    return d;
}

void write(const QString& name, const QByteArray& bytes)
{
    QFile f(dir().filePath(name));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        std::abort();
    f.write(bytes);
}

void check(const ts::Result<EventLog>& log)
{
    if (!log.ok()) {
        if (log.error().isEmpty())
            std::abort();
        return;
    }
    for (const Interval& i : log->readings)
        if (i.end < i.start || i.id < 0 || i.id >= log->sensors.size())
            std::abort();
    for (const Interval& i : log->labels)
        if (i.end < i.start || i.id < 0 || i.id >= log->activities.size())
            std::abort();
    for (const SkippedLine& s : log->skipped)
        if (s.file.isEmpty() || s.line < 1 || s.what.isEmpty())
            std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0)
        return 0;
    const int format = data[0] % 3;
    const QByteArray bytes(reinterpret_cast<const char*>(data + 1), static_cast<qsizetype>(size - 1));
    const qsizetype cut = bytes.indexOf("\n=====\n");
    const QByteArray first = cut < 0 ? bytes : bytes.left(cut + 1);
    const QByteArray second = cut < 0 ? QByteArray() : bytes.mid(cut + 7);
    QString path;
    if (format == 0) {
        path = dir().filePath(QStringLiteral("kasteren"));
        QDir().mkpath(path);
        write(QStringLiteral("kasteren/kasterenSenseData.txt"), first);
        write(QStringLiteral("kasteren/kasterenActData.txt"), second);
    } else if (format == 1) {
        path = dir().filePath(QStringLiteral("uci"));
        QDir().mkpath(path);
        write(QStringLiteral("uci/Fuzz_Sensors.txt"), first);
        write(QStringLiteral("uci/Fuzz_ADLs.txt"), second);
    } else {
        path = dir().filePath(QStringLiteral("events.txt"));
        write(QStringLiteral("events.txt"), bytes);
    }
    const auto tolerant = logimport::load(path);
    check(tolerant);
    const auto strict = logimport::load(path, ImportOptions{true});
    check(strict);
    if (strict.ok() && (!tolerant.ok() || !tolerant->skipped.empty()))
        std::abort();
    if (strict.ok() && tolerant->readings.size() != strict->readings.size())
        std::abort();
    return 0;
}
