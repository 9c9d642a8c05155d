// "tell_carer": a message to a named contact (paper III-B8), put in the outbox.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/outbox.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

namespace ts {

namespace {

class TellCarerAction : public Action
{
public:
    TellCarerAction(QString contact, QString message)
        : Action(true), m_contact(std::move(contact)), m_message(std::move(message))
    {
    }
    QString kind() const override { return QStringLiteral("tell_carer"); }
    QString text(const HouseIndex&) const override
    {
        return words::Actions::tr("send %1 to %2").arg(quoted(m_message), m_contact);
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("contact"), m_contact);
        o.insert(QStringLiteral("message"), m_message);
        return o;
    }
    ActionStart begin(ActionContext& ctx) const override
    {
        if (!ctx.outbox)
            return ActionStart::failed(words::Actions::tr("there is no outbox to send messages from"));
        auto r = ctx.outbox->send(ctx.now, m_contact, m_message, ctx.behaviourName);
        if (!r)
            return ActionStart::failed(r.error());
        ActionStart done = ActionStart::done();
        if (r->heldBack)
            done.note = words::Actions::tr("not sent again: the same message went to %1 at %2")
                            .arg(m_contact, housetime::formatTimeOfDay(r->previousAt).left(5));
        return done;
    }

private:
    QString m_contact, m_message;
};

} // namespace

ActionPtr makeTellCarer(const QString& contact, const QString& message)
{
    return std::make_shared<TellCarerAction>(contact, message);
}

void registerCarerAction(ActionFactory& f)
{
    f.registerKind(
        QStringLiteral("tell_carer"),
        [](const QJsonObject& o, bool, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            const QString contact = o.value(QStringLiteral("contact")).toString().trimmed();
            const QString message = o.value(QStringLiteral("message")).toString().trimmed();
            if (contact.isEmpty())
                return fail(QStringLiteral("%1.contact: who should be told is missing").arg(path));
            if (message.isEmpty())
                return fail(QStringLiteral("%1.message: the message is empty").arg(path));
            if (const QString why = plaintext::nameProblem(contact, QStringLiteral("the contact's name"));
                !why.isEmpty())
                return fail(QStringLiteral("%1.contact: %2").arg(path, why));
            if (message.size() > plaintext::kMaxWords || plaintext::hasUnshowable(message, true) ||
                plaintext::hasInvisible(message))
                return fail(
                    QStringLiteral(
                        "%1.message: please write the message again, in at most %2 letters of plain text")
                        .arg(path, QString::number(plaintext::kMaxWords)));
            return makeTellCarer(contact, message);
        });
}

} // namespace ts
