#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/control/telemetry.h"
#include "core/geometry/configuration.h"
#include "core/planning/duty_cycle_schedule.h"

namespace needlesteer::console {

// One insertion on a rig, as the console drives it: the simulated rig in-process, or a
// remote controller. Called from the GUI thread only; implementations talk to their control
// thread through lock-free channels, so no call here waits on the control loop.
class RigSession {
  public:
    virtual ~RigSession() = default;

    virtual std::string description() const = 0;
    virtual double nominalRateHz() const = 0;

    // Starts the insertion following `schedule` from depth 0. False with `error` (what
    // happened and what to do) when the rig cannot start.
    virtual bool start(const DutyCycleSchedule& schedule, std::string& error) = 0;
    // A new schedule from the adaptive replanning; the control loop takes it at its next cycle.
    virtual void updateSchedule(const DutyCycleSchedule& schedule) = 0;
    virtual void pause() = 0;
    virtual void resume() = 0;
    // Zero insertion and zero spin from the next control cycle on; the arm holds its pose.
    virtual void stop() = 0;
    // The operator (or the tracker) measured the tip: the model tip restarts from it.
    virtual void correctTip(const Configuration& tip, double depth_mm) = 0;

    // Moves the telemetry published since the last call into `out` (appends).
    virtual std::size_t drainTelemetry(std::vector<TelemetrySample>& out) = 0;
    // The schedule was followed to its end and the needle is at rest.
    virtual bool insertionComplete() const = 0;
    // Words for the active fault bits: what happened, and what to do.
    virtual std::string faultDescription(std::uint32_t fault_flags) const = 0;

    // The simulated world as the camera shows it: what an operator looking at the image
    // would click. Empty on a real rig. Never fed to the controller or the planner.
    virtual std::optional<Configuration> observedTip() const { return std::nullopt; }

    // A rig on another computer: what is wrong with the link to it (none while it is
    // heard, and always none in-process). The remote controller holds the needle by itself
    // when the link goes silent; the console pauses too and says so.
    virtual std::optional<std::string> linkProblem() const { return std::nullopt; }
    // Refusals and other words from the rig since the last call, for the log.
    virtual std::vector<std::string> takeNotices() { return {}; }
};

}  // namespace needlesteer::console
