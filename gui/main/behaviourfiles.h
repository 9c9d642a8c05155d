#pragma once
// BehaviourFiles: File > Export behaviours… and File > Import behaviours… (docs/behaviour-format.md).
// Export writes the whole file or nothing; import first lists, in plain words, every sensor, place,
// room and skill the file uses that this house lacks, and then imports all of it or none.

#include <QObject>
#include <QString>

namespace ts::gui {

class Session;

class BehaviourFiles : public QObject
{
    Q_OBJECT
public:
    explicit BehaviourFiles(Session& session, QObject* parent = nullptr) : QObject(parent), m_session(session)
    {
    }

    struct Outcome
    {
        bool ok = false;
        QString message; ///< translated, for the window
    };
    Outcome exportTo(const QString& path) const;
    Outcome importFrom(const QString& path);

private:
    Session& m_session;
};

} // namespace ts::gui
