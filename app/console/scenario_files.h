#pragma once

#include <QString>

#include "core/scenario/scenario.h"

namespace needlesteer::console {

// Opening and saving scenarios for the console, through core/scenario's strict loader and
// writer. Qt resource paths (":/scenarios/...") work too.
struct ScenarioLoad {
    bool ok = false;
    Scenario scenario;
    QString error;  // one line: file, key path, what was expected
};

ScenarioLoad loadScenario(const QString& path);
// Writes atomically (a temporary file renamed over the target): a failed save never
// leaves half a scenario on disk. Returns an empty string or what went wrong.
QString saveScenario(const Scenario& scenario, const QString& path);

inline constexpr const char* kDefaultScenarioResource = ":/scenarios/paper-single-arc.json";

}  // namespace needlesteer::console
