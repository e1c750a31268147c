#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/arc.h"
#include "core/planning/validity_checker.h"

// Fewer, longer arcs: every arc boundary is a duty-cycle change for the controller (and a
// possible bevel reorientation), so paths are shortened to as few arcs as stay valid. The
// same search re-fits a plan's remaining arcs to a new tip configuration (adaptive
// replanning, section IV-A: "adjust the path P when possible").
namespace needlesteer {

struct ArcChainLimits {
    double kappa_max_per_mm = 0.0;
    double length_budget_mm = 0.0;  // the whole chain's length may not exceed it
    int max_motion_checks = 400;    // bounds the search's time; exhausted = not found
};

// Arcs from `start`, each the arc tangent to the current heading through the next chosen
// waypoint (curvature 2 sin(theta) / d), that visit an ordered subset of `waypoints` ending
// exactly at the last one; each arc respects kappa_max and passes the motion validator.
// Farthest waypoint first, depth-first with backtracking: the first chain found has few arcs.
std::optional<std::vector<Arc>> connectThroughWaypoints(
    const Configuration& start, const std::vector<Eigen::Vector2d>& waypoints,
    const ArcChainLimits& limits, const ArcMotionValidator& validator);

// `arcs` (a valid chain) with as few arcs as connectThroughWaypoints finds through its arc
// end points; `arcs` itself when no shorter chain is found.
std::vector<Arc> simplifyPath(const std::vector<Arc>& arcs, const ArcChainLimits& limits,
                              const ArcMotionValidator& validator);

}  // namespace needlesteer
