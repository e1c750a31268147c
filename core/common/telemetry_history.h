#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

// The robot's recent insertion depth and duty cycle by time, for the vision: a camera
// frame arrives 50-150 ms after it was exposed, so the tracker's prior must be the depth
// the robot had at the frame's capture time, not the one it has when the frame arrives.
// A fixed-capacity ring (allocated once; recording and lookups never allocate), written by
// one thread (the control loop or whoever publishes the telemetry) and read by others (the
// camera thread) without locks: each slot is a seqlock, so a reader never sees a sample
// half written and simply misses one overwritten under it.
namespace needlesteer {

struct TelemetryPoint {
    double t_s = 0.0;         // on the camera frames' clock
    double depth_mm = 0.0;    // insertion depth the robot reports
    double duty_cycle = 0.0;  // DC in force, 0..1 (kappa = kappa_max (1 - DC), (2))
    double direction = 1.0;   // +1 / -1: the bevel side, the sign of the curvature
};

class TelemetryHistory {
  public:
    explicit TelemetryHistory(std::size_t capacity = 4096);

    // One writer. A sample older than the newest recorded is refused (false): time on the
    // history only moves forward.
    bool record(const TelemetryPoint& point);

    // The state at time t: depth interpolated linearly between the samples around t, duty
    // cycle and direction of the sample in force at t (the latest not after it). After the
    // newest sample, the newest; nullopt before the oldest kept one or when empty.
    std::optional<TelemetryPoint> at(double t_s) const;

    std::size_t capacity() const { return capacity_; }
    std::size_t size() const;  // samples kept
    std::optional<TelemetryPoint> newest() const;

  private:
    struct Slot {
        std::atomic<std::uint64_t> sequence{0};  // 2 (k + 1) once sample k is complete
        std::atomic<double> t_s{0.0};
        std::atomic<double> depth_mm{0.0};
        std::atomic<double> duty_cycle{0.0};
        std::atomic<double> direction{1.0};
    };
    // Sample number k, if it is still in its slot and complete.
    std::optional<TelemetryPoint> read(std::uint64_t k) const;

    std::size_t capacity_;
    std::unique_ptr<Slot[]> slots_;
    std::atomic<std::uint64_t> count_{0};  // samples ever recorded
    double newest_t_ = -1e300;             // writer's own
};

}  // namespace needlesteer
