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
    ArcRrtBackendOptions options_;
    AdaptiveReplanner replanner_;
};

}  // namespace needlesteer
