#include "hw/simulated/simulated_tissue.h"

namespace needlesteer {

SimulatedTissue::SimulatedTissue(const Scenario& scenario, const SerialManipulator& arm,
                                 const JointVector& home, const SimulatedRigOptions& options,
                                 std::shared_ptr<SimulatedWorldFeed> feed)
    : arm_(arm),
      plane_(scenario.entry, options.entry_base_m, options.image_x_base),
      tissue_(scenario, plane_, simulatedTissueOptions(scenario, options)) {
    tissue_.reset(arm_.fkm(home).toTransform());
    if (feed) {
        tap_.emplace(tissue_, std::move(feed));
    }
}

void SimulatedTissue::afterCycle(const TelemetrySample& sample) noexcept {
    JointVector measured;
    for (int i = 0; i < kArmJoints; ++i) {
        measured(i) = sample.joint_measured[static_cast<std::size_t>(i)];
    }
    if (measured.allFinite()) {
        const double elapsed = started_ ? sample.t_s - last_t_ : 0.0;
        last_t_ = sample.t_s;
        started_ = true;
        tissue_.update(arm_.fkm(measured).toTransform(), elapsed);
    }
    if (tap_) {
        tap_->publish(sample);
    }
}

}  // namespace needlesteer
