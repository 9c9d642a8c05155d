// "wait": do nothing for a while (the original's `sleep`).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"
#include "core/util/words.h"

namespace ts {

namespace {

class WaitAction : public Action
{
public:
    explicit WaitAction(Millis d) : Action(true), m_for(d) {}
    QString kind() const override { return QStringLiteral("wait"); }
    QString text(const HouseIndex&) const override
    {
        return words::Actions::tr("wait %1").arg(housetime::formatDuration(m_for));
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("for"), durationJson(m_for));
        return o;
    }
    ActionStart begin(ActionContext& ctx) const override { return ActionStart::wait(ctx.now + m_for); }

private:
    Millis m_for;
};

} // namespace

ActionPtr makeWait(Millis d)
{
    return std::make_shared<WaitAction>(d);
}

void registerWaitAction(ActionFactory& f)
{
    f.registerKind(
        QStringLiteral("wait"),
        [](const QJsonObject& o, bool, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            auto d = parseDuration(o.value(QStringLiteral("for")), path + QStringLiteral(".for"));
            if (!d)
                return fail(d.error());
            if (*d <= 0 || *d > kDay)
                return fail(
                    QStringLiteral("%1.for: a wait must be longer than nothing and at most a day").arg(path));
            return makeWait(*d);
        });
}

} // namespace ts
