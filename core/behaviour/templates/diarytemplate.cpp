// The diary template, exactly as the paper gives it (III-C1), with weekdays and the "remind again":
//   sensors   Cond-Reminder (true until said today), Cond-Remind-again (said, not yet answered)
//   ReminderX-reset (80): IF now between midnight and t AND Cond-Reminder = FALSE
//                         SET Cond-Reminder = TRUE, SET Cond-Remind-again = FALSE
//   ReminderX:            IF now >= t [AND it is one of the days] AND Cond-Reminder = TRUE
//                         EXECUTE <other actions>, SAY <text>, SET Cond-Reminder = FALSE, Cond-Remind-again =
//                         TRUE
//   ReminderX-again:      IF Cond-Remind-again has been TRUE for more than n
//                         SAY <text>, SET Cond-Remind-again = FALSE
// With a "remind again", the person can answer (issue 12): each saying also puts the question on the
// robot's screen (the original's tray screen) with "OK, I've done it" and "Not now", whose answers set
// Cond-Answered and Cond-Not-now. ReminderX-answered then clears Cond-Remind-again, so the repeat does
// not come; ReminderX-not-now only notes the answer (the repeat comes as taught).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/templates/templatekind.h"
#include "core/util/words.h"

namespace ts {

namespace {

QString clockText(Millis t)
{
    return housetime::formatTimeOfDay(t).left(t % kMinute == 0 ? 5 : 8);
}

QString answerDone()
{
    return words::Behaviours::tr("OK, I've done it");
}

QString answerNotNow()
{
    return words::Behaviours::tr("Not now");
}

class DiaryTemplate : public TemplateKind
{
public:
    TemplateSpec::Kind kind() const override { return TemplateSpec::Kind::Diary; }

    QStringList problems(const TemplateSpec& s, const HouseIndex&) const override
    {
        QStringList p;
        if (!s.time)
            p << words::Behaviours::tr("there is no time for the reminder");
        else if (*s.time < 0 || *s.time >= kDay)
            p << words::Behaviours::tr("the time of the reminder is not a time of day");
        else if (*s.time < kMinute)
            p << words::Behaviours::tr("a reminder cannot be at midnight itself: choose 00:01 or later");
        if (s.text.trimmed().isEmpty())
            p << words::Behaviours::tr("there are no words for the robot to say");
        for (int d : s.weekdays)
            if (d < 1 || d > 7) {
                p << words::Behaviours::tr("the days of the reminder must be from Monday to Sunday");
                break;
            }
        if (s.repeatAfter < 0 || s.repeatAfter > 12 * kHour)
            p << words::Behaviours::tr("the robot can say it again after at most 12 hours");
        return p;
    }

    QStringList render(const TemplateSpec& s, const HouseIndex& house) const override
    {
        const QString when = s.weekdays.isEmpty() || s.weekdays.size() == 7
                                 ? words::Behaviours::tr("Every day")
                                 : words::Behaviours::tr("On %1").arg(weekdaysText(s.weekdays));
        const QString time = s.time ? clockText(*s.time) : words::Behaviours::tr("(no time)");
        const QString others = tmpl::actionsText(s.actions, house);
        const QString say = words::Behaviours::tr("say %1").arg(quoted(s.text));
        QStringList out{
            words::Behaviours::tr("%1 at %2: %3.")
                .arg(when, time, others.isEmpty() ? say : others + words::Behaviours::tr(" and ") + say)};
        if (s.repeatAfter > 0)
            out << words::Behaviours::tr("If I have not answered, say it again after %1.")
                       .arg(housetime::formatDuration(s.repeatAfter));
        return out;
    }

    Result<QList<Behaviour>> generate(const TemplateSpec& s, GroupBuilder& g) const override
    {
        const HouseIndex& house = g.house();
        const Millis t = *s.time;
        // Made after today's time, the reminder waits for the next occasion instead of firing at once.
        auto reminder = g.semantic(s.name + QStringLiteral(": Cond-Reminder"),
                                   housetime::timeOfDay(g.now()) < t ? 1 : 0, false);
        if (!reminder)
            return fail(reminder.error());
        auto again = g.semantic(s.name + QStringLiteral(": Cond-Remind-again"), 0, false);
        if (!again)
            return fail(again.error());

        // The question stays on the screen while the robot speaks and after (it does not wait for it).
        QList<ActionPtr> asking;
        int answered = 0, notNow = 0;
        if (s.repeatAfter > 0) {
            auto a = g.semantic(s.name + QStringLiteral(": Cond-Answered"), 0, false);
            if (!a)
                return fail(a.error());
            auto n = g.semantic(s.name + QStringLiteral(": Cond-Not-now"), 0, false);
            if (!n)
                return fail(n.error());
            answered = *a;
            notNow = *n;
            RobotQuestion q;
            q.text = s.text;
            q.answers = {{answerDone(), answered}, {answerNotNow(), notNow}};
            asking << makeAsk(q, false);
        }

        Behaviour reset = tmpl::behaviour(s, s.name + QStringLiteral("-reset"), priority::kReset);
        reset.description = words::Behaviours::tr("Re-arms %1 for its next day.").arg(quoted(s.name));
        reset.preconditions << tmpl::make(conditionjson::timeBetween(0, t), house)
                            << tmpl::semanticIs(*reminder, 0, house);
        reset.actions << makeSet(*reminder, 1) << makeSet(*again, 0);

        Behaviour main = tmpl::behaviour(s, s.name, s.priority);
        main.description = render(s, house).join(QLatin1Char(' '));
        main.preconditions << tmpl::make(conditionjson::timeAfter(t), house);
        if (!s.weekdays.isEmpty() && s.weekdays.size() < 7)
            main.preconditions << tmpl::make(conditionjson::weekdays(s.weekdays), house);
        main.preconditions << tmpl::semanticIs(*reminder, 1, house);
        main.actions << s.actions << asking << makeSay(s.text) << makeSet(*reminder, 0) << makeSet(*again, 1);

        QList<Behaviour> out{reset, main};
        if (s.repeatAfter > 0) {
            Behaviour rep = tmpl::behaviour(s, s.name + QStringLiteral("-again"), s.priority);
            rep.description =
                words::Behaviours::tr("Says %1 again when it was not answered.").arg(quoted(s.text));
            rep.preconditions << tmpl::make(
                conditionjson::held(s.repeatAfter, conditionjson::semantic(*again, 1)), house);
            rep.actions << asking << makeSay(s.text) << makeSet(*again, 0);
            out << rep;

            // The reminder's own priority: an answer given while it speaks waits for it to finish (a
            // higher one would break it off, and it would start over and say it again).
            Behaviour heard = tmpl::behaviour(s, s.name + QStringLiteral("-answered"), s.priority);
            heard.description = words::Behaviours::tr("Does not say %1 again: it was answered “%2”.")
                                    .arg(quoted(s.text), answerDone());
            heard.preconditions << tmpl::semanticIs(answered, 1, house);
            heard.actions << makeSet(*again, 0) << makeSet(answered, 0);
            out << heard;

            Behaviour later = tmpl::behaviour(s, s.name + QStringLiteral("-not-now"), s.priority);
            later.description =
                words::Behaviours::tr("Notes the answer “%1” to %2: it is said again as taught.")
                    .arg(answerNotNow(), quoted(s.text));
            later.preconditions << tmpl::semanticIs(notNow, 1, house);
            later.actions << makeSet(notNow, 0);
            out << later;
        }
        return out;
    }
};

} // namespace

std::unique_ptr<TemplateKind> makeDiaryTemplate()
{
    return std::make_unique<DiaryTemplate>();
}

} // namespace ts
