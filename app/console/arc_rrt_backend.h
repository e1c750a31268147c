#pragma once

#include "app/console/plan_types.h"
#include "core/planning/adaptive_replanner.h"

namespace needlesteer::console {

// The console's planning backend on core/planning: the first plan by the Arc-based RRT
// (AdaptiveReplanner::plan), every later request by the adaptive replanning
// (AdaptiveReplanner::update: adjust the remaining arcs, else replan from the tip), and the
// duty-cycle schedule by the ReferenceSelector (section IV-C). Lives in the planner thread:
// the replanner holds the plan in force, so it is used from that one thread only.
class ArcRrtBackend : public PlanningBackend {
  public:
    // `depth_cap_mm`: the rig's depth limit; the planner uses the smaller of it and the
    // needle's max_depth_mm.
    explicit ArcRrtBackend(double depth_cap_mm);

    PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>& cancel) override;

  private:
    AdaptiveReplanner replanner_;
    double depth_cap_mm_;
};

}  // namespace needlesteer::console
