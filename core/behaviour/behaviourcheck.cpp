#include "core/behaviour/behaviourcheck.h"

#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/util/words.h"

#include <QJsonArray>
#include <QMap>

namespace ts {

namespace {

struct Walk
{
    const HouseIndex& house;
    QSet<QString> skills;               ///< lower case: here or in the file
    QMap<QString, QStringList> missing; ///< what -> used by

    void note(const QString& what, const QString& by)
    {
        QStringList& users = missing[what];
        if (!users.contains(by))
            users << by;
    }

    static QString shown(const QJsonValue& v)
    {
        return v.isString() ? quoted(v.toString()) : QString::number(v.toInt());
    }

    void visit(const QJsonValue& v, const QString& by)
    {
        if (v.isArray()) {
            for (const QJsonValue& item : v.toArray())
                visit(item, by);
            return;
        }
        if (!v.isObject())
            return;
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            const QString& k = it.key();
            const QJsonValue& x = it.value();
            const bool ref = x.isString() || x.isDouble();
            if (ref && (k == QLatin1String("sensor") || k == QLatin1String("asking") ||
                        k == QLatin1String("activity"))) {
                if (!house.sensorRef(x, k))
                    note(words::Behaviours::tr("the sensor %1").arg(shown(x)), by);
            } else if (ref && k == QLatin1String("place")) {
                if (!house.locationRef(x, k, {}))
                    note(words::Behaviours::tr("the place %1").arg(shown(x)), by);
            } else if (ref && k == QLatin1String("room")) {
                if (!house.locationRef(x, k, QStringLiteral("room")))
                    note(words::Behaviours::tr("the room %1").arg(shown(x)), by);
            } else if (x.isString() && k == QLatin1String("skill")) {
                if (!skills.contains(x.toString().toLower()))
                    note(words::Behaviours::tr("the skill %1").arg(quoted(x.toString())), by);
            } else {
                visit(x, by);
            }
        }
    }
};

} // namespace

QStringList missingInHome(const QJsonObject& file, const HouseIndex& house, const QStringList& skillsHere)
{
    Walk w{house, {}, {}};
    for (const QString& s : skillsHere)
        w.skills.insert(s.toLower());
    for (const QJsonValue& s : file.value(QStringLiteral("skills")).toArray())
        w.skills.insert(s.toObject().value(QStringLiteral("name")).toString().toLower());
    for (const QString& part :
         {QStringLiteral("user_behaviours"), QStringLiteral("skills"), QStringLiteral("behaviours")})
        for (const QJsonValue& b : file.value(part).toArray())
            w.visit(b, quoted(b.toObject().value(QStringLiteral("name")).toString()));
    QStringList out;
    for (auto it = w.missing.cbegin(); it != w.missing.cend(); ++it)
        out << words::Behaviours::tr("%1 (used by %2)").arg(it.key(), it.value().join(QStringLiteral(", ")));
    return out;
}

} // namespace ts
