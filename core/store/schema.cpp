#include "core/store/schema.h"

namespace ts::schema {

namespace {

// Version 1: the house ontology of the paper's III-B1 and III-B3.
QStringList houseOntology()
{
    return {
        QStringLiteral("CREATE TABLE house_info (key TEXT PRIMARY KEY, value TEXT NOT NULL)"),
        // Rooms and named places; a place nests in a room through parent_id (the original `where`).
        QStringLiteral("CREATE TABLE locations ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL,"
                       " kind TEXT NOT NULL CHECK (kind IN ('house','room','place')),"
                       " parent_id INTEGER REFERENCES locations(id) ON DELETE SET NULL,"
                       " x REAL, y REAL,"
                       " orientation REAL,"
                       " valid_robot INTEGER NOT NULL DEFAULT 0,"
                       " valid_person INTEGER NOT NULL DEFAULT 0)"),
        // Every sensor, physical or not, is one row (III-B3). Values are numbers: 0/1 for two-state
        // sensors (shown with active_word / inactive_word), a location id for location sensors.
        QStringLiteral(
            "CREATE TABLE sensors ("
            " id INTEGER PRIMARY KEY,"
            " name TEXT NOT NULL,"
            " kind TEXT NOT NULL CHECK (kind IN ('physical','robot','location','semantic','activity')),"
            " type TEXT NOT NULL,"
            " location_id INTEGER REFERENCES locations(id) ON DELETE SET NULL,"
            " value REAL NOT NULL DEFAULT 0,"
            " previous_value REAL NOT NULL DEFAULT 0,"
            " changed_at INTEGER NOT NULL DEFAULT 0,"
            " last_active_value REAL,"
            " last_active_at INTEGER,"
            " active_word TEXT NOT NULL DEFAULT 'On',"
            " inactive_word TEXT NOT NULL DEFAULT 'Off',"
            " momentary INTEGER NOT NULL DEFAULT 0,"
            " x REAL, y REAL,"
            " text TEXT)"),
        QStringLiteral("CREATE INDEX sensors_by_kind ON sensors(kind)"),
        // The history (III-B3): one row per change. The covering index answers "value at time T"
        // and "had value V within D" with one index seek, however long the log grows.
        QStringLiteral("CREATE TABLE sensor_log ("
                       " id INTEGER PRIMARY KEY,"
                       " sensor_id INTEGER NOT NULL,"
                       " at INTEGER NOT NULL,"
                       " value REAL NOT NULL)"),
        QStringLiteral("CREATE INDEX sensor_log_by_sensor_time ON sensor_log(sensor_id, at, value)"),
        QStringLiteral("CREATE INDEX sensor_log_by_time ON sensor_log(at)"),
        // People and the robot are known by the sensors that say where they are.
        QStringLiteral("CREATE TABLE people ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL,"
                       " room_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL,"
                       " place_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL)"),
        QStringLiteral("CREATE TABLE robots ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL,"
                       " place_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL,"
                       " room_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL,"
                       " tray_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL,"
                       " tray_full_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL,"
                       " speaking_sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL)"),
    };
}

// Version 2: procedural memory (III-B4 to III-B11): behaviours, their preconditions and actions, the
// user-level behaviour each was generated from, and the action history for review.
QStringList behaviours()
{
    return {
        // What the person taught, as they said it (template name + its fields as JSON), and the
        // semantic sensors made for it (comma-separated ids), removed with it.
        QStringLiteral("CREATE TABLE user_behaviours ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL UNIQUE COLLATE NOCASE,"
                       " template TEXT NOT NULL,"
                       " spec TEXT NOT NULL,"
                       " enabled INTEGER NOT NULL DEFAULT 1,"
                       " sensor_ids TEXT NOT NULL DEFAULT '',"
                       " created_at INTEGER NOT NULL DEFAULT 0,"
                       " updated_at INTEGER NOT NULL DEFAULT 0)"),
        // Executable behaviours; skills are behaviours too (is_skill), callable from other behaviours.
        QStringLiteral("CREATE TABLE behaviours ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL UNIQUE,"
                       " user_behaviour_id INTEGER REFERENCES user_behaviours(id) ON DELETE CASCADE,"
                       " priority INTEGER NOT NULL DEFAULT 30,"
                       " interruptible INTEGER NOT NULL DEFAULT 1,"
                       " enabled INTEGER NOT NULL DEFAULT 1,"
                       " is_skill INTEGER NOT NULL DEFAULT 0,"
                       " description TEXT NOT NULL DEFAULT '')"),
        // Structured form (JSON) beside its plain text and compiled SQL, as the original kept both.
        QStringLiteral("CREATE TABLE preconditions ("
                       " id INTEGER PRIMARY KEY,"
                       " behaviour_id INTEGER NOT NULL REFERENCES behaviours(id) ON DELETE CASCADE,"
                       " ord INTEGER NOT NULL,"
                       " spec TEXT NOT NULL,"
                       " text TEXT NOT NULL,"
                       " sql TEXT NOT NULL)"),
        QStringLiteral("CREATE INDEX preconditions_by_behaviour ON preconditions(behaviour_id, ord)"),
        QStringLiteral("CREATE TABLE actions ("
                       " id INTEGER PRIMARY KEY,"
                       " behaviour_id INTEGER NOT NULL REFERENCES behaviours(id) ON DELETE CASCADE,"
                       " ord INTEGER NOT NULL,"
                       " spec TEXT NOT NULL,"
                       " text TEXT NOT NULL,"
                       " wait INTEGER NOT NULL DEFAULT 1)"),
        QStringLiteral("CREATE INDEX actions_by_behaviour ON actions(behaviour_id, ord)"),
        // Episodic memory of the robot: every start, stop, pre-emption, completion and action.
        QStringLiteral("CREATE TABLE action_history ("
                       " id INTEGER PRIMARY KEY,"
                       " at INTEGER NOT NULL,"
                       " behaviour_id INTEGER,"
                       " behaviour_name TEXT NOT NULL DEFAULT '',"
                       " user_behaviour_id INTEGER,"
                       " event TEXT NOT NULL,"
                       " detail TEXT NOT NULL DEFAULT '',"
                       " reason TEXT NOT NULL DEFAULT '')"),
        QStringLiteral("CREATE INDEX action_history_by_time ON action_history(at)"),
        // Messages to carers (III-B8), kept whether or not a delivery channel took them.
        QStringLiteral("CREATE TABLE outbox ("
                       " id INTEGER PRIMARY KEY,"
                       " at INTEGER NOT NULL,"
                       " contact TEXT NOT NULL,"
                       " message TEXT NOT NULL,"
                       " behaviour_name TEXT NOT NULL DEFAULT '',"
                       " status TEXT NOT NULL DEFAULT 'queued',"
                       " delivered_at INTEGER)"),
    };
}

// Version 3: Show Me (III-C2 to III-C5): activities, recordings, labelled samples, learnt models.
QStringList learning()
{
    return {
        QStringLiteral("CREATE TABLE activities ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL UNIQUE COLLATE NOCASE,"
                       " parent_id INTEGER REFERENCES activities(id) ON DELETE CASCADE,"
                       " sensor_id INTEGER REFERENCES sensors(id) ON DELETE SET NULL,"
                       " created_at INTEGER NOT NULL DEFAULT 0)"),
        QStringLiteral("CREATE TABLE recordings ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL,"
                       " negative INTEGER NOT NULL DEFAULT 0,"
                       " started_at INTEGER NOT NULL,"
                       " ended_at INTEGER)"),
        // One sampled sensor vector (JSON object sensor id -> value, or a packed blob) per row.
        QStringLiteral("CREATE TABLE samples ("
                       " id INTEGER PRIMARY KEY,"
                       " recording_id INTEGER NOT NULL REFERENCES recordings(id) ON DELETE CASCADE,"
                       " at INTEGER NOT NULL,"
                       " vector BLOB NOT NULL)"),
        QStringLiteral("CREATE INDEX samples_by_recording ON samples(recording_id, at)"),
        QStringLiteral("CREATE TABLE sample_labels ("
                       " sample_id INTEGER NOT NULL REFERENCES samples(id) ON DELETE CASCADE,"
                       " activity_id INTEGER NOT NULL REFERENCES activities(id) ON DELETE CASCADE,"
                       " PRIMARY KEY (sample_id, activity_id)) WITHOUT ROWID"),
        QStringLiteral("CREATE INDEX sample_labels_by_activity ON sample_labels(activity_id)"),
        QStringLiteral("CREATE TABLE models ("
                       " activity_id INTEGER PRIMARY KEY REFERENCES activities(id) ON DELETE CASCADE,"
                       " trained_at INTEGER NOT NULL,"
                       " model TEXT NOT NULL,"
                       " rules_text TEXT NOT NULL DEFAULT '')"),
    };
}

// Version 4: the robot's memory in pictures (paper III-B1, episodic images): a small PNG of the
// house at the moment of a history entry, removed with its entry. Bounded by ActionHistory.
QStringList historyPictures()
{
    return {
        QStringLiteral("CREATE TABLE history_pictures ("
                       " history_id INTEGER PRIMARY KEY REFERENCES action_history(id) ON DELETE CASCADE,"
                       " png BLOB NOT NULL)"),
    };
}

// Version 5: the person's choices that are not the house's (how long the detailed sensor log is
// kept: store/logretention).
QStringList settings()
{
    return {
        QStringLiteral("CREATE TABLE settings (key TEXT PRIMARY KEY, value TEXT NOT NULL)"),
    };
}

// Version 6: a sensor the house no longer has is retired, not deleted: its row moves here and its
// whole history stays in sensor_log; conditions and lists, which read `sensors`, no longer see it,
// and it moves back, history and all, if a later house file has it again.
QStringList retiredSensors()
{
    return {
        QStringLiteral("CREATE TABLE retired_sensors ("
                       " id INTEGER PRIMARY KEY,"
                       " name TEXT NOT NULL,"
                       " kind TEXT NOT NULL,"
                       " type TEXT NOT NULL,"
                       " location_id INTEGER,"
                       " value REAL NOT NULL DEFAULT 0,"
                       " previous_value REAL NOT NULL DEFAULT 0,"
                       " changed_at INTEGER NOT NULL DEFAULT 0,"
                       " last_active_value REAL,"
                       " last_active_at INTEGER,"
                       " active_word TEXT NOT NULL DEFAULT 'On',"
                       " inactive_word TEXT NOT NULL DEFAULT 'Off',"
                       " momentary INTEGER NOT NULL DEFAULT 0,"
                       " x REAL, y REAL,"
                       " text TEXT,"
                       " retired_at INTEGER NOT NULL,"
                       " house TEXT NOT NULL DEFAULT '')"),
    };
}

// Version 7: a behaviour may act once per occasion (until its conditions have been false again).
QStringList oncePerOccasion()
{
    return {
        QStringLiteral("ALTER TABLE behaviours ADD COLUMN once_per_occasion INTEGER NOT NULL DEFAULT 0"),
    };
}

} // namespace

const std::vector<Migration>& migrations()
{
    static const std::vector<Migration> all = {
        {1, "house ontology: locations, sensors, sensor log, people, robots", houseOntology()},
        {2, "behaviours, preconditions, actions, action history, outbox", behaviours()},
        {3, "activities, recordings, samples, models", learning()},
        {4, "pictures of the house for the action history", historyPictures()},
        {5, "settings: how long the detailed sensor log is kept", settings()},
        {6, "retired sensors: kept with their history when the house drops them", retiredSensors()},
        {7, "behaviours that act once per occasion", oncePerOccasion()},
    };
    return all;
}

int latestVersion()
{
    return migrations().back().version;
}

} // namespace ts::schema
