#include "gui/teach/doingpanel.h"

#include "core/behaviour/conditionjson.h"
#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/whenfields.h"

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>

namespace ts::gui {

DoingPanel::DoingPanel(Session& session, QWidget* parent) : WhenPanel(parent), m_session(session)
{
    auto* l = new QVBoxLayout(this);
    auto* label = new QLabel(tr("When I &see you:"), this);
    m_activity = new QComboBox(this);
    m_activity->setObjectName(QStringLiteral("activityCombo"));
    label->setBuddy(m_activity);
    m_noActivities = style::note(tr("You have not shown me anything you do yet. Use “Show Me” in the main "
                                    "window to show me, for example, how you prepare food; then it "
                                    "appears here."),
                                 this);
    m_noActivities->setObjectName(QStringLiteral("noActivities"));
    l->addWidget(label);
    l->addWidget(m_activity);
    l->addWidget(m_noActivities);
    l->addStretch();
    whenfields::narrow(m_activity);
}

void DoingPanel::refill()
{
    m_activity->clear();
    for (const SensorState& s : m_session.sensors().all())
        if (s.kind == SensorKind::Activity)
            m_activity->addItem(tr("“%1”").arg(s.name), s.id);
    const bool none = m_activity->count() == 0;
    m_activity->setVisible(!none);
    m_noActivities->setVisible(none);
}

Result<DraftCondition> DoingPanel::condition() const
{
    const int activity = m_activity->currentData().toInt();
    if (activity == 0)
        return fail(tr("You have not shown me anything you do yet, so I cannot wait for it."));
    return DraftCondition::sensor(conditionjson::activity(activity));
}

bool DoingPanel::load(const DraftCondition& c)
{
    if (c.type != DraftCondition::Type::Sensor || !conditionjson::isActivity(c.json))
        return false;
    whenfields::choose(m_activity, c.json.value(QStringLiteral("activity")).toInt());
    return true;
}

} // namespace ts::gui
