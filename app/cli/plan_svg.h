#pragma once

#include <string>
#include <vector>

#include "core/geometry/arc.h"
#include "core/planning/planning_problem.h"

namespace needlesteer::cli {

// An SVG picture of one planning run, so that a person can look at a plan: the workspace,
// the obstacles with their safety margin, the Arc-RRT tree (thin grey), the path (thick blue),
// the start configuration (arrow) and the target with its radius. Plane-frame millimetres map
// to SVG user units directly (both have y down); the drawing is 4 px per mm.
std::string renderPlanSvg(const PlanningProblem& problem, const std::vector<Arc>& path,
                          const std::vector<Arc>& tree, const std::string& caption);

}  // namespace needlesteer::cli
