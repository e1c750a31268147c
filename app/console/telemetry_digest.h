#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/control/telemetry.h"

namespace needlesteer::console {

// Control-loop timing over the last kWindow cycles, for the procedure panel.
struct TelemetryLoopStats {
    double rate_hz = 0.0;
    double wake_latency_p50_us = 0.0;
    double wake_latency_p99_us = 0.0;
    double wake_latency_max_us = 0.0;
    double cycle_work_p99_us = 0.0;
    int cycles = 0;  // in the window
};

// What the GUI keeps of the telemetry stream it drains every frame: the latest sample, a
// window of loop timings, and the model tip's trace (a point every 0.25 mm, not every
// cycle). Bounded memory whatever the run's length, except the trace, which grows with the
// insertion depth (a few hundred points per insertion).
class TelemetryDigest {
  public:
    static constexpr int kWindow = 1024;
    static constexpr double kTraceStepMm = 0.25;

    void add(const TelemetrySample& sample);
    void reset();

    const std::optional<TelemetrySample>& latest() const { return latest_; }
    TelemetryLoopStats loopStatistics() const;
    const std::vector<Eigen::Vector2d>& modelTrace() const { return trace_; }
    std::uint64_t sampleCount() const { return count_; }

  private:
    std::optional<TelemetrySample> latest_;
    std::array<double, kWindow> t_{};
    std::array<double, kWindow> latency_{};
    std::array<double, kWindow> work_{};
    int next_ = 0;
    int filled_ = 0;
    std::uint64_t count_ = 0;
    std::vector<Eigen::Vector2d> trace_;
};

}  // namespace needlesteer::console
