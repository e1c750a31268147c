#include "core/planning/replan_trigger.h"

#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {

bool ReplanTrigger::shouldReplan(const Configuration& observed, double depth_mm,
                                 const Plan& plan) const {
    if (last_depth_mm_) {
        const double wait =
            last_failed_ ? settings_.retry_depth_mm : settings_.min_depth_between_mm;
        if (depth_mm - *last_depth_mm_ < wait) {
            return false;
        }
    }
    if (plan.arcs.empty()) {
        return true;
    }
    const Configuration planned = plan.at(depth_mm);
    const double offset_mm = (observed.position - planned.position).norm();
    const double heading_deg =
        std::abs(radToDeg(wrapAngle(observed.angle_rad - planned.angle_rad)));
    return offset_mm > settings_.position_tolerance_mm ||
           heading_deg > settings_.heading_tolerance_deg;
}

void ReplanTrigger::replanned(double depth_mm, bool reaches_target) {
    last_depth_mm_ = depth_mm;
    last_failed_ = !reaches_target;
}

void ReplanTrigger::reset() {
    last_depth_mm_.reset();
    last_failed_ = false;
}

}  // namespace needlesteer
