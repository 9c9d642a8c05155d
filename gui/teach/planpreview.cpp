#include "gui/teach/planpreview.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/houseindex.h"
#include "gui/session/session.h"

namespace ts::gui {

namespace {

/// One planned step in the robot's voice, with the house's labels.
QString stepWords(const planning::PlanStep& s, Session& session)
{
    const HouseIndex& index = session.houseIndex();
    const HouseModel& names = session.house();
    const HouseObject* o = index.object(s.arg);
    const QString object = o ? shownName(o->labels, o->name) : QString();
    switch (s.op) {
    case planning::Op::MoveTo: {
        const Location* l = index.location(s.arg);
        if (l && l->name.startsWith(QLatin1String("In the "), Qt::CaseInsensitive) && index.roomOf(s.arg))
            return PlanPreview::tr("go into the %1").arg(names.roomLabel(index.roomOf(s.arg)));
        return PlanPreview::tr("go to the %1").arg(names.placeLabel(s.arg));
    }
    case planning::Op::GoToPerson:
        return PlanPreview::tr("come to you");
    case planning::Op::Grasp:
        return PlanPreview::tr("pick up the %1").arg(object);
    case planning::Op::Put:
        return PlanPreview::tr("put the %1 down there").arg(object);
    case planning::Op::Offer:
        return PlanPreview::tr("hand you the %1 on my tray").arg(object);
    case planning::Op::Receive:
        return PlanPreview::tr("ask you to put the %1 on my tray").arg(object);
    }
    return {};
}

/// "a, b and c".
QString joined(const QStringList& parts)
{
    if (parts.size() < 2)
        return parts.value(0);
    return PlanPreview::tr("%1 and %2")
        .arg(parts.mid(0, parts.size() - 1).join(PlanPreview::tr(", ")), parts.last());
}

} // namespace

QStringList PlanPreview::sentences(const Draft& draft, Session& session)
{
    QStringList out;
    const HouseIndex& house = session.houseIndex();
    for (const ActionPtr& a : draft.steps) {
        const auto plan = planNow(a, house);
        if (!plan)
            continue;
        QString what = a->text(house);
        if (!what.isEmpty())
            what[0] = what[0].toUpper();
        if (!plan->found) {
            out << tr("“%1”: as the house is now I could not, because %2. You can save it all the same: I "
                      "plan again each time, and the house may have changed by then.")
                       .arg(what, plan->reason);
            continue;
        }
        if (plan->steps.isEmpty()) {
            out << tr("“%1”: as the house is now there is nothing to do.").arg(what);
            continue;
        }
        QStringList steps;
        for (const planning::PlanStep& s : plan->steps.mid(0, kFirstSteps))
            steps << stepWords(s, session);
        QString sentence = joined(steps);
        if (plan->steps.size() > kFirstSteps)
            sentence = tr("%1 …").arg(sentence);
        out << tr("“%1”: as the house is now I will %2.").arg(what, sentence);
    }
    return out;
}

} // namespace ts::gui
