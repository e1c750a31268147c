#include "core/planning/path_adjuster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/biarc.h"
#include "core/planning/path_simplifier.h"

namespace needlesteer {
namespace {

// The plan's arcs from insertion depth `depth_mm` on, rebuilt from `from` (which is where the
// plan is at that depth, up to rounding), with the last arc re-aimed at `target`.
std::optional<std::vector<Arc>> restOfPlan(const Plan& plan, double depth_mm,
                                           const Configuration& from,
                                           const Eigen::Vector2d& target) {
    std::vector<std::pair<double, double>> pieces;  // kappa, length
    double arc_start_depth = plan.start_depth_mm;
    for (const Arc& a : plan.arcs) {
        const double arc_end_depth = arc_start_depth + a.length;
        if (arc_end_depth > depth_mm) {
            pieces.emplace_back(a.kappa, arc_end_depth - std::max(depth_mm, arc_start_depth));
        }
        arc_start_depth = arc_end_depth;
    }
    std::vector<Arc> out;
    Configuration q = from;
    for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
        out.push_back(Arc{q, pieces[i].first, pieces[i].second});
        q = out.back().end();
    }
    const auto last = arcThrough(q, target);
    if (!last) {
        return std::nullopt;
    }
    out.push_back(*last);
    return out;
}

}  // namespace

std::vector<Eigen::Vector2d> remainingWaypoints(const Plan& plan, double depth_mm,
                                                double spacing_mm) {
    std::vector<Eigen::Vector2d> out;
    double arc_start_depth = plan.start_depth_mm;
    for (const Arc& a : plan.arcs) {
        const double arc_end_depth = arc_start_depth + a.length;
        if (arc_end_depth > depth_mm) {
            const double first = std::max(0.0, depth_mm - arc_start_depth);
            for (double s = first + spacing_mm; s < a.length - 0.5 * spacing_mm; s += spacing_mm) {
                out.push_back(a.pointAt(s).position);
            }
            out.push_back(a.end().position);
        }
        arc_start_depth = arc_end_depth;
    }
    return out;
}

std::optional<std::vector<Arc>> refitThroughPlan(const Plan& plan, const PlanningProblem& problem,
                                                 const ArcMotionValidator& validator,
                                                 double spacing_mm) {
    std::vector<Eigen::Vector2d> waypoints =
        remainingWaypoints(plan, problem.start_depth_mm, spacing_mm);
    if (waypoints.empty()) {
        waypoints.push_back(problem.target.position);
    } else {
        waypoints.back() = problem.target.position;
    }
    const ArcChainLimits limits{problem.kappa_max_per_mm, problem.depthBudgetMm(), 400};
    return connectThroughWaypoints(problem.start, waypoints, limits, validator);
}

std::optional<std::vector<Arc>> rejoinPlan(const Plan& plan, const PlanningProblem& problem,
                                           const ArcMotionValidator& validator, double spacing_mm) {
    const double kappa_max = problem.kappa_max_per_mm;
    std::optional<std::vector<Arc>> best;
    double best_kappa = std::numeric_limits<double>::infinity();
    for (double join = problem.start_depth_mm + spacing_mm; join < plan.endDepthMm() - 1e-6;
         join += spacing_mm) {
        const auto b = biarc(problem.start, plan.at(join));
        if (!b) {
            continue;
        }
        const double kappa = std::max(std::abs((*b)[0].kappa), std::abs((*b)[1].kappa));
        if (kappa > kappa_max || kappa >= best_kappa) {
            continue;
        }
        auto rest = restOfPlan(plan, join, (*b)[1].end(), problem.target.position);
        if (!rest) {
            continue;
        }
        std::vector<Arc> path{(*b)[0], (*b)[1]};
        path.insert(path.end(), rest->begin(), rest->end());
        if (std::abs(path.back().kappa) > kappa_max || pathLength(path) > problem.depthBudgetMm() ||
            !std::all_of(path.begin(), path.end(),
                         [&](const Arc& a) { return validator.checkMotion(a); })) {
            continue;
        }
        best = std::move(path);
        best_kappa = kappa;
    }
    return best;
}

std::optional<std::vector<Arc>> steerThenRefit(const Plan& plan, const PlanningProblem& problem,
                                               const ArcMotionValidator& validator,
                                               double spacing_mm) {
    const double kappa_max = problem.kappa_max_per_mm;
    std::vector<Eigen::Vector2d> waypoints =
        remainingWaypoints(plan, problem.start_depth_mm, spacing_mm);
    if (waypoints.empty()) {
        waypoints.push_back(problem.target.position);
    } else {
        waypoints.back() = problem.target.position;
    }
    // Curvatures closest to the plan's at the tip first: the smallest change of course.
    double planned = 0.0;
    double arc_end_depth = plan.start_depth_mm;
    for (const Arc& a : plan.arcs) {
        arc_end_depth += a.length;
        if (arc_end_depth > problem.start_depth_mm) {
            planned = a.kappa;
            break;
        }
    }
    std::vector<double> kappas;
    for (int k = -4; k <= 4; ++k) {
        kappas.push_back(kappa_max * k / 4.0);
    }
    std::stable_sort(kappas.begin(), kappas.end(), [&](double a, double b) {
        return std::abs(a - planned) < std::abs(b - planned);
    });
    for (const double length : {5.0, 10.0, 20.0, 30.0, 45.0}) {
        if (length >= problem.depthBudgetMm()) {
            break;
        }
        for (const double kappa : kappas) {
            const Arc first{problem.start, kappa, length};
            if (!validator.checkMotion(first)) {
                continue;
            }
            const ArcChainLimits limits{kappa_max, problem.depthBudgetMm() - length, 8};
            if (auto rest = connectThroughWaypoints(first.end(), waypoints, limits, validator)) {
                rest->insert(rest->begin(), first);
                return rest;
            }
        }
    }
    return std::nullopt;
}

}  // namespace needlesteer
