#include "gui/main/behaviourfiles.h"

#include "core/behaviour/behaviourcheck.h"
#include "core/util/jsonfile.h"
#include "gui/session/session.h"

#include <QFileInfo>
#include <QSaveFile>

namespace ts::gui {

BehaviourFiles::Outcome BehaviourFiles::exportTo(const QString& path) const
{
    auto json = m_session.behaviours().exportJson();
    if (!json)
        return {false, tr("The behaviours could not be exported: %1").arg(json.error())};
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(*json) != json->size() || !f.commit())
        return {false, tr("The behaviours could not be written to %1: %2").arg(path, f.errorString())};
    return {true, tr("The behaviours were saved in %1.").arg(QFileInfo(path).fileName())};
}

BehaviourFiles::Outcome BehaviourFiles::importFrom(const QString& path)
{
    auto bytes = jsonfile::read(path, QStringLiteral("behaviours"), 16);
    if (!bytes)
        return {false, tr("Nothing was imported: %1").arg(bytes.error())};
    const QString name = QFileInfo(path).fileName();
    auto root = jsonfile::parseObject(
        *bytes, name, QStringLiteral("a behaviours file is a JSON object, not a list or a value"));
    if (!root)
        return {false, tr("Nothing was imported: %1").arg(root.error())};
    QStringList skills;
    if (auto here = m_session.behaviours().skills())
        for (const Behaviour& b : *here)
            skills << b.name;
    if (const QStringList missing = missingInHome(*root, m_session.houseIndex(), skills); !missing.isEmpty())
        return {false, tr("Nothing was imported: this house lacks what these behaviours use:\n%1")
                           .arg(QStringLiteral("- ") + missing.join(QStringLiteral("\n- ")))};
    auto n = m_session.behaviours().importJson(*bytes, name);
    if (!n)
        return {false, tr("Nothing was imported: %1").arg(n.error())};
    return {true, tr("Imported %n behaviour(s) and skill(s) from %1.", nullptr, *n).arg(name)};
}

} // namespace ts::gui
