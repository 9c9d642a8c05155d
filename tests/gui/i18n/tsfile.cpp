#include "tsfile.h"

#include <QFile>
#include <QRegularExpression>
#include <QXmlStreamReader>

namespace ts::test {

TsFile readTs(const QString& path)
{
    TsFile f;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        f.error = QStringLiteral("%1 cannot be read").arg(path);
        return f;
    }
    QXmlStreamReader xml(&file);
    QString context;
    TsMessage m;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("TS")) {
            f.language = xml.attributes().value(QLatin1String("language")).toString();
        } else if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            m = TsMessage{context, {}, {}, {}};
        } else if (name == QLatin1String("source")) {
            m.source = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            m.type = xml.attributes().value(QLatin1String("type")).toString();
            m.translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            f.messages.append(m);
        }
    }
    if (xml.hasError())
        f.error = QStringLiteral("%1: %2 (line %3)").arg(path, xml.errorString()).arg(xml.lineNumber());
    return f;
}

QStringList placeholders(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("%L?(\\d+|n)"));
    QStringList out;
    for (auto it = re.globalMatch(text); it.hasNext();) {
        QString p = it.next().captured(0).remove(QLatin1Char('L'));
        if (!out.contains(p))
            out.append(p);
    }
    out.sort();
    return out;
}

int mnemonics(const QString& text)
{
    int n = 0;
    for (qsizetype i = 0; i + 1 < text.size(); ++i) {
        if (text.at(i) != QLatin1Char('&'))
            continue;
        if (text.at(i + 1) == QLatin1Char('&')) {
            ++i;
            continue;
        }
        if (!text.at(i + 1).isSpace())
            ++n;
    }
    return n;
}

QStringList planVariables(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("\\?[A-Za-z_][A-Za-z0-9_]*"));
    QStringList out;
    for (auto it = re.globalMatch(text); it.hasNext();) {
        const QString v = it.next().captured(0);
        if (!out.contains(v))
            out.append(v);
    }
    out.sort();
    return out;
}

QString problemOf(const TsMessage& m)
{
    if (m.type == QLatin1String("unfinished"))
        return QStringLiteral("not translated yet");
    if (m.type == QLatin1String("obsolete") || m.type == QLatin1String("vanished"))
        return QStringLiteral("no longer in the program (run update_translations)");
    if (m.translation.trimmed().isEmpty())
        return QStringLiteral("the translation is empty");
    if (placeholders(m.source) != placeholders(m.translation))
        return QStringLiteral("places for values differ: %1 in the source, %2 in the translation")
            .arg(placeholders(m.source).join(QLatin1Char(' ')),
                 placeholders(m.translation).join(QLatin1Char(' ')));
    if (planVariables(m.source) != planVariables(m.translation))
        return QStringLiteral(
                   "a planning sentence's variables differ: %1 in the source, %2 in the translation")
            .arg(planVariables(m.source).join(QLatin1Char(' ')),
                 planVariables(m.translation).join(QLatin1Char(' ')));
    if (mnemonics(m.source) != mnemonics(m.translation))
        return QStringLiteral("the keyboard shortcut (&) is missing or doubled");
    return {};
}

} // namespace ts::test
