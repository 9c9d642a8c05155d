#pragma once
// The versioned schema: an ordered list of migrations. Migration N takes a file from schema version
// N-1 to N. Once a version has been released its migration never changes; changes go into a new one.

#include <QStringList>
#include <vector>

namespace ts::schema {

struct Migration
{
    int version;
    const char* summary;
    QStringList statements;
};

const std::vector<Migration>& migrations();
int latestVersion();

} // namespace ts::schema
