#pragma once

#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "sim/closed_loop_simulation.h"

// The figure of docs/results.md for one scenario and one feedback mode, painted with Qt on an
// offscreen image: on the left the plane (workspace, obstacles, the obstacles the scenario's
// events add, the target and where it moves) with every run's true tip path and the first
// run's plans, earlier ones fainter; on the right each run's distance from the true tip to
// the target against insertion depth. The results need their traces (keep_traces).
namespace needlesteer::sim {

// Writes `png_path`; false with `error` set when it cannot.
bool plotRuns(const Scenario& scenario, FeedbackMode mode,
              const std::vector<SimulationResult>& runs, const std::string& png_path,
              std::string* error);

}  // namespace needlesteer::sim
