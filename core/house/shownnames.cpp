#include "core/house/shownnames.h"

#include "core/util/plaintext.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QRegularExpression>

namespace ts {

QString currentLanguage()
{
    const QString name = QLocale().name(); // "nb_NO", "fr_FR", "C"
    return name == QLatin1String("C") ? QStringLiteral("en") : name.section(QLatin1Char('_'), 0, 0);
}

QString shownName(const ShownNames& labels, const QString& fallback, const QString& language)
{
    if (labels.isEmpty())
        return fallback;
    const QString lang = language.isEmpty() ? currentLanguage() : language;
    for (const QString& key : {lang, lang.section(QLatin1Char('-'), 0, 0), QString(), QStringLiteral("en")})
        if (const auto it = labels.find(key); it != labels.end())
            return *it;
    return fallback;
}

namespace housefile {

namespace {

QString checkText(const QJsonValue& v, const QString& path, QString* error)
{
    if (!v.isString()) {
        *error = path + QStringLiteral(": should be text");
        return {};
    }
    const QString s = v.toString().trimmed();
    if (s.isEmpty())
        *error = path + QStringLiteral(": is empty");
    else if (s.size() > 200)
        *error = path + QStringLiteral(": is longer than 200 characters");
    else if (plaintext::hasUnshowable(s))
        *error = path + QStringLiteral(
                            ": has a character that cannot be shown (such as a NUL or a control character)");
    else if (plaintext::hasInvisible(s))
        *error = path +
                 QStringLiteral(": has an invisible character or one that turns the writing around (such as "
                                "a zero-width space or a right-to-left override)");
    return s;
}

} // namespace

Result<ShownNames> parseLabels(const QJsonValue& value, const QString& path)
{
    ShownNames labels;
    QString error;
    if (value.isString()) {
        labels.insert(QString(), checkText(value, path, &error));
    } else if (value.isObject()) {
        static const QRegularExpression code(QStringLiteral("^[a-z]{2,3}(-[A-Za-z0-9]{2,8})?$"));
        const QJsonObject o = value.toObject();
        if (o.isEmpty())
            error = path + QStringLiteral(": needs at least one language, such as {\"en\": \"Kitchen\"}");
        for (auto it = o.begin(); it != o.end() && error.isEmpty(); ++it) {
            if (!code.match(it.key()).hasMatch()) {
                error = path + QStringLiteral(
                                   ": \"%1\" is not a language code (use codes such as en, fr, nb, pt-BR)")
                                   .arg(it.key().left(20));
                break;
            }
            labels.insert(it.key(), checkText(it.value(), path + QLatin1Char('.') + it.key(), &error));
        }
    } else {
        error = path + QStringLiteral(
                           ": should be text, or languages with their text, such as {\"en\": \"Kitchen\", "
                           "\"fr\": \"Cuisine\"}");
    }
    if (!error.isEmpty())
        return fail(error);
    return labels;
}

QJsonValue serialiseLabels(const ShownNames& labels)
{
    if (labels.size() == 1 && labels.contains(QString()))
        return labels.value(QString());
    QJsonObject o;
    for (auto it = labels.begin(); it != labels.end(); ++it) {
        if (it.key().isEmpty() && labels.contains(QStringLiteral("en")))
            continue; // English is the text for every other language too, as the file had it
        o.insert(it.key().isEmpty() ? QStringLiteral("en") : it.key(), it.value());
    }
    return o;
}

StoredLabels labelsFromHouseJson(const QByteArray& json)
{
    StoredLabels out;
    const QJsonObject house = QJsonDocument::fromJson(json).object();
    auto read = [&house](const char* list, QHash<int, ShownNames>& into) {
        for (const QJsonValue& v : house.value(QLatin1String(list)).toArray()) {
            const QJsonObject o = v.toObject();
            if (!o.contains(QStringLiteral("label")))
                continue;
            if (auto labels = parseLabels(o.value(QStringLiteral("label")), QString()); labels)
                into.insert(o.value(QStringLiteral("id")).toInt(), *labels);
        }
    };
    read("rooms", out.rooms);
    read("places", out.places);
    read("sensors", out.sensors);
    return out;
}

QStringList thingLooks()
{
    return {QStringLiteral("tv"),       QStringLiteral("kettle"),     QStringLiteral("microwave"),
            QStringLiteral("fridge"),   QStringLiteral("cooker"),     QStringLiteral("toaster"),
            QStringLiteral("coffee"),   QStringLiteral("dishwasher"), QStringLiteral("lamp"),
            QStringLiteral("computer"), QStringLiteral("plug"),       QStringLiteral("door"),
            QStringLiteral("cupboard"), QStringLiteral("drawer"),     QStringLiteral("tap"),
            QStringLiteral("shower"),   QStringLiteral("toilet"),     QStringLiteral("doorbell")};
}

} // namespace housefile
} // namespace ts
