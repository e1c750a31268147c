#pragma once

#include <string>

#include "core/scenario/scenario.h"
#include "core/scenario/scenario_error.h"

// The strict reader of `needlesteer.scenario/1` (docs/scenario-format.md). Strict because a
// typo must not silently change an experiment: unknown or duplicate keys, wrong types,
// non-finite numbers, out-of-range values, self-intersecting or degenerate polygons, an entry
// or target outside the workspace, a target inside an obstacle and dangling event references
// are all ScenarioErrors naming the key path and what was expected. Defaults of the format
// are applied (e.g. simulation.kappa_max_true_per_mm = needle.kappa_max_per_mm).
// No Qt: the console passes the text it read.
namespace needlesteer {

inline constexpr const char* kScenarioFormat = "needlesteer.scenario/1";

// `source_name` (usually the file name) starts every error message.
Scenario parseScenario(const std::string& json_text, const std::string& source_name);

// Reads and parses a file; an unreadable file is a ScenarioError too.
Scenario loadScenarioFile(const std::string& path);

}  // namespace needlesteer
