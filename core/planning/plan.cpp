#include "core/planning/plan.h"

#include <algorithm>

namespace needlesteer {

Configuration Plan::at(double depth_mm) const {
    double s = std::max(0.0, depth_mm - start_depth_mm);
    for (const Arc& arc : arcs) {
        if (s <= arc.length) {
            return arc.pointAt(s);
        }
        s -= arc.length;
    }
    return end();
}

const char* toString(PlanFailure reason) {
    switch (reason) {
        case PlanFailure::none:
            return "none";
        case PlanFailure::invalid_problem:
            return "invalid_problem";
        case PlanFailure::entry_outside_workspace:
            return "entry_outside_workspace";
        case PlanFailure::entry_in_obstacle:
            return "entry_in_obstacle";
        case PlanFailure::target_outside_workspace:
            return "target_outside_workspace";
        case PlanFailure::target_in_obstacle:
            return "target_in_obstacle";
        case PlanFailure::target_beyond_max_depth:
            return "target_beyond_max_depth";
        case PlanFailure::timeout:
            return "timeout";
        case PlanFailure::iteration_limit:
            return "iteration_limit";
        case PlanFailure::cancelled:
            return "cancelled";
    }
    return "unknown";
}

}  // namespace needlesteer
