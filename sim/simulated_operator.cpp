#include "sim/simulated_operator.h"

#include "core/common/angles.h"

namespace needlesteer::sim {

SimulatedOperator::SimulatedOperator(const OperatorPolicy& policy, std::uint64_t seed)
    : policy_(policy), rng_(seed) {}

std::optional<Configuration> SimulatedOperator::consider(const Configuration& seen,
                                                         const Configuration& expected,
                                                         double depth_mm) {
    if (corrections_ >= policy_.max_corrections) {
        return std::nullopt;
    }
    if (last_depth_mm_ && depth_mm - *last_depth_mm_ < policy_.min_depth_between_mm) {
        return std::nullopt;
    }
    if ((seen.position - expected.position).norm() <= policy_.deviation_threshold_mm) {
        return std::nullopt;
    }
    Configuration click = seen;
    click.position.x() += policy_.click_noise_mm * unit_(rng_);
    click.position.y() += policy_.click_noise_mm * unit_(rng_);
    click.angle_rad += degToRad(policy_.click_angle_noise_deg) * unit_(rng_);
    ++corrections_;
    last_depth_mm_ = depth_mm;
    return click;
}

}  // namespace needlesteer::sim
