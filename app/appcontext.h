#pragma once
// AppContext: what every command starts from. Opens the database (--db or the default in the
// user's data folder), reads the house (--house or the built-in robot house) and installs it.
// Errors come back as one plain message for the terminal or a dialog.

#include "clock/clock.h"
#include "house/housemodel.h"
#include "store/database.h"
#include "store/sensorstore.h"
#include "util/result.h"

#include <QCommandLineParser>

#include <memory>

namespace ts::app {

struct AppContext
{
    std::unique_ptr<Database> db;
    std::unique_ptr<Clock> clock;
    std::unique_ptr<SensorStore> store;
    HouseModel house;
    QString housePath;

    /// Opens what the command line asks for. `clock` is moved in (a real clock when none is given).
    static Result<std::unique_ptr<AppContext>> open(const QCommandLineParser& parser,
                                                    std::unique_ptr<Clock> clock = nullptr);
};

} // namespace ts::app
