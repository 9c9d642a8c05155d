#pragma once
// The checking JSON reader of the house file (internal to core/house): each accessor reads one field,
// refuses what is malformed with the field's path ("sensors[3].type: should be text") and keeps the
// first error only, so that the parsing code stays linear. Limits keep a hostile file small.

#include "core/house/shownnames.h"
#include "core/util/plaintext.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QPointF>
#include <QString>
#include <cmath>

namespace ts::housefile::detail {

constexpr double kMaxCoordinate = 1000.0;
constexpr qsizetype kMaxItems = 10000;
constexpr qsizetype kMaxName = 200;

// Collects the first error with its path ("sensors[3].type") and keeps parsing code linear.
class Reader
{
public:
    explicit Reader(QString fileName) : m_file(std::move(fileName)) {}

    bool failed() const { return !m_error.isEmpty(); }
    QString error() const { return m_file + QStringLiteral(": ") + m_error; }
    void fail(const QString& path, const QString& why)
    {
        if (m_error.isEmpty())
            m_error = path.isEmpty() ? why : path + QStringLiteral(": ") + why;
    }

    QJsonArray array(const QJsonObject& o, const QString& key, const QString& path, bool required)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull()) {
            if (required)
                fail(join(path, key), QStringLiteral("is missing"));
            return {};
        }
        if (!v.isArray()) {
            fail(join(path, key), QStringLiteral("should be a list"));
            return {};
        }
        if (v.toArray().size() > kMaxItems)
            fail(join(path, key), QStringLiteral("has more than %1 entries").arg(kMaxItems));
        return v.toArray();
    }

    QJsonObject object(const QJsonValue& v, const QString& path)
    {
        if (!v.isObject()) {
            fail(path, QStringLiteral("should be an object with fields"));
            return {};
        }
        return v.toObject();
    }

    QString text(const QJsonObject& o, const QString& key, const QString& path, bool required,
                 const QString& fallback = {})
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull()) {
            if (required)
                fail(join(path, key), QStringLiteral("is missing"));
            return fallback;
        }
        if (!v.isString()) {
            fail(join(path, key), QStringLiteral("should be text"));
            return fallback;
        }
        const QString s = v.toString().trimmed();
        if (required && s.isEmpty())
            fail(join(path, key), QStringLiteral("is empty"));
        if (s.size() > kMaxName)
            fail(join(path, key), QStringLiteral("is longer than %1 characters").arg(kMaxName));
        if (plaintext::hasUnshowable(s, key == QLatin1String("description")))
            fail(join(path, key), QStringLiteral("has a character that cannot be shown (such as a NUL or a "
                                                 "control character)"));
        else if (plaintext::hasInvisible(s))
            fail(join(path, key),
                 QStringLiteral("has an invisible character or one that turns the writing around "
                                "(such as a zero-width space or a right-to-left override)"));
        return s;
    }

    ShownNames labels(const QJsonObject& o, const QString& path)
    {
        const QJsonValue v = o.value(QStringLiteral("label"));
        if (v.isUndefined() || v.isNull() || failed())
            return {};
        auto parsed = parseLabels(v, join(path, QStringLiteral("label")));
        if (!parsed)
            fail({}, parsed.error());
        return parsed ? *parsed : ShownNames{};
    }

    double number(const QJsonObject& o, const QString& key, const QString& path, bool required,
                  double fallback = 0, double limit = kMaxCoordinate)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull()) {
            if (required)
                fail(join(path, key), QStringLiteral("is missing"));
            return fallback;
        }
        return checkNumber(v, join(path, key), limit);
    }

    double checkNumber(const QJsonValue& v, const QString& path, double limit = kMaxCoordinate)
    {
        if (!v.isDouble()) {
            fail(path, QStringLiteral("should be a number"));
            return 0;
        }
        const double d = v.toDouble();
        if (!std::isfinite(d) || std::abs(d) > limit) {
            fail(path, QStringLiteral("should be a number between -%1 and %1").arg(limit));
            return 0;
        }
        return d;
    }

    int integer(const QJsonObject& o, const QString& key, const QString& path, bool required,
                int fallback = 0)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull()) {
            if (required)
                fail(join(path, key), QStringLiteral("is missing"));
            return fallback;
        }
        const double d = v.toDouble(std::nan(""));
        if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 1e9) {
            fail(join(path, key), QStringLiteral("should be a whole number"));
            return fallback;
        }
        return static_cast<int>(d);
    }

    bool boolean(const QJsonObject& o, const QString& key, const QString& path, bool fallback)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull())
            return fallback;
        if (!v.isBool()) {
            fail(join(path, key), QStringLiteral("should be true or false"));
            return fallback;
        }
        return v.toBool();
    }

    QPointF point(const QJsonValue& v, const QString& path)
    {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 2) {
            fail(path, QStringLiteral("should be a point [x, y] in metres"));
            return {};
        }
        const double x = checkNumber(a[0], path + QStringLiteral("[0]"));
        const double y = checkNumber(a[1], path + QStringLiteral("[1]"));
        return {x, y};
    }

    static QString join(const QString& path, const QString& key)
    {
        return path.isEmpty() ? key : path + QLatin1Char('.') + key;
    }
    static QString at(const QString& list, qsizetype i)
    {
        return QStringLiteral("%1[%2]").arg(list, QString::number(i));
    }

private:
    QString m_file;
    QString m_error;
};

} // namespace ts::housefile::detail
