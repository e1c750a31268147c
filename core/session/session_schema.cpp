#include "core/session/session_schema.h"

#include "core/session/telemetry_columns.h"

namespace needlesteer {

namespace {

std::string telemetryTableSql() {
    std::string sql = "CREATE TABLE telemetry (";
    bool first = true;
    for (const auto& column : telemetryColumns()) {
        sql += first ? "" : ", ";
        sql += column.name;
        sql += column.type == ColumnType::Real ? " REAL NOT NULL" : " INTEGER NOT NULL";
        first = false;
    }
    return sql + ");";
}

std::string columnList() {
    std::string list;
    for (const auto& column : telemetryColumns()) {
        list += list.empty() ? "" : ", ";
        list += column.name;
    }
    return list;
}

}  // namespace

void createSessionSchema(SqliteDatabase& db) {
    db.exec("PRAGMA application_id = " + std::to_string(kSessionApplicationId) + ";" +
                "PRAGMA user_version = " + std::to_string(kSessionSchemaVersion) + ";",
            "setting the schema version");
    db.exec(
        "BEGIN;"
        "CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);" +
            telemetryTableSql() +
            "CREATE INDEX telemetry_by_time ON telemetry (t_s);"
            "CREATE TABLE events (id INTEGER PRIMARY KEY, t_s REAL NOT NULL,"
            " kind TEXT NOT NULL, payload TEXT NOT NULL);"
            "CREATE INDEX events_by_time ON events (t_s);"
            // Frame metadata apart from the JPEG bytes: listing the frames for a timeline
            // then reads a few pages, not every image.
            "CREATE TABLE frames (id INTEGER PRIMARY KEY, t_s REAL NOT NULL,"
            " frame_index INTEGER NOT NULL, width INTEGER NOT NULL, height INTEGER NOT NULL,"
            " encoding TEXT NOT NULL, bytes INTEGER NOT NULL);"
            "CREATE INDEX frames_by_time ON frames (t_s);"
            "CREATE TABLE frame_data (frame_id INTEGER PRIMARY KEY, data BLOB NOT NULL);"
            "CREATE TABLE batches (id INTEGER PRIMARY KEY, committed_utc TEXT NOT NULL,"
            " last_t_s REAL, telemetry_total INTEGER NOT NULL, frames_total INTEGER NOT NULL,"
            " events_total INTEGER NOT NULL, telemetry_dropped INTEGER NOT NULL,"
            " frames_dropped INTEGER NOT NULL, events_dropped INTEGER NOT NULL);"
            "COMMIT;",
        "creating the session tables");
}

std::string telemetryInsertSql() {
    std::string placeholders;
    for (std::size_t i = 0; i < telemetryColumns().size(); ++i) {
        placeholders += i == 0 ? "?" : ", ?";
    }
    return "INSERT INTO telemetry (" + columnList() + ") VALUES (" + placeholders + ")";
}

std::string telemetrySelectSql() {
    return "SELECT " + columnList() + " FROM telemetry";
}

}  // namespace needlesteer
