#include "core/planning/straight_approach.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/angles.h"
#include "core/geometry/clearance.h"

namespace needlesteer {
namespace {
// How far the straight segment may end from the target (numerical slack of the geometry).
constexpr double kEndToleranceMm = 1e-6;
// A straight segment shorter than this is no approach: the plan stays one arc.
constexpr double kMinStraightMm = 1.0;

double obstacleClearance(const std::vector<Arc>& arcs, const std::vector<Obstacle>& obstacles) {
    double best = std::numeric_limits<double>::infinity();
    for (const Arc& a : arcs) {
        for (const Obstacle& o : obstacles) {
            best = std::min(best, clearance(a, o));
        }
    }
    return best;
}
}  // namespace

std::optional<std::vector<Arc>> turnThenStraight(const Configuration& start,
                                                 const Eigen::Vector2d& target, double kappa_turn) {
    if (!(kappa_turn > 0.0)) {
        return std::nullopt;
    }
    // The target in the start's frame (x ahead, y to the left), mirrored so that it lies to
    // the left: the turn is then counter-clockwise about the centre (0, R).
    const double c = std::cos(start.angle_rad);
    const double s = std::sin(start.angle_rad);
    const Eigen::Vector2d d = target - start.position;
    const double ahead = c * d.x() + s * d.y();
    const double left = -s * d.x() + c * d.y();
    const double side = left >= 0.0 ? 1.0 : -1.0;
    const double y = side * left;
    const double radius = 1.0 / kappa_turn;
    const double to_centre_x = ahead;
    const double to_centre_y = y - radius;
    const double distance = std::hypot(to_centre_x, to_centre_y);
    if (distance <= radius) {
        return std::nullopt;  // inside the turning circle: a single arc curves more
    }
    // On the circle at polar angle beta (seen from the centre) the heading is beta + pi/2;
    // the line to the target is tangent there when beta = gamma - acos(R / distance).
    const double gamma = std::atan2(to_centre_y, to_centre_x);
    const double beta = gamma - std::acos(radius / distance);
    double turn = wrapAngle(beta + kPi / 2.0);  // the start is at beta = -pi/2
    if (turn < 0.0) {
        turn += 2.0 * kPi;
    }
    if (turn > kPi / 2.0) {
        return std::nullopt;
    }
    Arc first{start, side * kappa_turn, turn * radius};
    const Configuration tangent = first.end();
    const double straight = std::sqrt(distance * distance - radius * radius);
    Arc second{tangent, 0.0, straight};
    if ((second.end().position - target).norm() > kEndToleranceMm) {
        return std::nullopt;
    }
    return std::vector<Arc>{first, second};
}

std::vector<Arc> withStraightApproach(const std::vector<Arc>& arcs, double kappa_turn,
                                      double length_budget_mm,
                                      const ArcMotionValidator& validator) {
    if (arcs.empty() || std::abs(arcs.back().kappa) >= kappa_turn) {
        return arcs;
    }
    const Arc& last = arcs.back();
    const auto approach = turnThenStraight(last.start, last.end().position, kappa_turn);
    if (!approach || (*approach)[1].length < kMinStraightMm) {
        return arcs;
    }
    std::vector<Arc> out(arcs.begin(), arcs.end() - 1);
    out.insert(out.end(), approach->begin(), approach->end());
    if (pathLength(out) > length_budget_mm) {
        return arcs;
    }
    for (const Arc& a : *approach) {
        if (!validator.checkMotion(a)) {
            return arcs;
        }
    }
    // Never closer to an obstacle than the arc it replaces: the plan's clearance is what
    // absorbs the needle's deviations between two tip updates.
    const auto& obstacles = validator.stateValidityChecker().obstacles();
    if (obstacleClearance(*approach, obstacles) < obstacleClearance({last}, obstacles)) {
        return arcs;
    }
    return out;
}

std::vector<Arc> shapeApproach(const std::vector<Arc>& arcs, const PlanningProblem& problem,
                               const ArcMotionValidator& validator) {
    if (problem.settings.approach == PlanApproach::arc) {
        return arcs;
    }
    return withStraightApproach(arcs, problem.kappa_max_per_mm, problem.depthBudgetMm(), validator);
}

}  // namespace needlesteer
