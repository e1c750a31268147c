#pragma once

#include <stdexcept>

#include "core/control/duty_cycle_schedule.h"
#include "core/planning/plan.h"

// The reference selector of section IV-C: from the planned path, the duty-cycle sequence
// parametrised by insertion depth (accumulated arc lengths from the plan's start depth, and
// (2): DC = 1 - |kappa| / kappa_max), plus the bevel direction, sign(kappa); then, during the
// insertion, the reference in force at the current depth.
namespace needlesteer {

// A plan that cannot become a schedule (more arcs than DutyCycleSchedule::kCapacity, or a
// curvature beyond kappa_max): reported, never truncated or clamped silently.
class ReferenceError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class ReferenceSelector {
  public:
    // kappa_max: the needle's natural curvature, the kappa of DC = 0.
    explicit ReferenceSelector(double kappa_max_per_mm);

    // One segment per arc, [from, to) in insertion depth, starting at plan.start_depth_mm.
    // Direction: +1 for kappa > 0 (turning towards +y), -1 for kappa < 0. A straight arc
    // (kappa == 0, DC = 1: spinning all the time, so the bevel side does not matter) keeps
    // the direction of the segment before it -- or of the first curved one after it, or +1 --
    // so that the duty-cycle controller makes no needless bevel reorientation.
    // |kappa| up to kappa_max (1 + 1e-9) is accepted as rounding and gives DC = 0.
    DutyCycleSchedule schedule(const Plan& plan) const;

    // The reference at `depth_mm` (DutyCycleSchedule::at): null for an empty schedule.
    static const DutyCycleSegment* referenceAt(const DutyCycleSchedule& schedule, double depth_mm) {
        return schedule.at(depth_mm);
    }

    // (2) solved for DC, for one curvature.
    double dutyCycle(double kappa_per_mm) const;

  private:
    double kappa_max_;
};

}  // namespace needlesteer
