#include "core/procedure/arc_rrt_backend.h"

#include <algorithm>
#include <limits>

#include "core/planning/reference_selector.h"

namespace needlesteer {

namespace {

ArcRrtOptions rrtOptions(const ArcRrtBackendOptions& options) {
    ArcRrtOptions rrt;
    rrt.record_tree = options.record_tree;
    return rrt;
}

// Tree edges are arcs; a few chords each are enough to draw them faintly.
std::vector<TreeSegment> treeSegments(const std::vector<Arc>& tree) {
    std::vector<TreeSegment> segments;
    segments.reserve(tree.size() * 3);
    for (const Arc& arc : tree) {
        Eigen::Vector2d from = arc.start.position;
        for (int i = 1; i <= 3; ++i) {
            const Eigen::Vector2d to = arc.pointAt(arc.length * i / 3.0).position;
            segments.push_back({from, to});
            from = to;
        }
    }
    return segments;
}

}  // namespace

ArcRrtBackend::ArcRrtBackend(ArcRrtBackendOptions options)
    : options_(options), replanner_(rrtOptions(options)) {}

ReplanResult ArcRrtBackend::solve(const PlanRequest& request, PlanningProblem problem,
                                  const TerminationCondition& termination) {
    if (request.kind == PlanRequest::Kind::Initial) {
        return replanner_.plan(problem, termination);
    }
    if (request.plan_in_force.empty()) {
        replanner_.reset();
    } else {
        replanner_.adopt(request.plan_in_force, request.in_force_reaches_target);
    }
    problem.start = request.tip;
    problem.start_depth_mm = request.depth_mm;
    return replanner_.update(problem, termination);
}

PlanOutcome ArcRrtBackend::plan(const PlanRequest& request, const std::atomic<bool>& cancel) {
    PlanningProblem problem = PlanningProblem::fromScenario(request.scenario);
    problem.max_depth_mm = std::min(problem.max_depth_mm, options_.depth_cap_mm);
    const TerminationCondition termination =
        options_.clock == PlanningClock::WallClock
            ? TerminationCondition::fromSettings(problem.settings, &cancel)
            : TerminationCondition(std::numeric_limits<double>::infinity(),
                                   std::max<long>(1, problem.settings.max_iterations), &cancel);

    // Reserved first; with the whole kappa_max when the reserved search reaches no target (a
    // closest approach is then also the needle's best with all of its curvature), unless
    // that finds nothing at all.
    const double kappa_in_force = problem.kappa_max_per_mm;
    const double reserve = std::clamp(options_.steering_reserve, 0.0, 0.9);
    ReplanResult result;
    if (reserve > 0.0) {
        PlanningProblem reserved = problem;
        reserved.kappa_max_per_mm = kappa_in_force * (1.0 - reserve);
        result = solve(request, reserved, termination);
    }
    if (reserve <= 0.0 || !result.reaches_target) {
        // Both searches together keep the request's time limit (the planner watchdog's
        // deadline): the second has what the first left of it.
        const double left_s = termination.timeLimitS() - 1e-3 * result.time_ms;
        const TerminationCondition rest(std::max(left_s, 0.05 * termination.timeLimitS()),
                                        termination.maxIterations(), &cancel);
        ReplanResult whole = solve(request, problem, rest);
        const bool had_plan =
            result.outcome != ReplanOutcome::kept_previous && !result.plan.empty();
        const bool whole_has_plan =
            whole.outcome != ReplanOutcome::kept_previous && !whole.plan.empty();
        if (reserve <= 0.0 || whole_has_plan || !had_plan) {
            whole.time_ms += result.time_ms;
            whole.iterations += result.iterations;
            result = std::move(whole);
        }
    }

    PlanOutcome out;
    out.request_id = request.id;
    out.kind = request.kind;
    out.request_depth_mm = request.depth_mm;
    out.planning_time_ms = result.time_ms;
    out.iterations = static_cast<int>(result.iterations);
    out.tree = treeSegments(result.tree);
    out.adjusted = result.outcome == ReplanOutcome::adjusted;
    out.success = result.outcome != ReplanOutcome::kept_previous && !result.plan.empty();
    out.reaches_target = out.success && result.reaches_target;
    if (!out.success) {
        out.reason = result.message.empty() ? toString(result.reason) : result.message;
        out.failure = toString(result.reason);
        return out;
    }
    try {
        out.schedule = ReferenceSelector(kappa_in_force).schedule(result.plan);
    } catch (const ReferenceError& e) {
        out.success = false;
        out.reaches_target = false;
        out.reason = std::string("the path cannot be followed by duty cycling: ") + e.what();
        out.failure = "invalid_schedule";
        return out;
    }
    out.schedule.plan_id = request.id;
    out.path = result.plan.arcs;
    out.start_depth_mm = result.plan.start_depth_mm;
    out.path_length_mm = result.plan.lengthMm();
    out.min_clearance_mm = result.min_clearance_mm;
    return out;
}

}  // namespace needlesteer
