#pragma once

#include <limits>
#include <vector>

#include "core/geometry/arc.h"
#include "core/geometry/configuration.h"
#include "core/planning/plan.h"
#include "core/planning/validity_checker.h"

// What the needle does with a plan that no longer starts where the tip is. The duty-cycle
// schedule is indexed by insertion depth (section IV-C), so a tip off its plan keeps the
// plan's curvatures from its own pose: the same arcs, re-anchored at the tip. When the
// replanning finds no path from the tip and the last plan stays in force, that is the path the
// needle will cut, and it must be checked before the insertion goes on.
namespace needlesteer {

// The arcs of `plan` beyond insertion depth `depth_mm`, with their curvatures and remaining
// lengths, chained from `tip`. Empty when the plan ends before `depth_mm`.
std::vector<Arc> remainingArcsFrom(const Plan& plan, const Configuration& tip, double depth_mm);

// True when following the rest of `plan` from `tip`, over the next `lookahead_mm` of
// insertion (all of it by default), stays valid for `validator` (inside the workspace, clear
// of the obstacles by the validator's margin).
bool followingIsSafe(const Plan& plan, const Configuration& tip, double depth_mm,
                     const ArcMotionValidator& validator,
                     double lookahead_mm = std::numeric_limits<double>::infinity());

}  // namespace needlesteer
