#pragma once
// Words: the translation contexts of the sentences core makes for people ("the TV is On", "every day at
// 17:00", "go to the Kitchen", "IF Kettle = On THEN ..."). Core has no window, but its sentences are
// shown in one, so they go through Qt's translation (QCoreApplication::translate, Qt Core); with no
// translation installed they are the English source, which is what files, tests and the command line
// see. Each context groups the sentences that are assembled from one another, for the translators.
// Messages about malformed files (house, behaviour and script files) stay in English: they quote the
// file's English field names and are read by installers (docs/decisions.md).

#include <QCoreApplication>

namespace ts::words {

struct Conditions
{
    Q_DECLARE_TR_FUNCTIONS(ts::Conditions)
};
struct Actions
{
    Q_DECLARE_TR_FUNCTIONS(ts::Actions)
};
struct Time
{
    Q_DECLARE_TR_FUNCTIONS(ts::Time)
};
struct Behaviours
{
    Q_DECLARE_TR_FUNCTIONS(ts::Behaviours)
};
struct Learning
{
    Q_DECLARE_TR_FUNCTIONS(ts::Learning)
};
/// What was being saved or read when a write nobody waits for failed (util/faults.h).
struct Store
{
    Q_DECLARE_TR_FUNCTIONS(ts::Store)
};
/// The simulated house's words (sim/): what the robot is doing, why it could not.
struct Simulation
{
    Q_DECLARE_TR_FUNCTIONS(ts::Simulation)
};

} // namespace ts::words
