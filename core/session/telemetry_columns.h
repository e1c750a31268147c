#pragma once

#include <array>
#include <cstddef>

#include "core/control/telemetry.h"

// The one list of the telemetry fields as the session stores and exports them: the
// database columns, the CSV header and the MCAP JSON schema are all generated from it, so
// every field of TelemetrySample is recorded under one name with its unit.
namespace needlesteer {

enum class ColumnType { Real, Integer };

struct TelemetryColumn {
    const char* name;         // column name in the database and the CSV header
    const char* unit;         // "s", "rad", "m", "m/s", "mm", "mm/s", "rad/s", "us", "" (none)
    const char* description;  // for docs/session-format.md and the MCAP JSON schema
    ColumnType type;
    double (*get)(const TelemetrySample&);
    void (*set)(TelemetrySample&, double);
};

inline constexpr std::size_t kTelemetryColumnCount = 37;

const std::array<TelemetryColumn, kTelemetryColumnCount>& telemetryColumns();

}  // namespace needlesteer
