#include "gui/teach/placepanel.h"

#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "gui/session/session.h"
#include "gui/style/style.h"
#include "gui/teach/whenfields.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSpinBox>

namespace ts::gui {

using namespace whenfields;

PlacePanel::PlacePanel(Session& session, QWidget* parent) : WhenPanel(parent), m_session(session)
{
    auto* form = new QFormLayout(this);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a long label goes above its field, not beside
    m_who = new QComboBox(this);
    m_who->setObjectName(QStringLiteral("whoCombo"));
    m_who->addItem(tr("you are"), QVariant::fromValue(Who::You));
    m_who->addItem(tr("I (the robot) am"), QVariant::fromValue(Who::Robot));
    m_where = new QComboBox(this);
    m_where->setObjectName(QStringLiteral("whereCombo"));
    auto* pickButton = style::bigButton(tr("Show me on the house"), this);
    pickButton->setObjectName(QStringLiteral("pickWhere"));
    pickButton->setToolTip(tr("Click this, then click the place on the picture of the house"));
    m_placeFor = new QCheckBox(tr("for more than"), this);
    m_placeFor->setObjectName(QStringLiteral("placeFor"));
    m_placeForAmount = amountSpin(this, QStringLiteral("placeForAmount"), 30);
    m_placeForUnit = unitCombo(this, QStringLiteral("placeForUnit"));
    auto* forRow = new QHBoxLayout;
    forRow->addWidget(m_placeFor);
    forRow->addWidget(m_placeForAmount);
    forRow->addWidget(m_placeForUnit);
    forRow->addStretch();
    form->addRow(tr("&When:"), m_who);
    form->addRow(tr("In or &at:"), m_where);
    form->addRow(QString(), pickButton);
    form->addRow(QString(), forRow);
    for (QComboBox* c : {m_who, m_where})
        narrow(c);
    connect(m_who, &QComboBox::currentIndexChanged, this, &PlacePanel::refill);
    connect(pickButton, &QPushButton::clicked, this, [this] { emit placeWanted(who() == Who::Robot); });
    connect(m_placeForAmount, &QSpinBox::valueChanged, this, [this] { m_placeFor->setChecked(true); });
}

PlacePanel::Who PlacePanel::who() const
{
    return m_who->currentData().value<Who>();
}

void PlacePanel::refill()
{
    const bool robot = who() == Who::Robot;
    const int current = m_where->currentData().toInt();
    m_where->clear();
    const HouseIndex& house = m_session.houseIndex();
    const HouseModel& names = m_session.house(); // the labels a carer reads
    auto byName = [&names](QList<Location> list) {
        std::sort(list.begin(), list.end(), [&names](const Location& a, const Location& b) {
            return names.placeLabel(a.id).localeAwareCompare(names.placeLabel(b.id)) < 0;
        });
        return list;
    };
    if (!robot)
        for (const Location& r : byName(house.rooms()))
            m_where->addItem(tr("in the %1").arg(names.placeLabel(r.id)), r.id);
    for (const Location& p : byName(house.places()))
        if ((robot && p.robot) || (!robot && p.person && p.kind != QLatin1String("room")))
            m_where->addItem(tr("at the %1").arg(names.placeLabel(p.id)), p.id);
    choose(m_where, current);
}

bool PlacePanel::pick(int placeId)
{
    const int i = m_where->findData(placeId);
    if (placeId == 0 || i < 0)
        return false;
    m_where->setCurrentIndex(i);
    return true;
}

Result<DraftCondition> PlacePanel::condition() const
{
    const int where = m_where->currentData().toInt();
    const Location* l = m_session.houseIndex().location(where);
    if (!l)
        return fail(tr("Please choose the place."));
    const QJsonObject json = who() == Who::Robot                ? conditionjson::robotAt(where)
                             : l->kind == QLatin1String("room") ? conditionjson::personIn(where)
                                                                : conditionjson::personAt(where);
    if (m_placeFor->isChecked()) {
        auto d = duration(m_placeForAmount, m_placeForUnit);
        if (!d)
            return fail(d.error());
        return DraftCondition::sensor(json, DraftCondition::Timing::For, *d);
    }
    return DraftCondition::sensor(json);
}

bool PlacePanel::load(const DraftCondition& c)
{
    const auto where = c.type == DraftCondition::Type::Sensor ? conditionjson::where(c.json) : std::nullopt;
    if (!where)
        return false;
    choose(m_who, QVariant::fromValue(where->who == conditionjson::Where::Who::RobotPlace
                                          ? Who::Robot
                                          : Who::You)); // fills the places
    choose(m_where, where->location);
    if (c.timing == DraftCondition::Timing::For)
        showDuration(m_placeForAmount, m_placeForUnit, c.duration);
    m_placeFor->setChecked(c.timing == DraftCondition::Timing::For);
    return true;
}

} // namespace ts::gui
