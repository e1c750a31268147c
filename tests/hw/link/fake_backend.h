#pragma once

#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "core/control/steering_rig.h"

// A SteeringRig double for the link's tests: it records what it was told, and (when
// `simulate` is on) inserts at a constant 5 mm/s on the wall clock while running, one
// telemetry sample per millisecond, so a socket test sees telemetry and a finished
// insertion. It knows nothing of needles: the control engineer's rig does that.
namespace needlesteer::link::testing {

class FakeBackend : public SteeringRig {
  public:
    ControllerLimits limits_value;
    int loads = 0, starts = 0, holds = 0, resumes = 0, resets = 0;
    bool moving = false;
    bool refuse_start = false;
    RigStatus status_value;
    std::vector<TelemetrySample> pending;  // handed out by drainTelemetry
    DutyCycleSchedule loaded;
    std::vector<TipCorrection> corrections;
    bool simulate = false;
    double speed_mm_s = 5.0;
    double depth_mm = 0.0;

    std::string description() const override { return "fake backend"; }
    double telemetryRateHz() const override { return 1000.0; }
    ControllerLimits limits() const override { return limits_value; }
    bool loadSchedule(const DutyCycleSchedule& schedule, std::string&) override {
        std::lock_guard<std::mutex> lock(mutex_);
        ++loads;
        loaded = schedule;
        return true;
    }
    bool startInsertion(std::string& reason) override {
        std::lock_guard<std::mutex> lock(mutex_);
        if (refuse_start) {
            reason = "the rig is not homed";
            return false;
        }
        ++starts;
        moving = true;
        last_ = Clock::now();
        return true;
    }
    void holdMotion() override {
        std::lock_guard<std::mutex> lock(mutex_);
        advance();
        ++holds;
        moving = false;
    }
    bool resumeInsertion(std::string&) override {
        std::lock_guard<std::mutex> lock(mutex_);
        ++resumes;
        moving = true;
        last_ = Clock::now();
        return true;
    }
    bool correctTip(const TipCorrection& correction, std::string&) override {
        std::lock_guard<std::mutex> lock(mutex_);
        corrections.push_back(correction);
        return true;
    }
    bool reset(std::string&) override {
        std::lock_guard<std::mutex> lock(mutex_);
        ++resets;
        moving = false;
        depth_mm = 0.0;
        return true;
    }
    RigStatus status() const override {
        std::lock_guard<std::mutex> lock(mutex_);
        RigStatus s = status_value;
        if (simulate && loaded.count > 0 && depth_mm >= loaded.endDepthMm()) {
            s.insertion_done = true;
        }
        return s;
    }
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override {
        std::lock_guard<std::mutex> lock(mutex_);
        advance();
        const std::size_t n = pending.size();
        out.insert(out.end(), pending.begin(), pending.end());
        pending.clear();
        return n;
    }
    std::optional<Eigen::Matrix4d> endEffectorPose() const override {
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        pose(2, 3) = 0.4 - depth_mm / 1000.0;  // metres
        return pose;
    }
    bool isMoving() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return moving;
    }

  private:
    using Clock = std::chrono::steady_clock;
    // While simulating and moving, one sample per elapsed millisecond of wall clock.
    void advance() {
        if (!simulate) {
            return;
        }
        const auto now = Clock::now();
        while (moving && now - last_ >= std::chrono::milliseconds(1)) {
            last_ += std::chrono::milliseconds(1);
            t_s_ += 0.001;
            depth_mm = std::min(depth_mm + speed_mm_s * 0.001, loaded.endDepthMm());
            TelemetrySample s;
            s.t_s = t_s_;
            s.fsm_state = DutyCycleState::Ins;
            s.nu_mm_s = speed_mm_s;
            s.insertion_depth_mm = depth_mm;
            s.model_tip_x_mm = depth_mm;
            s.dc_reference = loaded.count > 0 ? loaded.at(depth_mm)->duty_cycle : 0.0;
            pending.push_back(s);
        }
        if (!moving) {
            last_ = now;
        }
    }
    mutable std::mutex mutex_;
    Clock::time_point last_ = Clock::now();
    double t_s_ = 0.0;
};

}  // namespace needlesteer::link::testing
