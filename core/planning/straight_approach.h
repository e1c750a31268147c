#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/arc.h"
#include "core/planning/planning_problem.h"
#include "core/planning/validity_checker.h"

// Turn early, approach straight. The seed plans its final arc as the single arc of constant
// curvature into the target, which spends the needle's steering evenly along the way and none
// of it in advance: when the tissue curves less than identified (kappa_max is the least
// certain number of the procedure, section V-B) or the entry is a little off, the needle falls
// behind steadily and, by the time a correction is made, the target needs more curvature than
// the needle has. The same target is reached by an arc at kappa_turn followed by a straight
// segment (duty cycle 1, (2)) aimed at it: the turn is over early, while a correction still has
// the rest of the insertion to act, and the last stretch neither depends on kappa_max nor uses
// any of it -- every late correction has +-kappa_max in reserve.
namespace needlesteer {

// The arc of curvature +-kappa_turn (turning to the target's side) from `start`, then the
// straight segment to `target`: {turn, straight}. nullopt when the target is not outside the
// turning circle on its side, or not in front (a turn of more than 90 degrees).
std::optional<std::vector<Arc>> turnThenStraight(const Configuration& start,
                                                 const Eigen::Vector2d& target, double kappa_turn);

// `arcs` (a valid path ending on the target) with its last arc replaced by turnThenStraight at
// kappa_turn, when that arc curves less than kappa_turn, the result keeps within
// `length_budget_mm` and passes `validator`; `arcs` unchanged otherwise.
std::vector<Arc> withStraightApproach(const std::vector<Arc>& arcs, double kappa_turn,
                                      double length_budget_mm, const ArcMotionValidator& validator);

// A path for `problem` (from its start, ending on its target) with the last arc as the
// problem's planner settings want it: withStraightApproach at kappa_max within the depth left,
// or unchanged for PlanApproach::arc. The Arc-RRT and the replanner's adjustments both end so.
std::vector<Arc> shapeApproach(const std::vector<Arc>& arcs, const PlanningProblem& problem,
                               const ArcMotionValidator& validator);

}  // namespace needlesteer
