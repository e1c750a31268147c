#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "core/geometry/configuration.h"

namespace needlesteer::sim {

// How the paper's operator gave feedback (section VI-B, second experiment), as a policy: a
// correction when the needle seen in the image deviates from the planned path by more than
// a threshold, no more often than every few millimetres of insertion, a few times at most.
struct OperatorPolicy {
    double deviation_threshold_mm = 1.5;
    double min_depth_between_mm = 10.0;
    int max_corrections = 5;
    double click_noise_mm = 0.5;         // standard deviation of the clicked position, per axis
    double click_angle_noise_deg = 3.0;  // standard deviation of the dragged orientation
};

// A simulated operator. It looks at the camera image, where a person sees the needle as it
// really is: so it is given the true tip (what the image shows), never the controller's
// state, and it answers with a click carrying the scenario's click noise — the only thing
// the planner ever learns from it.
class SimulatedOperator {
  public:
    SimulatedOperator(const OperatorPolicy& policy, std::uint64_t seed);

    // `seen`: the tip as the image shows it; `expected`: the plan's tip at the current
    // insertion depth (the overlay the operator compares against). Returns the clicked tip
    // configuration when the operator decides to correct.
    std::optional<Configuration> consider(const Configuration& seen, const Configuration& expected,
                                          double depth_mm);

    int corrections() const { return corrections_; }

  private:
    OperatorPolicy policy_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> unit_{0.0, 1.0};
    int corrections_ = 0;
    std::optional<double> last_depth_mm_;
};

}  // namespace needlesteer::sim
