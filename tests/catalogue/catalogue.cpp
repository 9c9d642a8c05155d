#include "catalogue.h"

#include <QSqlQuery>
#include <QSqlRecord>
#include <algorithm>

namespace ts::catalogue {

namespace {

std::vector<Entry>& registry()
{
    static std::vector<Entry> entries;
    return entries;
}

} // namespace

bool add(const Entry& e)
{
    registry().push_back(e);
    return true;
}

const std::vector<Entry>& all()
{
    return registry();
}

QString docRow(const Entry& e)
{
    return QStringLiteral("| %1 | %2 | %3 | %4 |")
        .arg(e.id, e.point, e.input,
             e.outcome == Outcome::Refused ? QStringLiteral("refused") : QStringLiteral("accepted"));
}

QString messageProblem(const QString& message, const QString& mention)
{
    if (message.trimmed().isEmpty())
        return QStringLiteral("the message is empty");
    if (message.size() > 300)
        return QStringLiteral("the message is %1 characters long").arg(message.size());
    // Database and program words a person should never see; the SQL keywords only in capitals.
    static const QStringList exact = {
        QStringLiteral("SQL"),     QStringLiteral("QSql"),    QStringLiteral("SELECT "),
        QStringLiteral("INSERT "), QStringLiteral("UPDATE "), QStringLiteral("DELETE FROM"),
        QStringLiteral("Q_"),      QStringLiteral("nullptr"), QStringLiteral("0x")};
    static const QStringList anyCase = {
        QStringLiteral("sqlite"),        QStringLiteral("constraint"),     QStringLiteral("::"),
        QStringLiteral("exception"),     QStringLiteral("errno"),          QStringLiteral("syntax error"),
        QStringLiteral("no such table"), QStringLiteral("no such column"), QStringLiteral("parameter count")};
    for (const QString& word : exact)
        if (message.contains(word, Qt::CaseSensitive))
            return QStringLiteral("the message has the internal word \"%1\"").arg(word);
    for (const QString& word : anyCase)
        if (message.contains(word, Qt::CaseInsensitive))
            return QStringLiteral("the message has the internal word \"%1\"").arg(word);
    for (QChar c : message)
        if (c.category() == QChar::Other_Control && c != QLatin1Char('\n'))
            return QStringLiteral("the message has a control character (%1)").arg(int(c.unicode()));
    if (!mention.isEmpty() && !message.contains(mention, Qt::CaseInsensitive))
        return QStringLiteral("the message does not mention \"%1\"").arg(mention);
    return {};
}

QString dump(Database& db, const SensorStore* store)
{
    QStringList tables;
    QSqlQuery q(db.sql());
    q.exec(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"
                          " ORDER BY name"));
    while (q.next())
        tables << q.value(0).toString();
    QStringList out;
    for (const QString& t : tables) {
        QSqlQuery rows(db.sql());
        rows.exec(QStringLiteral("SELECT * FROM \"%1\"").arg(t));
        QStringList lines;
        while (rows.next()) {
            QStringList cells;
            for (int i = 0; i < rows.record().count(); ++i)
                cells << (rows.isNull(i) ? QStringLiteral("NULL") : rows.value(i).toString());
            lines << cells.join(QChar(0x1f));
        }
        std::sort(lines.begin(), lines.end());
        out << QStringLiteral("== %1 (%2 rows)").arg(t).arg(lines.size());
        out << lines;
    }
    if (store)
        for (const SensorState& s : store->all())
            out << QStringLiteral("mem %1 %2 %3 %4 %5")
                       .arg(s.id)
                       .arg(s.name)
                       .arg(s.value)
                       .arg(s.changedAt)
                       .arg(s.text);
    return out.join(QLatin1Char('\n'));
}

QString longText(int n)
{
    QString s;
    s.reserve(n);
    const QString word = QStringLiteral("words ");
    while (s.size() < n)
        s += word;
    s.truncate(n);
    if (s.endsWith(QLatin1Char(' ')))
        s[n - 1] = QLatin1Char('x');
    return s;
}

QString sqlFragment()
{
    return QStringLiteral("'); DROP TABLE behaviours;--");
}
QString quotes()
{
    return QStringLiteral("It's \"tea\" time, “Mary” ‘dear’");
}
QString chinese()
{
    return QStringLiteral("吃药时间到了");
}
QString arabic()
{
    return QStringLiteral("حان وقت الدواء");
}
QString emoji()
{
    return QStringLiteral("Tea ☕ time 🫖👵🏽");
}
QString combining()
{
    return QString::fromUtf8("Cafe\xCC\x81 a\xCC\x8A");
}
QString withNul()
{
    return QStringLiteral("Tea") + QChar(0) + QStringLiteral("time");
}
QString withControl()
{
    return QStringLiteral("Tea\atime\x1b[2J");
}

} // namespace ts::catalogue
