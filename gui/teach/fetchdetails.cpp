#include "gui/teach/fetchdetails.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/planbridge.h"
#include "core/house/houseobjects.h"
#include "gui/session/session.h"
#include "gui/style/style.h"

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>

namespace ts::gui {

namespace {

/// A label without its leading article, for sorting: the articles of the program's seven languages.
QString withoutArticle(const QString& label)
{
    static const QStringList articles = {
        QStringLiteral("the"), QStringLiteral("le"),  QStringLiteral("la"),  QStringLiteral("les"),
        QStringLiteral("de"),  QStringLiteral("het"), QStringLiteral("der"), QStringLiteral("die"),
        QStringLiteral("das"), QStringLiteral("den"), QStringLiteral("el"),  QStringLiteral("los"),
        QStringLiteral("las"), QStringLiteral("il"),  QStringLiteral("lo"),  QStringLiteral("gli")};
    for (const QChar apostrophe : {QChar(u'\''), QChar(u'\u2019')}) // l'assiette, l’acqua
        if (label.size() > 2 && label.at(1) == apostrophe && label.at(0).toLower() == QLatin1Char('l'))
            return label.mid(2);
    const qsizetype space = label.indexOf(QLatin1Char(' '));
    if (space > 0 && articles.contains(label.left(space), Qt::CaseInsensitive))
        return label.mid(space + 1);
    return label;
}

/// A place at a table (the dining table, the coffee table): where "Carry … to the table" goes.
bool atTable(const HouseModel& house, int placeId)
{
    return houseobjects::surfaceAt(house, placeId).contains(QLatin1String("table"), Qt::CaseInsensitive);
}

void select(QComboBox* c, int id)
{
    if (const int i = c->findData(id); i >= 0)
        c->setCurrentIndex(i);
}

} // namespace

FetchDetails::FetchDetails(Session& session, QWidget* parent) : QWidget(parent), m_session(session)
{
    auto* l = new QVBoxLayout(this);
    m_objectLabel = new QLabel(this);
    m_object = new QComboBox(this);
    m_object->setObjectName(QStringLiteral("objectCombo"));
    m_object->setToolTip(tr("Choose one of the things in the house"));
    m_objectLabel->setBuddy(m_object);
    m_placeLabel = new QLabel(this);
    m_place = new QComboBox(this);
    m_place->setObjectName(QStringLiteral("fetchPlaceCombo"));
    m_place->setToolTip(tr("Choose where in the house it should go"));
    m_placeLabel->setBuddy(m_place);
    m_note = style::note(QString(), this);
    l->addWidget(m_objectLabel);
    l->addWidget(m_object);
    l->addWidget(m_placeLabel);
    l->addWidget(m_place);
    l->addWidget(m_note);
    l->addStretch();
    showKind(Kind::Bring);
}

QList<FetchDetails::Kind> FetchDetails::offered(Session& session)
{
    const HouseIndex& house = session.houseIndex();
    if (house.objects().isEmpty())
        return {};
    auto domain = planbridge::domain(house, planbridge::world(house));
    if (!domain)
        return {};
    QList<Kind> out;
    for (Kind k : {Kind::Bring, Kind::Take, Kind::Serve})
        if (domain->task(actionKind(k)) >= 0)
            out << k;
    return out;
}

QString FetchDetails::actionKind(Kind kind)
{
    switch (kind) {
    case Kind::Bring:
        return QStringLiteral("bring");
    case Kind::Take:
        return QStringLiteral("take");
    case Kind::Serve:
        return QStringLiteral("serve");
    default:
        return {};
    }
}

void FetchDetails::fill()
{
    const int object = this->object();
    const int place = this->place();
    const HouseIndex& index = m_session.houseIndex();
    const HouseModel& names = m_session.house(); // the labels a carer reads
    m_object->clear();
    QList<HouseObject> objects = index.objects();
    // By the label a carer reads, its article aside ("l'assiette" among the a's, "la tasse" the t's).
    std::sort(objects.begin(), objects.end(), [](const HouseObject& a, const HouseObject& b) {
        return withoutArticle(shownName(a.labels, a.name))
                   .localeAwareCompare(withoutArticle(shownName(b.labels, b.name))) < 0;
    });
    for (const HouseObject& o : objects)
        if (index.sensor(o.id))
            m_object->addItem(shownName(o.labels, o.name), o.id);
    m_place->clear();
    QList<Location> places;
    for (const Location& l : index.places())
        if (l.robot && (m_kind != Kind::Serve || atTable(names, l.id)))
            places << l;
    std::sort(places.begin(), places.end(), [&names](const Location& a, const Location& b) {
        return names.placeLabel(a.id).localeAwareCompare(names.placeLabel(b.id)) < 0;
    });
    for (const Location& l : places)
        m_place->addItem(names.placeLabel(l.id), l.id);
    select(m_object, object);
    select(m_place, place);
}

void FetchDetails::showKind(Kind kind)
{
    const bool changed = kind != m_kind;
    m_kind = kind;
    switch (kind) {
    case Kind::Take:
        m_objectLabel->setText(tr("What should I &take?"));
        m_placeLabel->setText(tr("&Where should I take it?"));
        m_note->setText(tr("I put it down there, or hand it over there when my arm cannot."));
        break;
    case Kind::Serve:
        m_objectLabel->setText(tr("What should I carr&y?"));
        m_placeLabel->setText(tr("To which &table?"));
        m_note->setText(tr("I carry it on my tray; what my arm cannot pick up, you put on my tray."));
        break;
    default:
        m_objectLabel->setText(tr("What should I &bring you?"));
        m_note->setText(tr("I look for it where it is at the time, and bring it to wherever you are."));
        break;
    }
    m_placeLabel->setVisible(kind != Kind::Bring);
    m_place->setVisible(kind != Kind::Bring);
    if (changed || m_object->count() == 0)
        fill(); // the tables only for "carry to the table"
}

int FetchDetails::object() const
{
    return m_object->currentData().toInt();
}

int FetchDetails::place() const
{
    return m_kind == Kind::Bring ? 0 : m_place->currentData().toInt();
}

std::optional<FetchDetails::Kind> FetchDetails::load(const ActionPtr& step)
{
    const auto task = plannedTask(step);
    if (!task)
        return std::nullopt;
    std::optional<Kind> kind;
    for (Kind k : {Kind::Bring, Kind::Take, Kind::Serve})
        if (actionKind(k) == task->kind)
            kind = k;
    if (!kind)
        return std::nullopt;
    showKind(*kind);
    select(m_object, task->object);
    select(m_place, task->place);
    return kind;
}

} // namespace ts::gui
