#include "core/planning/reference_selector.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace needlesteer {
namespace {

constexpr double kCurvatureRounding = 1e-9;  // relative

}  // namespace

ReferenceSelector::ReferenceSelector(double kappa_max_per_mm) : kappa_max_(kappa_max_per_mm) {
    if (!(kappa_max_per_mm > 0.0) || !std::isfinite(kappa_max_per_mm)) {
        throw ReferenceError("kappa_max must be a finite number > 0");
    }
}

double ReferenceSelector::dutyCycle(double kappa_per_mm) const {
    if (!std::isfinite(kappa_per_mm) ||
        std::abs(kappa_per_mm) > kappa_max_ * (1.0 + kCurvatureRounding)) {
        std::ostringstream m;
        m << "curvature " << kappa_per_mm << " 1/mm is beyond kappa_max " << kappa_max_
          << " 1/mm: no duty cycle gives it";
        throw ReferenceError(m.str());
    }
    // (2): kappa = kappa_max (1 - DC)  =>  DC = 1 - |kappa| / kappa_max.
    return std::clamp(1.0 - std::abs(kappa_per_mm) / kappa_max_, 0.0, 1.0);
}

DutyCycleSchedule ReferenceSelector::schedule(const Plan& plan) const {
    if (plan.arcs.size() > static_cast<std::size_t>(DutyCycleSchedule::kCapacity)) {
        throw ReferenceError(
            "the plan has " + std::to_string(plan.arcs.size()) + " arcs, more than the " +
            std::to_string(DutyCycleSchedule::kCapacity) + " segments a duty-cycle schedule holds");
    }
    DutyCycleSchedule out;
    out.plan_id = plan.id;
    int first_direction = 1;
    for (const Arc& a : plan.arcs) {
        if (a.kappa != 0.0) {
            first_direction = a.kappa > 0.0 ? 1 : -1;
            break;
        }
    }
    double depth = plan.start_depth_mm;
    int direction = first_direction;
    for (const Arc& a : plan.arcs) {
        DutyCycleSegment& s = out.segments[static_cast<std::size_t>(out.count++)];
        s.from_depth_mm = depth;
        depth += a.length;
        s.to_depth_mm = depth;
        s.duty_cycle = dutyCycle(a.kappa);
        if (a.kappa != 0.0) {
            direction = a.kappa > 0.0 ? 1 : -1;
        }
        s.direction = direction;
    }
    return out;
}

}  // namespace needlesteer
