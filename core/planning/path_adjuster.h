#pragma once

#include <optional>
#include <vector>

#include "core/geometry/arc.h"
#include "core/planning/plan.h"
#include "core/planning/planning_problem.h"
#include "core/planning/validity_checker.h"

// The "adjust the path P when possible" half of the adaptive replanning (section IV-A): two
// ways of re-fitting the plan in force to a new tip configuration (and a possibly moved
// target or changed workspace) without a new search. Each result starts at problem.start,
// ends on problem.target's centre, respects kappa_max and the depth left, and passes the
// motion validator; nullopt when no such adjustment exists.
namespace needlesteer {

// Arcs from the tip through points of the remaining plan -- its arc junctions and points
// every `spacing_mm` -- any of which may be skipped (the farthest reachable first, so the
// fewest arcs), the last arc aimed at the target. Handles a moved target best.
std::optional<std::vector<Arc>> refitThroughPlan(const Plan& plan, const PlanningProblem& problem,
                                                 const ArcMotionValidator& validator,
                                                 double spacing_mm = 10.0);

// A biarc from the tip back onto the plan at a point ahead (every `spacing_mm` of depth),
// then the rest of the plan, its last arc re-aimed at the target. Among the valid re-joins
// the one with the smallest curvature is chosen. Handles a displaced tip best, since it
// restores the planned heading where a single arc cannot.
std::optional<std::vector<Arc>> rejoinPlan(const Plan& plan, const PlanningProblem& problem,
                                           const ArcMotionValidator& validator,
                                           double spacing_mm = 5.0);

// A first arc from the tip of a chosen curvature (nine values from -kappa_max to +kappa_max,
// the plan's own first) and length (5 to 45 mm), then a re-fit through the remaining plan
// as in refitThroughPlan: for tips that must first steer away -- around an obstacle the
// displaced tip now heads for -- before any single arc can reach the target.
std::optional<std::vector<Arc>> steerThenRefit(const Plan& plan, const PlanningProblem& problem,
                                               const ArcMotionValidator& validator,
                                               double spacing_mm = 10.0);

// Points of `plan` ahead of insertion depth `depth_mm`: every arc junction and points every
// `spacing_mm` in between; the last one is the plan's end.
std::vector<Eigen::Vector2d> remainingWaypoints(const Plan& plan, double depth_mm,
                                                double spacing_mm);

}  // namespace needlesteer
