// ScriptStream (issue 11, item 11): a script's events made a day at a time. It gives exactly what
// Script::expand() gives, and the largest script the format allows (100,000 events every day) runs
// over a year in bounded memory: a child process limited to 1 GB of address space reads all
// 36.6 million events (expand() needed 8 GB for them).
#include "core/scenario/script.h"
#include "support/testdb.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <sys/resource.h>

using namespace ts;

namespace {

Script parse(const QJsonArray& events)
{
    const QByteArray json =
        QJsonDocument(QJsonObject{{"format", "teachshow-script"}, {"version", 1}, {"events", events}})
            .toJson();
    auto s = script::parse(json, QStringLiteral("year.json"), test::robotHouse());
    EXPECT_TRUE(s.ok()) << s.error().toStdString();
    return s.ok() ? *s : Script{};
}

TEST(ScriptStream, GivesWhatExpandGives)
{
    const Script s = parse(
        QJsonArray{QJsonObject{{"at", "12:00"}, {"every", "day"}, {"do", "press"}, {"sensor", "Doorbell"}},
                   QJsonObject{{"at", "09:00"}, {"days", QJsonArray{"Mon", "Wed", "Fri"}}, {"do", "stand"}},
                   QJsonObject{{"at", "12:00"}, {"day", 2}, {"do", "stand"}},
                   QJsonObject{{"at", "07:00"}, {"do", "stand"}},
                   QJsonObject{{"at", "23:59:59"}, {"day", 9}, {"do", "stand"}}});
    const Millis from = test::at("2026-12-14 08:00");
    for (Millis span : {Millis(0), kHour, kDay, 7 * kDay + 3 * kHour, 20 * kDay}) {
        const QList<ScriptEvent> all = s.expand(from, from + span);
        ScriptStream stream(s, from, from + span);
        for (const ScriptEvent& e : all) {
            const ScriptEvent* next = stream.peek();
            ASSERT_NE(next, nullptr);
            EXPECT_EQ(next->at, e.at);
            EXPECT_EQ(next->source, e.source);
            stream.pop();
        }
        EXPECT_EQ(stream.peek(), nullptr) << "span " << span;
    }
}

TEST(ScriptStream, AHundredThousandDailyEventsForAYearRunInBoundedMemory)
{
    QJsonArray events;
    for (int i = 0; i < 100000; ++i)
        events.append(QJsonObject{{"at", QStringLiteral("%1:%2:%3")
                                             .arg(i / 3600 % 24, 2, 10, QLatin1Char('0'))
                                             .arg(i / 60 % 60, 2, 10, QLatin1Char('0'))
                                             .arg(i % 60, 2, 10, QLatin1Char('0'))},
                                  {"every", "day"},
                                  {"do", "stand"}});
    const Script s = parse(events);
    ASSERT_EQ(s.entries.size(), 100000);
    const auto child = [&] {
        const rlimit mem{rlim_t(1024) << 20, rlim_t(1024) << 20};
        const rlimit cpu{120, 120};
        setrlimit(RLIMIT_AS, &mem);
        setrlimit(RLIMIT_CPU, &cpu);
        const Millis from = test::at("2026-12-14 00:00");
        ScriptStream stream(s, from, from + 366 * kDay);
        qint64 n = 0;
        Millis last = 0;
        bool ordered = true;
        while (const ScriptEvent* e = stream.peek()) {
            ordered = ordered && e->at >= last;
            last = e->at;
            ++n;
            stream.pop();
        }
        std::exit(n == qint64(100000) * 366 && ordered ? 0 : 1);
    };
    EXPECT_EXIT(child(), testing::ExitedWithCode(0), "");
}

} // namespace
