#pragma once
// Domain: a planning domain as a technician writes it (docs/planning.md): compound tasks, each with its
// methods in the order they are tried; a method has preconditions over the house (PlanState) that bind
// its variables, and the subtasks it expands to, compound or operators (the robot's actions, written
// with a leading "!"). It also says why, so the history can tell a carer why each step was chosen.
//
// loadDomain() refuses, with the field and the reason in plain words, what could never work: an unknown
// task, operator, predicate, object, place or sensor, the wrong number of arguments, a variable used
// before anything binds it, and a method that can never apply (a condition false in every house state,
// or a condition and its own negation). A loaded domain is therefore safe to plan with.

#include "core/planning/planworld.h"
#include "core/util/result.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

namespace ts::planning {

/// The robot's actions the planner can put in a plan.
enum class Op { MoveTo, Grasp, Put, Offer, Receive, GoToPerson };
constexpr int kOpCount = 6;
QString opName(Op op); ///< "!move_to" ...
int opArity(Op op);

/// What a precondition asks of the house.
enum class Pred {
    At,         ///< (at ?object ?place): the object lies at the place
    RobotAt,    ///< (robot_at ?place)
    OnTray,     ///< (on_tray ?object)
    WithPerson, ///< (with_person ?object): the person holds it
    TrayFree,   ///< (tray_free): there is room on the tray
    Graspable,  ///< (graspable ?object): the arm can pick it up
    Object,     ///< (object ?object): any object of the house
    Reachable,  ///< (reachable ?place): a place the robot may drive to
    InRoom,     ///< (in_room ?place ?room)
    SameRoom,   ///< (same_room ?place ?place)
    PersonAt,   ///< (person_at ?place)
    PersonIn,   ///< (person_in ?room)
    NearPerson, ///< (near_person): the robot stands with the person (it went to them, or at their place)
    Sensor,     ///< (sensor "Microwave" "On"): a sensor has a value
    Eq,         ///< (eq ?a ?b)
    Not,        ///< (not c1 c2 ...): no binding makes all of them hold
};

struct Term
{
    bool variable = false;
    int value = 0; ///< the variable's index in its method, or the constant
};

struct Literal
{
    Pred pred = Pred::Eq;
    QList<Term> args;
    double number = 0;    ///< Sensor: the value wanted
    QList<Literal> inner; ///< Not: the conjunction that must have no binding
};

struct SubTask
{
    bool primitive = false;
    Op op = Op::MoveTo; ///< primitive
    int task = -1;      ///< compound: index in Domain::tasks
    QList<Term> args;
};

struct Method
{
    QString name;
    QList<Literal> pre;
    QList<SubTask> subtasks;
    QString because;       ///< "the ?object was on the ?place", variables written as in the file
    QStringList variables; ///< names by index; the task's parameters first
};

struct TaskDef
{
    QString name;
    QStringList params;
    QList<Method> methods;
    QString noPlan; ///< what a carer reads when nothing works ("the ?object is not anywhere I can reach")
};

struct Domain
{
    QString name;
    QString description;
    QList<TaskDef> tasks;

    /// Index of the task, -1 when there is none.
    int task(const QString& name) const;
};

/// Reads and checks a domain; `file` starts the messages ("bring.json: tasks[0].methods[1].pre[0]: ...").
Result<Domain> loadDomain(const QJsonObject& json, const PlanWorld& world, const QString& file);
/// The same from a file on disk or in resources (":/planning/bring.json").
Result<Domain> loadDomainFile(const QString& path, const PlanWorld& world);
/// Several domains into one (tasks of later ones may use earlier ones' tasks); names must not repeat.
Result<Domain> loadDomainFiles(const QStringList& paths, const PlanWorld& world);
/// The domains the program ships (resources/planning).
QStringList shippedDomainFiles();

/// The sentences of the shipped domains ("because", "no_plan"), which fillIn() says in the program's
/// language; a technician's own sentences are said as written. A test checks the list against the files.
QStringList shippedSentences();

/// `text` in the program's language when it is one of shippedSentences(), with each ?variable replaced
/// by the shown name of its value ("the cup was at the Kitchen worktop", "la tasse était à Plan de travail").
QString fillIn(const QString& text, const QStringList& variables, const QList<int>& values,
               const PlanWorld& world);

} // namespace ts::planning
