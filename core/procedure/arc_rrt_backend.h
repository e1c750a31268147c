#pragma once

#include "core/planning/adaptive_replanner.h"
#include "core/procedure/plan_request.h"

namespace needlesteer {

// How a planning request stops. The console stops on the scenario's time limit, its
// iteration limit or a newer request, whichever comes first. The simulator stops on the
// iteration limit (or a newer request) only, so that the same seed gives the same plans on
// any machine and under any load.
enum class PlanningClock { WallClock, IterationsOnly };

struct ArcRrtBackendOptions {
    PlanningClock clock = PlanningClock::WallClock;
    // The rig's depth limit; the planner uses the smaller of it and the needle's max_depth_mm.
    double depth_cap_mm = 1e9;
    bool record_tree = true;  // the console can show the RRT tree (View > Show RRT tree)
    // Steering reserve: plans are first sought with arcs of at most (1 - reserve) times the
    // kappa_max in force, and only when none reaches the target with the whole of it. The
    // duty cycling maps each arc with the whole kappa_max (eq. 2), so a needle that falls
    // behind a reserved plan -- the tissue's curvature varies along the path -- can still
    // turn harder than the plan asks; a plan at kappa_max leaves it none. docs/planner.md.
    double steering_reserve = 0.0;  // the procedure's: ProcedurePolicy::steering_reserve
};

// The planning of the insertion procedure on core/planning: the first plan by the Arc-based
// RRT (AdaptiveReplanner::plan), every later request by the adaptive replanning
// (AdaptiveReplanner::update: adjust the remaining arcs of the plan in force, else replan
// from the tip), and the duty-cycle schedule by the ReferenceSelector (section IV-C). The
// plan in force comes with each adaptive request, so one backend serves any sequence of
// requests, answered or dropped. Use it from one thread at a time.
class ArcRrtBackend : public PlanningBackend {
  public:
    explicit ArcRrtBackend(ArcRrtBackendOptions options = {});

    PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>& cancel) override;

  private:
    // One planning of `request` on `problem` (its kappa_max the bound on the arcs).
    ReplanResult solve(const PlanRequest& request, PlanningProblem problem,
                       const TerminationCondition& termination);

    ArcRrtBackendOptions options_;
    AdaptiveReplanner replanner_;
};

}  // namespace needlesteer
