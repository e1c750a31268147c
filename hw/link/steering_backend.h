#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/telemetry.h"
#include "core/planning/duty_cycle_schedule.h"
#include "hw/link/command_protocol.h"

// What the controller link drives: the steering control of section V (duty-cycle control
// and insertion control running on their real-time thread) over one robot backend. The
// link decides which command is valid when (controller_service.h); a backend only carries
// them out. Every call comes from the link's thread and must not wait on the control
// thread: commands cross to it through lock-free channels.
namespace needlesteer::link {

struct BackendStatus {
    bool insertion_done = false;    // the schedule's end depth was reached, robot holding
    std::uint32_t fault_flags = 0;  // nonzero: the rig faulted and holds (control/faults.h)
    std::string fault;              // what the fault is, for the operator
};

class SteeringBackend {
  public:
    virtual ~SteeringBackend() = default;

    // The controller's own bounds; every schedule is checked against them before load.
    virtual ControllerLimits limits() const = 0;
    // Hands a (validated) schedule to the control thread; during an insertion it takes
    // effect at the current depth (adaptive replanning, section IV).
    virtual bool loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) = 0;
    // Begins the insertion along the loaded schedule.
    virtual bool startInsertion(std::string& reason) = 0;
    // Duty-cycle FSM to STOP and the robot holds its pose. Never fails, never waits.
    virtual void holdMotion() = 0;
    // Goes on from a hold at the depth reached.
    virtual bool resumeInsertion(std::string& reason) = 0;
    // The measured tip: the model-predicted tip restarts from it (section IV-B).
    virtual bool correctTip(const TipCorrection& correction, std::string& reason) = 0;
    // Clears the schedule and any fault and brings the rig back to its start.
    virtual bool reset(std::string& reason) = 0;

    virtual BackendStatus status() const = 0;
    // Moves the telemetry samples published since the last call into `out` (appending).
    virtual std::size_t drainTelemetry(std::vector<TelemetrySample>& out) = 0;
    // The end-effector pose in the robot base frame (metres), when the rig knows it.
    virtual std::optional<Eigen::Matrix4d> endEffectorPose() const = 0;
};

}  // namespace needlesteer::link
