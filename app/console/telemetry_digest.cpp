#include "app/console/telemetry_digest.h"

#include <algorithm>

namespace needlesteer::console {

namespace {

double percentile(std::vector<double> values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

}  // namespace

void TelemetryDigest::add(const TelemetrySample& sample) {
    latest_ = sample;
    t_[static_cast<std::size_t>(next_)] = sample.t_s;
    latency_[static_cast<std::size_t>(next_)] = sample.wake_latency_us;
    work_[static_cast<std::size_t>(next_)] = sample.cycle_work_us;
    next_ = (next_ + 1) % kWindow;
    filled_ = std::min(filled_ + 1, kWindow);
    ++count_;
    const Eigen::Vector2d tip(sample.model_tip_x_mm, sample.model_tip_y_mm);
    if (trace_.empty() || (tip - trace_.back()).norm() >= kTraceStepMm) {
        trace_.push_back(tip);
    }
}

void TelemetryDigest::reset() {
    *this = TelemetryDigest{};
}

TelemetryLoopStats TelemetryDigest::loopStatistics() const {
    TelemetryLoopStats stats;
    stats.cycles = filled_;
    if (filled_ < 2) {
        return stats;
    }
    const int oldest = filled_ < kWindow ? 0 : next_;
    const int newest = (next_ + kWindow - 1) % kWindow;
    const double span = t_[static_cast<std::size_t>(newest)] - t_[static_cast<std::size_t>(oldest)];
    if (span > 0.0) {
        stats.rate_hz = (filled_ - 1) / span;
    }
    std::vector<double> latency(latency_.begin(), latency_.begin() + filled_);
    std::vector<double> work(work_.begin(), work_.begin() + filled_);
    stats.wake_latency_max_us = *std::max_element(latency.begin(), latency.end());
    stats.wake_latency_p50_us = percentile(latency, 0.50);
    stats.wake_latency_p99_us = percentile(latency, 0.99);
    stats.cycle_work_p99_us = percentile(std::move(work), 0.99);
    return stats;
}

}  // namespace needlesteer::console
