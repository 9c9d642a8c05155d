// What a plan says: the shipped domains' sentences ("because", "no_plan"), listed once for the
// translators, and fillIn(), which says one in the program's language with its ?variables filled by the
// shown names of their values (domain.h).
#include "core/planning/domain.h"

#include <QCoreApplication>
#include <QRegularExpression>

namespace ts::planning {

namespace {

// The shipped files' sentences, for the translators (lupdate reads them here; fillIn() translates). A
// translation keeps every ?variable of its source (a test checks each .ts file).
const char* const kShippedSentences[] = {
    QT_TRANSLATE_NOOP("ts::Planning", "I was already at the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "my arm cannot pick up the ?object, and you are beside it"),
    QT_TRANSLATE_NOOP("ts::Planning",
                      "my arm cannot pick up the ?object, and you are in the room where it is"),
    QT_TRANSLATE_NOOP("ts::Planning",
                      "my arm cannot put the ?object down, so you take it from my tray at the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "my tray was full"),
    QT_TRANSLATE_NOOP("ts::Planning", "nothing I can pick up is left at the ?surface"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object can wait for you at the ?table"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object goes to the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object is already at the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object is to be carried to the ?table on my tray"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object was already on my tray"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object was at the ?place"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object was here at the ?place"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object was on my tray"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object was still at the ?surface"),
    QT_TRANSLATE_NOOP("ts::Planning", "you already have the ?object"),
    QT_TRANSLATE_NOOP("ts::Planning", "you asked for the ?object and you are here"),
    QT_TRANSLATE_NOOP("ts::Planning", "you asked for the ?object at the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "you asked for the ?object"),
    QT_TRANSLATE_NOOP("ts::Planning", "I cannot carry the ?object to the ?table"),
    QT_TRANSLATE_NOOP("ts::Planning", "I cannot clear the ?surface"),
    QT_TRANSLATE_NOOP("ts::Planning", "I cannot hand you the ?object"),
    QT_TRANSLATE_NOOP("ts::Planning", "I cannot put the ?object at the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "I cannot take the ?object to the ?destination"),
    QT_TRANSLATE_NOOP("ts::Planning", "the ?object is not anywhere I can reach"),
};

} // namespace

QStringList shippedSentences()
{
    QStringList out;
    for (const char* s : kShippedSentences)
        out << QString::fromUtf8(s);
    return out;
}

QString fillIn(const QString& said, const QStringList& variables, const QList<int>& values,
               const PlanWorld& world)
{
    static const QRegularExpression var(QStringLiteral("\\?[A-Za-z_][A-Za-z0-9_]*"));
    // Said in the program's language when it is a shipped sentence; anything else as written.
    const QString text = QCoreApplication::translate("ts::Planning", said.toUtf8().constData());
    QString out;
    qsizetype last = 0;
    for (auto it = var.globalMatch(text); it.hasNext();) {
        const auto m = it.next();
        out += text.mid(last, m.capturedStart() - last);
        const int i = static_cast<int>(variables.indexOf(m.captured(0)));
        out += i >= 0 && i < values.size() ? world.nameOf(values[i]) : m.captured(0);
        last = m.capturedEnd();
    }
    return out + text.mid(last);
}

} // namespace ts::planning
