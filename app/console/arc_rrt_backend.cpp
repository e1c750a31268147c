#include "app/console/arc_rrt_backend.h"

#include <algorithm>

#include "core/planning/reference_selector.h"

namespace needlesteer::console {

namespace {

ArcRrtOptions drawingOptions() {
    ArcRrtOptions options;
    options.record_tree = true;  // the console can show the tree (View > Show RRT tree)
    return options;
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

ArcRrtBackend::ArcRrtBackend(double depth_cap_mm)
    : replanner_(drawingOptions()), depth_cap_mm_(depth_cap_mm) {}

PlanOutcome ArcRrtBackend::plan(const PlanRequest& request, const std::atomic<bool>& cancel) {
    PlanningProblem problem = PlanningProblem::fromScenario(request.scenario);
    problem.max_depth_mm = std::min(problem.max_depth_mm, depth_cap_mm_);
    const TerminationCondition termination =
        TerminationCondition::fromSettings(problem.settings, &cancel);

    ReplanResult result;
    if (request.kind == PlanRequest::Kind::Initial) {
        result = replanner_.plan(problem, termination);
    } else {
        problem.start = request.tip;
        problem.start_depth_mm = request.depth_mm;
        result = replanner_.update(problem, termination);
    }

    PlanOutcome out;
    out.kind = request.kind;
    out.planning_time_ms = result.time_ms;
    out.iterations = static_cast<int>(result.iterations);
    out.tree = treeSegments(result.tree);
    out.adjusted = result.outcome == ReplanOutcome::adjusted;
    out.success = result.outcome != ReplanOutcome::kept_previous && !result.plan.empty();
    out.reaches_target = out.success && result.reaches_target;
    if (!out.success) {
        out.reason = result.message.empty() ? toString(result.reason) : result.message;
        return out;
    }
    try {
        out.schedule = ReferenceSelector(problem.kappa_max_per_mm).schedule(result.plan);
    } catch (const ReferenceError& e) {
        out.success = false;
        out.reaches_target = false;
        out.reason = std::string("the path cannot be followed by duty cycling: ") + e.what();
        return out;
    }
    out.schedule.plan_id = request.id;
    out.path = result.plan.arcs;
    out.start_depth_mm = result.plan.start_depth_mm;
    out.path_length_mm = result.plan.lengthMm();
    out.min_clearance_mm = result.min_clearance_mm;
    return out;
}

}  // namespace needlesteer::console
