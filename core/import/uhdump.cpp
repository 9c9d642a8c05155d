#include "core/import/uhdump.h"

#include "core/util/jsonfile.h"

#include <QFileInfo>
#include <algorithm>

namespace ts::uh {

namespace {

struct Statement
{
    QString text;
    int line = 1;
};

// Splits the dump into statements at semicolons outside quotes, dropping comments (`-- `, `#`,
// `/* */`, and MySQL's `/*! */` hints, which only set session options).
Result<QList<Statement>> statements(const QString& s, const QString& fileName)
{
    QList<Statement> out;
    Statement cur;
    int line = 1;
    QChar quote;
    int quoteLine = 0;
    for (qsizetype i = 0; i < s.size(); ++i) {
        const QChar c = s.at(i);
        if (c == QLatin1Char('\n'))
            ++line;
        if (!quote.isNull()) {
            cur.text += c;
            if (c == QLatin1Char('\\') && i + 1 < s.size()) {
                cur.text += s.at(++i);
                if (s.at(i) == QLatin1Char('\n'))
                    ++line;
            } else if (c == quote) {
                if (i + 1 < s.size() && s.at(i + 1) == quote)
                    cur.text += s.at(++i);
                else
                    quote = QChar();
            }
            continue;
        }
        const QStringView rest = QStringView(s).mid(i);
        if (rest.startsWith(QLatin1String("-- ")) || rest.startsWith(QLatin1String("--\n")) ||
            rest.startsWith(QLatin1String("--\r")) || c == QLatin1Char('#')) {
            while (i + 1 < s.size() && s.at(i + 1) != QLatin1Char('\n'))
                ++i;
            continue;
        }
        if (rest.startsWith(QLatin1String("/*"))) {
            const qsizetype end = s.indexOf(QLatin1String("*/"), i + 2);
            if (end < 0)
                return fail(QStringLiteral("%1: line %2: a comment is never closed").arg(fileName).arg(line));
            line += int(QStringView(s).mid(i, end - i).count(QLatin1Char('\n')));
            i = end + 1;
            continue;
        }
        if (cur.text.trimmed().isEmpty() && !c.isSpace())
            cur.line = line;
        if (c == QLatin1Char('\'') || c == QLatin1Char('"')) {
            quote = c;
            quoteLine = line;
        }
        if (c == QLatin1Char(';')) {
            if (!cur.text.trimmed().isEmpty())
                out << Statement{cur.text.trimmed(), cur.line};
            cur = {};
            continue;
        }
        cur.text += c;
    }
    if (!quote.isNull())
        return fail(
            QStringLiteral("%1: line %2: a quoted text is never closed").arg(fileName).arg(quoteLine));
    if (!cur.text.trimmed().isEmpty())
        out << Statement{cur.text.trimmed(), cur.line};
    return out;
}

QString unescape(QChar e)
{
    switch (e.unicode()) {
    case '0':
        return QString(QChar(0));
    case 'b':
        return QStringLiteral("\b");
    case 'n':
        return QStringLiteral("\n");
    case 'r':
        return QStringLiteral("\r");
    case 't':
        return QStringLiteral("\t");
    case 'Z':
        return QString(QChar(0x1A));
    case '%':
        return QStringLiteral("\\%"); // MySQL keeps these two escaped
    case '_':
        return QStringLiteral("\\_");
    default:
        return QString(e);
    }
}

// Reads the value lists of an INSERT: (v, v, ...), (...). `pos` starts after VALUES.
Result<QList<QList<std::optional<QString>>>> tuples(const QString& s, qsizetype pos, const QString& where)
{
    QList<QList<std::optional<QString>>> rows;
    auto skipSpace = [&] {
        while (pos < s.size() && s.at(pos).isSpace())
            ++pos;
    };
    while (true) {
        skipSpace();
        if (pos >= s.size() || s.at(pos) != QLatin1Char('('))
            return fail(QStringLiteral("%1: a row should start with \"(\"").arg(where));
        ++pos;
        QList<std::optional<QString>> row;
        while (true) {
            skipSpace();
            if (pos >= s.size())
                return fail(QStringLiteral("%1: row %2 is never closed").arg(where).arg(rows.size() + 1));
            const QChar c = s.at(pos);
            if (c == QLatin1Char('\'') || c == QLatin1Char('"')) {
                QString v;
                ++pos;
                while (true) {
                    if (pos >= s.size())
                        return fail(QStringLiteral("%1: a quoted text in row %2 is never closed")
                                        .arg(where)
                                        .arg(rows.size() + 1));
                    const QChar d = s.at(pos);
                    if (d == QLatin1Char('\\') && pos + 1 < s.size()) {
                        v += unescape(s.at(pos + 1));
                        pos += 2;
                    } else if (d == c && pos + 1 < s.size() && s.at(pos + 1) == c) {
                        v += c;
                        pos += 2;
                    } else if (d == c) {
                        ++pos;
                        break;
                    } else {
                        v += d;
                        ++pos;
                    }
                }
                row << v;
            } else {
                const qsizetype start = pos;
                while (pos < s.size() && s.at(pos) != QLatin1Char(',') && s.at(pos) != QLatin1Char(')'))
                    ++pos;
                const QString bare = s.mid(start, pos - start).trimmed();
                if (bare.isEmpty())
                    return fail(
                        QStringLiteral("%1: row %2 has an empty value").arg(where).arg(rows.size() + 1));
                if (bare.compare(QLatin1String("NULL"), Qt::CaseInsensitive) == 0)
                    row << std::nullopt;
                else
                    row << bare;
            }
            skipSpace();
            if (pos < s.size() && s.at(pos) == QLatin1Char(',')) {
                ++pos;
                continue;
            }
            if (pos < s.size() && s.at(pos) == QLatin1Char(')')) {
                ++pos;
                break;
            }
            return fail(
                QStringLiteral("%1: row %2: expected \",\" or \")\"").arg(where).arg(rows.size() + 1));
        }
        rows << row;
        skipSpace();
        if (pos >= s.size())
            return rows;
        if (s.at(pos) != QLatin1Char(','))
            return fail(QStringLiteral("%1: expected \",\" between rows").arg(where));
        ++pos;
    }
}

QString identifier(const QString& s, qsizetype& pos)
{
    while (pos < s.size() && s.at(pos).isSpace())
        ++pos;
    if (pos < s.size() && s.at(pos) == QLatin1Char('`')) {
        const qsizetype end = s.indexOf(QLatin1Char('`'), pos + 1);
        if (end < 0)
            return {};
        const QString name = s.mid(pos + 1, end - pos - 1);
        pos = end + 1;
        return name;
    }
    const qsizetype start = pos;
    while (pos < s.size() && (s.at(pos).isLetterOrNumber() || s.at(pos) == QLatin1Char('_')))
        ++pos;
    return s.mid(start, pos - start);
}

// The column names of a CREATE TABLE body: the parts that start with a name, not KEY/PRIMARY ...
QStringList columns(const QString& body)
{
    QStringList out;
    int depth = 0;
    QString part;
    QChar quote;
    auto take = [&] {
        const QString p = part.trimmed();
        part.clear();
        if (p.startsWith(QLatin1Char('`')))
            out << p.mid(1, p.indexOf(QLatin1Char('`'), 1) - 1);
    };
    for (const QChar c : body) {
        if (!quote.isNull()) {
            if (c == quote)
                quote = QChar();
        } else if (c == QLatin1Char('\'') || c == QLatin1Char('"')) {
            quote = c;
        } else if (c == QLatin1Char('(')) {
            ++depth;
        } else if (c == QLatin1Char(')')) {
            --depth;
        } else if (c == QLatin1Char(',') && depth == 0) {
            take();
            continue;
        }
        part += c;
    }
    take();
    return out;
}

} // namespace

int SqlTable::column(const QString& name) const
{
    for (int i = 0; i < columns.size(); ++i)
        if (columns.at(i).compare(name, Qt::CaseInsensitive) == 0)
            return i;
    return -1;
}

Result<QHash<QString, SqlTable>> parseDump(const QByteArray& latin1, const QString& fileName)
{
    auto list = statements(QString::fromLatin1(latin1), fileName);
    if (!list)
        return fail(list.error());
    QHash<QString, SqlTable> tables;
    for (const Statement& st : *list) {
        const QString& s = st.text;
        const QString where = QStringLiteral("%1: line %2").arg(fileName).arg(st.line);
        if (s.startsWith(QLatin1String("CREATE TABLE"), Qt::CaseInsensitive)) {
            qsizetype pos = 12;
            const QString name = identifier(s, pos);
            const qsizetype open = s.indexOf(QLatin1Char('('), pos);
            const qsizetype close = s.lastIndexOf(QLatin1Char(')'));
            if (name.isEmpty() || open < 0 || close < open)
                return fail(QStringLiteral("%1: CREATE TABLE without a name or columns").arg(where));
            SqlTable t;
            t.name = name;
            t.columns = columns(s.mid(open + 1, close - open - 1));
            tables.insert(name.toLower(), t);
        } else if (s.startsWith(QLatin1String("INSERT INTO"), Qt::CaseInsensitive)) {
            qsizetype pos = 11;
            const QString name = identifier(s, pos);
            auto it = tables.find(name.toLower());
            QStringList named;
            while (pos < s.size() && s.at(pos).isSpace())
                ++pos;
            if (pos < s.size() && s.at(pos) == QLatin1Char('(')) {
                const qsizetype close = s.indexOf(QLatin1Char(')'), pos);
                if (close < 0)
                    return fail(QStringLiteral("%1: the column list of %2 is never closed").arg(where, name));
                named = columns(s.mid(pos + 1, close - pos - 1));
                pos = close + 1;
            }
            if (it == tables.end()) {
                if (named.isEmpty())
                    return fail(QStringLiteral("%1: rows for the table %2, which has no CREATE TABLE")
                                    .arg(where, name));
                it = tables.insert(name.toLower(), SqlTable{name, named, {}});
            }
            const qsizetype values = s.indexOf(QLatin1String("VALUES"), pos, Qt::CaseInsensitive);
            if (values < 0)
                return fail(QStringLiteral("%1: INSERT INTO %2 without VALUES").arg(where, name));
            auto rows = tuples(s, values + 6, where);
            if (!rows)
                return fail(rows.error());
            for (int r = 0; r < rows->size(); ++r) {
                QList<std::optional<QString>> row = rows->at(r);
                if (!named.isEmpty() && named != it->columns) {
                    // Put the named columns where the table has them; the others are NULL.
                    QList<std::optional<QString>> full(it->columns.size());
                    if (row.size() != named.size())
                        return fail(QStringLiteral("%1: row %2 of %3 has %4 values for %5 columns")
                                        .arg(where)
                                        .arg(r + 1)
                                        .arg(name)
                                        .arg(row.size())
                                        .arg(named.size()));
                    for (int c = 0; c < named.size(); ++c) {
                        const int at = it->column(named.at(c));
                        if (at < 0)
                            return fail(
                                QStringLiteral("%1: %2 has no column %3").arg(where, name, named.at(c)));
                        full[at] = row.at(c);
                    }
                    row = full;
                }
                if (row.size() != it->columns.size())
                    return fail(QStringLiteral("%1: row %2 of %3 has %4 values, the table has %5 columns")
                                    .arg(where)
                                    .arg(r + 1)
                                    .arg(name)
                                    .arg(row.size())
                                    .arg(it->columns.size()));
                it->rows << row;
            }
        }
        // DROP, LOCK, UNLOCK, SET ...: nothing to read.
    }
    return tables;
}

namespace {

// Reads a table's named columns; a missing column refuses the table.
struct Columns
{
    const SqlTable& t;
    QList<int> at;
    QString missing;
    Columns(const SqlTable& table, const QStringList& names) : t(table)
    {
        for (const QString& n : names) {
            at << t.column(n);
            if (at.last() < 0 && missing.isEmpty())
                missing = n;
        }
    }
    QString text(const QList<std::optional<QString>>& row, int i) const
    {
        return row.at(at.at(i)).value_or(QString());
    }
    int number(const QList<std::optional<QString>>& row, int i) const { return text(row, i).toInt(); }
};

} // namespace

Result<Data> readDump(const QByteArray& latin1, const QString& fileName)
{
    auto tables = parseDump(latin1, fileName);
    if (!tables)
        return fail(tables.error());
    Data d;
    auto need = [&](const QString& name, const QStringList& cols, bool required) -> Result<const SqlTable*> {
        auto it = tables->constFind(name.toLower());
        if (it == tables->constEnd()) {
            if (required)
                return fail(QStringLiteral("%1: there is no table %2 (is this the robot house's database?)")
                                .arg(fileName, name));
            return static_cast<const SqlTable*>(nullptr);
        }
        Columns c(*it, cols);
        if (!c.missing.isEmpty())
            return fail(QStringLiteral("%1: the table %2 has no column %3").arg(fileName, name, c.missing));
        return &*it;
    };
    const QStringList seqCols{QStringLiteral("name"),
                              QStringLiteral("priority"),
                              QStringLiteral("interruptable"),
                              QStringLiteral("schedulable"),
                              QStringLiteral("scenario"),
                              QStringLiteral("scenarioDescription"),
                              QStringLiteral("experimentalLocationId")};
    auto seq = need(QStringLiteral("Sequences"), seqCols, true);
    if (!seq)
        return fail(seq.error());
    const Columns sc(**seq, seqCols);
    for (const auto& row : (*seq)->rows)
        d.sequences << Sequence{sc.text(row, 0),        sc.number(row, 1), sc.number(row, 2) != 0,
                                sc.number(row, 3) != 0, sc.text(row, 4),   sc.text(row, 5),
                                sc.number(row, 6)};
    const QStringList ruleCols{QStringLiteral("name"),
                               QStringLiteral("ruleOrder"),
                               QStringLiteral("ruleType"),
                               QStringLiteral("notConnector"),
                               QStringLiteral("andOrConnector"),
                               QStringLiteral("ruleActionText"),
                               QStringLiteral("rule"),
                               QStringLiteral("action"),
                               QStringLiteral("ExperimentalLocationId")};
    auto rules = need(QStringLiteral("ActionRules"), ruleCols, true);
    if (!rules)
        return fail(rules.error());
    const Columns rc(**rules, ruleCols);
    for (const auto& row : (*rules)->rows) {
        const QString type = rc.text(row, 2).trimmed().toUpper();
        d.rules << Rule{rc.text(row, 0),        rc.number(row, 1), type.isEmpty() ? QChar() : type.at(0),
                        rc.number(row, 3) != 0, rc.number(row, 4), rc.text(row, 5),
                        rc.text(row, 6),        rc.text(row, 7),   rc.number(row, 8)};
    }
    std::stable_sort(d.rules.begin(), d.rules.end(), [](const Rule& a, const Rule& b) {
        if (a.house != b.house)
            return a.house < b.house;
        if (a.sequence != b.sequence)
            return a.sequence < b.sequence;
        return a.order < b.order;
    });
    const QStringList sensorCols{QStringLiteral("sensorId"), QStringLiteral("value"),
                                 QStringLiteral("locationId"), QStringLiteral("name"),
                                 QStringLiteral("sensorTypeId")};
    auto sensors = need(QStringLiteral("Sensors"), sensorCols, false);
    if (!sensors)
        return fail(sensors.error());
    if (*sensors) {
        const Columns c(**sensors, sensorCols);
        for (const auto& row : (*sensors)->rows)
            d.sensors << SensorRow{c.number(row, 0), c.text(row, 1), c.number(row, 2),
                                   c.text(row, 3).trimmed(), c.number(row, 4)};
    }
    const QStringList locCols{QStringLiteral("locationId"), QStringLiteral("name"), QStringLiteral("where")};
    auto locations = need(QStringLiteral("Locations"), locCols, false);
    if (!locations)
        return fail(locations.error());
    if (*locations) {
        const Columns c(**locations, locCols);
        for (const auto& row : (*locations)->rows)
            d.locations << LocationRow{c.number(row, 0), c.text(row, 1).trimmed(), c.number(row, 2)};
    }
    return d;
}

Result<Data> loadDump(const QString& path)
{
    auto bytes = jsonfile::read(path, QStringLiteral("database dump"), 32);
    if (!bytes)
        return fail(bytes.error());
    return readDump(*bytes, QFileInfo(path).fileName());
}

} // namespace ts::uh
