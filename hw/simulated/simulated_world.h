#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/telemetry_history.h"
#include "hw/rt/spsc_channel.h"

namespace needlesteer {

// What the simulated world shows the camera, published by the control thread after each
// cycle without locking or allocating: the true tip (as the image shows it) and the points
// of the needle's polyline as it grows. Only the simulated camera, the simulator's scoring
// and tests playing the operator who looks at the image read it; the controller, the
// procedure and the planner never do.
struct TruthSnapshot {
    double tip_x_mm = 0.0, tip_y_mm = 0.0, tip_angle_rad = 0.0;
    double depth_mm = 0.0;
    bool inserted = false;
};

// What the control loop itself knows after each cycle (the robot's measured insertion depth
// and the duty cycle in force): the tracker's prior at the instant a frame is captured,
// free of the GUI's delay. Not truth: a real controller reports the same.
struct ControllerReport {
    double depth_mm = 0.0;
    double dc_reference = 0.0;
    int direction = 1;
    bool inserting = false;
};

// Polyline point `index` (plane mm); a point with an index below the last one means the
// needle was pulled back and the polyline ends there.
struct NeedlePoint {
    std::int32_t index = 0;
    double x_mm = 0.0, y_mm = 0.0;
};

struct SimulatedWorldFeed {
    SimulatedWorldFeed() = default;
    explicit SimulatedWorldFeed(std::optional<double> camera_latency_ms_in)
        : camera_latency_ms(camera_latency_ms_in) {}

    LatestValue<TruthSnapshot> truth;
    LatestValue<ControllerReport> controller;
    // The controller's reports by time, on std::chrono::steady_clock (the camera frames'
    // capture clock): the tracker's prior at a frame's exposure, 50-150 ms before it arrives.
    // Written by the control thread after every cycle; 4096 cycles keep 4 s at 1 kHz.
    TelemetryHistory history{4096};
    // The camera latency this insertion's world drew (`camera.latency_ms` of the scenario's
    // simulation block, drawn per insertion); empty: the camera's own.
    const std::optional<double> camera_latency_ms;
    SpscChannel<NeedlePoint, 8192> needle;  // consumer: the camera thread
    std::atomic<std::uint64_t> cycles{0};   // control cycles run so far

    // Consumer side: applies the queued points to `polyline`. Returns whether it changed.
    bool drainNeedle(std::vector<Eigen::Vector2d>& polyline) {
        bool changed = false;
        needle.drain([&](const NeedlePoint& p) {
            const auto i = static_cast<std::size_t>(p.index);
            polyline.resize(i + 1);
            polyline[i] = {p.x_mm, p.y_mm};
            changed = true;
        });
        return changed;
    }
};

// Where the camera thread finds the feed of the insertion in progress: each simulated rig
// session gets a fresh feed (an SPSC channel cannot be reset under its consumer). The mutex
// is shared by the GUI and the camera thread only, never by the control thread.
class SimulatedWorldHub {
  public:
    std::shared_ptr<SimulatedWorldFeed> current() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return feed_;
    }
    std::shared_ptr<SimulatedWorldFeed> renew(std::optional<double> camera_latency_ms = {}) {
        auto feed = std::make_shared<SimulatedWorldFeed>(camera_latency_ms);
        std::lock_guard<std::mutex> lock(mutex_);
        feed_ = feed;
        return feed;
    }

  private:
    mutable std::mutex mutex_;
    std::shared_ptr<SimulatedWorldFeed> feed_;
};

}  // namespace needlesteer
