#pragma once
// TsFile: the messages of a Qt Linguist .ts file, read for the tests (context, source, translation,
// whether it is finished), and the checks a finished translation must pass.

#include <QList>
#include <QString>
#include <QStringList>

namespace ts::test {

struct TsMessage
{
    QString context;
    QString source;
    QString translation; ///< numerus forms joined with '\n'
    QString type;        ///< "", "unfinished", "obsolete", "vanished"
};

struct TsFile
{
    QString language;
    QList<TsMessage> messages;
    QString error; ///< why the file could not be read (empty when it was)
};

TsFile readTs(const QString& path);

/// What is wrong with one message's translation, in words (empty when nothing is): unfinished, empty,
/// placeholders %1..%n or a planning sentence's ?variables not the same as the source's, or a different
/// number of "&" shortcuts.
QString problemOf(const TsMessage& m);

/// "%1 %2" -> {"%1", "%2"} (sorted, without repeats).
QStringList placeholders(const QString& text);
/// "the ?object at the ?place" -> {"?object", "?place"} (sorted, without repeats): what fillIn() fills.
QStringList planVariables(const QString& text);
/// Number of keyboard shortcut marks ("&" before a character, "&&" not counted).
int mnemonics(const QString& text);

} // namespace ts::test
