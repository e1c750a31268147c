#pragma once

#include <optional>

#include "core/geometry/configuration.h"
#include "core/planning/plan.h"

// When a tip observation should trigger the adaptive replanning (section IV-A). The seed
// replanned on each of a handful of operator clicks; automatic tracking delivers a tip at
// every camera frame (30 Hz, a fraction of a millimetre apart), and replanning on each one
// would spend the planner on noise. The trigger fires when the observed tip has left the plan
// in force by more than a position or heading tolerance, no more often than once per
// `min_depth_between_mm` of insertion; after a replan that found nothing (the target is out
// of reach from the tip) it waits `retry_depth_mm` before trying again, since a few frames
// later the answer is the same.
namespace needlesteer {

struct ReplanTriggerSettings {
    double position_tolerance_mm = 0.2;
    double heading_tolerance_deg = 0.5;
    double min_depth_between_mm = 1.0;
    double retry_depth_mm = 5.0;
};

class ReplanTrigger {
  public:
    explicit ReplanTrigger(ReplanTriggerSettings settings = {}) : settings_(settings) {}

    // True when `observed` at insertion depth `depth_mm` warrants a replan against `plan`.
    bool shouldReplan(const Configuration& observed, double depth_mm, const Plan& plan) const;

    // The outcome of the replan the trigger fired: found a plan reaching the target or not.
    void replanned(double depth_mm, bool reaches_target);

    void reset();

  private:
    ReplanTriggerSettings settings_;
    std::optional<double> last_depth_mm_;
    bool last_failed_ = false;
};

}  // namespace needlesteer
