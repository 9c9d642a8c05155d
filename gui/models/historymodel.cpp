#include "gui/models/historymodel.h"

#include "core/behaviour/behaviourservice.h"
#include "core/util/words.h"

#include <QColor>
#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>

namespace ts::gui {

namespace {

// The names the templates give their memory sensors (core/behaviour/templates/).
const QRegularExpression& memorySensor()
{
    // Whatever quotation marks the language puts around a name: “…”, «…», „…“.
    static const QRegularExpression re(QStringLiteral(
        "[\u201C\u00AB\u201E\\\"][^\u201D\u00BB\u201C\\\"]*: (armed|happened|Cond-Reminder|Cond-Remind-again|"
        "Cond-Answered|Cond-Not-now|"
        "times reminded)\\s?[\u201D\u00BB\u201C\\\"]"));
    return re;
}

// A template noting something in its memory: "remember that “X: armed” is False", in English or in the
// window's language (entries keep the language they were written in).
bool isMemoryNote(const QString& detail)
{
    const QString translated = words::Actions::tr("remember that %1 is %2");
    const QString prefix = translated.left(translated.indexOf(QLatin1String("%1")));
    return detail.startsWith(QLatin1String("remember that ")) ||
           (!prefix.trimmed().isEmpty() && detail.startsWith(prefix));
}

} // namespace

HistoryModel::HistoryModel(ActionHistory& history, BehaviourService* service, QObject* parent)
    : QAbstractTableModel(parent), m_history(history), m_service(service)
{
    connect(&m_history, &ActionHistory::recorded, this, &HistoryModel::append);
    if (m_service)
        connect(m_service, &BehaviourService::changed, this, [this] { load(m_from, m_to); });
}

void HistoryModel::refreshNames()
{
    m_names.clear();
    if (!m_service)
        return;
    if (auto list = m_service->userBehaviours())
        for (const UserBehaviour& ub : *list)
            m_names.insert(ub.id, ub.name);
}

void HistoryModel::load(Millis from, Millis to)
{
    refreshNames();
    m_from = from;
    m_to = to;
    m_all.clear();
    m_runReasons.clear();
    m_noticed.clear();
    if (auto list = m_history.between(from, to))
        for (const HistoryEntry& e : *list)
            m_all.append(makeRow(e));
    rebuild();
}

void HistoryModel::showDay(Millis anyTimeThatDay)
{
    const Millis day = housetime::startOfDay(anyTimeThatDay);
    load(day, day + kDay);
}

void HistoryModel::setBehaviourFilter(int userBehaviourId)
{
    if (m_filter == userBehaviourId)
        return;
    m_filter = userBehaviourId;
    rebuild();
}

void HistoryModel::setShowHelpers(bool on)
{
    if (m_showHelpers == on)
        return;
    m_showHelpers = on;
    rebuild();
}

QString HistoryModel::plainReason(const QString& reason)
{
    QStringList kept;
    for (const QString& part : reason.split(QStringLiteral("; "), Qt::SkipEmptyParts))
        if (!memorySensor().match(part).hasMatch())
            kept << part;
    return kept.join(QCoreApplication::translate("ts::gui::HistoryModel", " and "));
}

HistoryModel::Row HistoryModel::makeRow(const HistoryEntry& e)
{
    Row r;
    r.entry = e;
    const QString taught = m_names.value(e.userBehaviourId);
    // A template's own behaviours are called "<taught>-reset", "-noticed", "-again"; a test run is not.
    const bool ofTheGroup = !taught.isEmpty() && e.behaviourName.startsWith(taught);
    r.taught = ofTheGroup ? taught : e.behaviourName;
    const QString part = ofTheGroup ? e.behaviourName.mid(taught.size()) : QString();
    r.part = part == QLatin1String("-again")      ? Part::Repeat
             : part == QLatin1String("-answered") ? Part::Answered
             : part == QLatin1String("-not-now")  ? Part::NotNow
                                                  : Part::Taught;
    const bool answer = r.part == Part::Answered || r.part == Part::NotNow;
    // The person's answer is shown once, as it came; its bookkeeping steps are the robot's own.
    r.helper = (ofTheGroup && !part.isEmpty() && r.part != Part::Repeat && !answer) ||
               (answer && e.event != HistoryEntry::Event::Started) ||
               (e.event == HistoryEntry::Event::Action && isMemoryNote(e.detail));
    if (e.event == HistoryEntry::Event::Started) {
        QString because = plainReason(e.reason);
        // Each run's reason is its own (issue 12, item 8): only what a "whenever" group noticed is
        // lent to the run it starts; a reset's "between 00:00 and 12:00" is no reason for a reminder.
        if (part == QLatin1String("-noticed") && e.userBehaviourId)
            m_noticed.insert(e.userBehaviourId, because);
        else if (r.part == Part::Repeat && because.isEmpty())
            because = tr("you had not answered the reminder yet");
        else if (r.part == Part::Answered)
            because = tr("you answered “%1”").arg(words::Behaviours::tr("OK, I've done it"));
        else if (r.part == Part::NotNow)
            because = tr("you answered “%1”").arg(words::Behaviours::tr("Not now"));
        else if (because.isEmpty() && !r.helper)
            because = m_noticed.value(e.userBehaviourId); // a "whenever": what was noticed
        m_runReasons.insert(e.behaviourName, because);
    }
    r.because = m_runReasons.value(e.behaviourName);
    return r;
}

bool HistoryModel::accepts(const Row& r) const
{
    if (r.helper && !m_showHelpers)
        return false;
    return m_filter == 0 || r.entry.userBehaviourId == m_filter;
}

void HistoryModel::rebuild()
{
    beginResetModel();
    m_rows.clear();
    for (auto it = m_all.crbegin(); it != m_all.crend() && m_rows.size() < kMaxRows; ++it)
        if (accepts(*it))
            m_rows.append(*it);
    endResetModel();
}

void HistoryModel::append(const HistoryEntry& entry)
{
    if (entry.at < m_from || entry.at >= m_to)
        return;
    if (m_names.isEmpty() || (entry.userBehaviourId && !m_names.contains(entry.userBehaviourId)))
        refreshNames();
    const Row r = makeRow(entry);
    m_all.append(r);
    if (!accepts(r))
        return;
    beginInsertRows({}, 0, 0);
    m_rows.prepend(r);
    endInsertRows();
    if (m_rows.size() > kMaxRows) {
        beginRemoveRows({}, int(m_rows.size()) - 1, int(m_rows.size()) - 1);
        m_rows.removeLast();
        endRemoveRows();
    }
}

int HistoryModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int HistoryModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString HistoryModel::whatText(int row) const
{
    const Row& r = m_rows[row];
    const HistoryEntry& e = r.entry;
    const QString name = r.helper ? e.behaviourName : r.taught;
    switch (e.event) {
    case HistoryEntry::Event::Started:
        if (r.part == Part::Answered)
            return tr("Stopped repeating “%1”").arg(name);
        if (r.part == Part::NotNow)
            return tr("Will repeat “%1” as taught").arg(name);
        if (r.part == Part::Repeat)
            return tr("Started “%1” again").arg(name);
        return tr("Started “%1”").arg(name);
    case HistoryEntry::Event::Stopped:
        return tr("Stopped “%1”").arg(name);
    case HistoryEntry::Event::Preempted:
        return tr("Broke off “%1” for something more important").arg(name);
    case HistoryEntry::Event::Completed:
        return tr("Finished “%1”").arg(name);
    case HistoryEntry::Event::Action:
        return e.detail.isEmpty() ? name : e.detail;
    case HistoryEntry::Event::Failed:
        return tr("Could not finish “%1”: %2").arg(name, e.detail);
    }
    return e.detail;
}

QString HistoryModel::whyText(int row) const
{
    const Row& r = m_rows[row];
    const HistoryEntry& e = r.entry;
    const QString because = r.because.isEmpty() ? QString() : tr("because %1").arg(r.because);
    switch (e.event) {
    case HistoryEntry::Event::Started:
        return because;
    case HistoryEntry::Event::Action:
        return e.reason.isEmpty() ? because : e.reason;
    case HistoryEntry::Event::Completed:
        return tr("all its steps are done");
    case HistoryEntry::Event::Stopped:
    case HistoryEntry::Event::Preempted: {
        const QString plain = plainReason(e.reason);
        return plain.isEmpty() ? tr("it had done what it was for") : plain;
    }
    case HistoryEntry::Event::Failed:
        return e.reason;
    }
    return e.reason;
}

QString HistoryModel::fullReason(int row) const
{
    const Row& r = m_rows[row];
    const HistoryEntry& e = r.entry;
    const QDateTime t = housetime::toDateTime(e.at);
    QStringList out;
    out << tr("At %1 on %2: %3.")
               .arg(t.toString(QStringLiteral("HH:mm:ss")),
                    QLocale().toString(t.date(), QStringLiteral("dddd d MMMM")), whatText(row));
    if (m_service && e.userBehaviourId) {
        if (auto ub = m_service->userBehaviour(e.userBehaviourId))
            out << tr("This is “%1”, which you taught me: %2")
                       .arg(ub->name, m_service->render(ub->spec).join(QLatin1Char(' ')));
    }
    switch (e.event) {
    case HistoryEntry::Event::Failed:
        out << tr("It went wrong: %1. Then %2.").arg(e.reason, e.detail);
        break;
    case HistoryEntry::Event::Stopped:
    case HistoryEntry::Event::Preempted:
        out << tr("It stopped because %1.").arg(whyText(row));
        break;
    default:
        if (!r.because.isEmpty())
            out << tr("I did it because %1.").arg(r.because);
        else if (!e.reason.isEmpty() && e.event == HistoryEntry::Event::Action)
            out << tr("This step is %1.").arg(e.reason);
    }
    return out.join(QStringLiteral("\n\n"));
}

QVariant HistoryModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return {};
    const HistoryEntry& e = m_rows[index.row()].entry;
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
        switch (index.column()) {
        case When: {
            const QDateTime t = housetime::toDateTime(e.at);
            return role == Qt::ToolTipRole ? housetime::format(e.at)
                                           : QLocale().dayName(t.date().dayOfWeek(), QLocale::ShortFormat) +
                                                 t.toString(QStringLiteral(" HH:mm:ss"));
        }
        case What:
            return whatText(index.row());
        case Why:
            return whyText(index.row());
        default:
            return {};
        }
    }
    if (role == Qt::ForegroundRole && e.event == HistoryEntry::Event::Failed)
        return QColor(0xa0, 0, 0);
    return {};
}

QVariant HistoryModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case When:
        return tr("When");
    case What:
        return tr("What I did");
    case Why:
        return tr("Why");
    default:
        return {};
    }
}

} // namespace ts::gui
