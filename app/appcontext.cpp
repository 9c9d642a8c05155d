#include "appcontext.h"

#include "commands.h"
#include "house/housefile.h"
#include "house/houseinstaller.h"

namespace ts::app {

Result<std::unique_ptr<AppContext>> AppContext::open(const QCommandLineParser& parser, std::unique_ptr<Clock> clock)
{
    auto ctx = std::make_unique<AppContext>();
    ctx->clock = clock ? std::move(clock) : std::make_unique<Clock>();
    ctx->housePath = parser.isSet(houseOption()) ? parser.value(houseOption()) : housefile::builtInPath();
    // Read the house before touching the database, so a bad file changes nothing.
    auto house = housefile::load(ctx->housePath);
    if (!house)
        return fail(house.error());
    ctx->house = std::move(house).value();

    const QString dbPath = parser.isSet(dbOption()) ? parser.value(dbOption()) : Database::defaultPath();
    auto db = Database::open(dbPath);
    if (!db)
        return fail(db.error());
    ctx->db = std::move(db).value();
    ctx->store = std::make_unique<SensorStore>(*ctx->db, *ctx->clock);
    if (Status s = houseinstaller::install(*ctx->db, *ctx->store, ctx->house); !s)
        return fail(s.error());
    return ctx;
}

} // namespace ts::app
