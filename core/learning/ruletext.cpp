// RuleSet in words ("IF ... THEN ... [80%]") and as JSON (what a saved model stores), and read back.
#include "core/learning/ruleset.h"
#include "core/util/words.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace ts::learn {

QString RuleSet::describe(const Rule& rule, const std::vector<Attribute>& attributes,
                          const QStringList& classes)
{
    QStringList parts;
    for (const Condition& c : rule.conditions) {
        const Attribute& a = attributes[static_cast<size_t>(c.attribute)];
        switch (c.op) {
        case Condition::Op::Equal: {
            const int v = static_cast<int>(c.value);
            const QString word = v >= 0 && v < a.values.size() ? a.values[v] : QString::number(c.value);
            parts << QStringLiteral("%1 = %2").arg(
                a.name, QCoreApplication::translate("ts::Values", word.toUtf8().constData()));
            break;
        }
        case Condition::Op::AtMost:
            parts << QStringLiteral("%1 <= %2").arg(a.name, QString::number(c.value));
            break;
        case Condition::Op::Above:
            parts << QStringLiteral("%1 > %2").arg(a.name, QString::number(c.value));
            break;
        }
    }
    const QString then = rule.cls < classes.size() ? classes[rule.cls] : QString::number(rule.cls);
    const QString pct = QString::number(qRound(rule.confidence * 100));
    if (parts.isEmpty())
        return words::Learning::tr("ALWAYS %1 [%2%]", "a rule without conditions").arg(then, pct);
    return words::Learning::tr("IF %1 THEN %2 [%3%]", "a learnt rule")
        .arg(parts.join(words::Learning::tr(" AND ", "between the conditions of a rule")), then, pct);
}

QStringList RuleSet::describeAll(const std::vector<Attribute>& attributes, const QStringList& classes) const
{
    QStringList out;
    for (const Rule& r : m_rules)
        out << describe(r, attributes, classes);
    const QString def = m_default < classes.size() ? classes[m_default] : QString::number(m_default);
    out << words::Learning::tr("OTHERWISE %1 [%2%]", "when no learnt rule fits")
               .arg(def, QString::number(qRound(m_defaultConfidence * 100)));
    return out;
}

QJsonObject RuleSet::toJson() const
{
    QJsonArray rules;
    for (const Rule& r : m_rules) {
        QJsonArray conds;
        for (const Condition& c : r.conditions)
            conds.append(QJsonArray{c.attribute, static_cast<int>(c.op), static_cast<double>(c.value)});
        rules.append(QJsonObject{{QStringLiteral("if"), conds},
                                 {QStringLiteral("then"), r.cls},
                                 {QStringLiteral("covered"), r.covered},
                                 {QStringLiteral("correct"), r.correct},
                                 {QStringLiteral("confidence"), r.confidence}});
    }
    return QJsonObject{{QStringLiteral("rules"), rules},
                       {QStringLiteral("default"), m_default},
                       {QStringLiteral("defaultConfidence"), m_defaultConfidence}};
}

Result<RuleSet> RuleSet::fromJson(const QJsonObject& o, int attributeCount, int classCount)
{
    RuleSet out;
    out.m_classes = classCount;
    out.m_default = o.value(QStringLiteral("default")).toInt(-1);
    out.m_defaultConfidence = o.value(QStringLiteral("defaultConfidence")).toDouble(-1);
    if (out.m_default < 0 || out.m_default >= classCount || out.m_defaultConfidence < 0)
        return fail(QStringLiteral("its answer when no rule applies is missing or not one of its classes"));
    const QJsonArray rules = o.value(QStringLiteral("rules")).toArray();
    for (qsizetype i = 0; i < rules.size(); ++i) {
        const QJsonObject ro = rules[i].toObject();
        Rule r;
        r.cls = ro.value(QStringLiteral("then")).toInt(-1);
        r.covered = ro.value(QStringLiteral("covered")).toDouble();
        r.correct = ro.value(QStringLiteral("correct")).toDouble();
        r.confidence = ro.value(QStringLiteral("confidence")).toDouble(-1);
        if (r.cls < 0 || r.cls >= classCount || r.confidence < 0 || r.confidence > 1)
            return fail(QStringLiteral("rule %1 has no class or no confidence between 0 and 1").arg(i + 1));
        for (const QJsonValue& cv : ro.value(QStringLiteral("if")).toArray()) {
            const QJsonArray ca = cv.toArray();
            Condition c;
            c.attribute = ca.size() == 3 ? ca[0].toInt(-1) : -1;
            const int op = ca.size() == 3 ? ca[1].toInt(-1) : -1;
            c.value = ca.size() == 3 ? static_cast<float>(ca[2].toDouble()) : 0.0f;
            if (c.attribute < 0 || c.attribute >= attributeCount || op < 0 || op > 2)
                return fail(QStringLiteral("rule %1 has a condition on no known attribute").arg(i + 1));
            c.op = static_cast<Condition::Op>(op);
            r.conditions.push_back(c);
        }
        out.m_rules.push_back(std::move(r));
    }
    return out;
}

} // namespace ts::learn
