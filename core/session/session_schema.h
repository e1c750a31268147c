#pragma once

#include <cstdint>
#include <string>

#include "core/session/sqlite_handle.h"

// The session database's schema (docs/session-format.md): the version this build writes
// and reads, the SQLite application id that marks a file as a needlesteer session, and the
// meta keys.
namespace needlesteer {

// Bump on any change a reader of the previous version could misread; readers refuse a
// newer version with a message saying so.
inline constexpr int kSessionSchemaVersion = 1;
// PRAGMA application_id: "NSES" in ASCII.
inline constexpr std::int32_t kSessionApplicationId = 0x4E534553;
inline constexpr const char* kSessionFormat = "needlesteer.session";

namespace meta {
inline constexpr const char* kFormat = "format";
inline constexpr const char* kSchemaVersion = "schema_version";
inline constexpr const char* kSoftwareVersion = "software_version";
inline constexpr const char* kCreatedUtc = "created_utc";
inline constexpr const char* kSource = "source";
inline constexpr const char* kScenarioName = "scenario_name";
inline constexpr const char* kScenarioJson = "scenario_json";
inline constexpr const char* kCalibrationJson = "calibration_json";
inline constexpr const char* kPixelsPerMm = "pixels_per_mm";
inline constexpr const char* kControlRateHz = "control_rate_hz";
inline constexpr const char* kState = "state";  // "running" until a clean close, then "complete"
inline constexpr const char* kEndedUtc = "ended_utc";
inline constexpr const char* kEndReason = "end_reason";
inline constexpr const char* kFinalErrorMm = "final_error_mm";
inline constexpr const char* kTelemetryDropped = "telemetry_dropped";
inline constexpr const char* kFramesDropped = "frames_dropped";
inline constexpr const char* kEventsDropped = "events_dropped";
}  // namespace meta

inline constexpr const char* kStateRunning = "running";
inline constexpr const char* kStateComplete = "complete";

// Creates every table and index of the current version in an empty database and sets
// PRAGMA user_version and application_id.
void createSessionSchema(SqliteDatabase& db);

// "INSERT INTO telemetry (t_s, ...) VALUES (?, ...)" and "SELECT t_s, ... FROM telemetry"
// over telemetryColumns(), in the table's order.
std::string telemetryInsertSql();
std::string telemetrySelectSql();

}  // namespace needlesteer
