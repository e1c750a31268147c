#include "core/needle/curvature_ratio_estimator.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {

void CurvatureRatioEstimator::addObservation(double heading_rad) {
    if (n_ == 0) {
        first_heading_rad_ = heading_rad;
        min_c_ = max_c_ = commanded_turn_rad_;
    }
    const double c = commanded_turn_rad_;
    const double t = wrapAngle(heading_rad - first_heading_rad_);
    min_c_ = std::min(min_c_, c);
    max_c_ = std::max(max_c_, c);
    ++n_;
    sum_c_ += c;
    sum_t_ += t;
    sum_cc_ += c * c;
    sum_ct_ += c * t;
}

std::optional<double> CurvatureRatioEstimator::ratio() const {
    if (n_ < settings_.min_samples || max_c_ - min_c_ < settings_.min_commanded_turn_rad) {
        return std::nullopt;
    }
    const double n = static_cast<double>(n_);
    const double denominator = n * sum_cc_ - sum_c_ * sum_c_;
    if (!(denominator > 0.0)) {
        return std::nullopt;
    }
    const double r = (n * sum_ct_ - sum_c_ * sum_t_) / denominator;
    if (!std::isfinite(r) || r < settings_.min_ratio || r > settings_.max_ratio) {
        return std::nullopt;
    }
    // The shrinkage towards the identification (see the header).
    const double fit_sd = std::sqrt(2.0) * settings_.heading_error_rad / (max_c_ - min_c_);
    const double prior_var = settings_.identified_ratio_sd * settings_.identified_ratio_sd;
    const double w = prior_var / (prior_var + fit_sd * fit_sd);
    return 1.0 + w * (r - 1.0);
}

std::optional<double> CurvatureRatioEstimator::observe(double heading_rad) {
    addObservation(heading_rad);
    const std::optional<double> r = ratio();
    if (!r || std::abs(*r - ratio_in_force_) <= settings_.min_change) {
        return std::nullopt;
    }
    ratio_in_force_ = *r;
    return r;
}

}  // namespace needlesteer
