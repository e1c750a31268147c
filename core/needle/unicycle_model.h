#pragma once

#include "core/geometry/configuration.h"

// The steerable needle as a nonholonomic unicycle in the plane (section II): pushed by a
// distance ds it turns by kappa ds, kappa being the effective curvature that duty cycling
// selects through (2). This is the model the planner assumes and the model-predicted tip the
// control loop reports; the simulated tissue uses the full bevel-tip model
// (bevel_tip_needle.h) instead.
namespace needlesteer {

// (2): kappa = kappa_max (1 - DC), signed by the bevel side (+1 turns from +x towards +y).
double effectiveCurvature(double kappa_max_per_mm, double duty_cycle, int direction);

// The tip configuration as a function of the insertion depth, advanced along exact arcs.
class PlanarUnicycle {
  public:
    PlanarUnicycle() = default;
    PlanarUnicycle(const Configuration& tip, double depth_mm) { reset(tip, depth_mm); }

    void reset(const Configuration& tip, double depth_mm);

    // Advances along an arc of curvature `kappa_per_mm` from the current depth to `depth_mm`.
    // A depth at or behind the current one leaves the tip unchanged (the model only moves
    // forward; a needle pulled back retraces its own channel).
    void advanceTo(double depth_mm, double kappa_per_mm);

    const Configuration& tip() const { return tip_; }
    double depthMm() const { return depth_mm_; }

  private:
    Configuration tip_;
    double depth_mm_ = 0.0;
};

}  // namespace needlesteer
