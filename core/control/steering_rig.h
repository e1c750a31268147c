#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/duty_cycle_schedule.h"
#include "core/control/telemetry.h"

// The rig as the insertion procedure drives it: the steering control of section V (the
// duty-cycle control and the insertion control on their real-time thread) over one robot,
// whether it runs in this process (hw/robot/local_rig.h) or on the controller computer of
// the paper's two-PC setup (hw/link/remote_rig.h), and whatever drives it: the console's
// procedure, the controller's link service, the simulator. One interface, so that the
// procedure cannot tell which rig it has.
//
// Threads: every call comes from the one thread that owns the rig (the console's GUI thread,
// the controller's link thread, the simulator's loop) and returns without waiting on the
// control thread: commands cross to it through lock-free channels, and what the control
// thread reports comes back through drainTelemetry() and status().
namespace needlesteer {

// The controller's own bounds on what may be commanded, whatever a console sends: every
// schedule is checked against them before it reaches the control thread.
struct ControllerLimits {
    double max_depth_mm = 150.0;  // insertion travel of the needle holder
    double min_segment_mm = 0.1;  // shorter segments cannot be duty-cycled
    int max_segments = DutyCycleSchedule::kCapacity;
    double min_duty_cycle = 0.0;  // (2): DC = 0 is the natural curvature kappa_max
    double max_duty_cycle = 1.0;  // (2): DC = 1 is straight
};

// The operator's (or the tracker's) measurement of the tip: the configuration q = (x, y, phi)
// of section IV-A, plane mm and rad, observed at an insertion depth. The model-predicted tip
// of the control loop restarts from it. Trivially copyable: it crosses to the control thread
// through a lock-free channel.
struct TipCorrection {
    double x_mm = 0.0, y_mm = 0.0, angle_rad = 0.0;
    double depth_mm = 0.0;
};

struct RigStatus {
    // The schedule's end depth was reached and the duty-cycle FSM is in STOP: the arm holds.
    bool insertion_done = false;
    std::uint32_t fault_flags = 0;  // nonzero: the rig faulted and holds (control/faults.h)
    std::string fault;              // what the fault is, in words ("following error")
    // The rig refused a command the insertion depends on (a schedule, start or resume):
    // `fault` says which and why. The motion may never have started.
    bool refused = false;
    // A rig on another computer: what is wrong with the link to it (none while it is heard,
    // and always none in-process). The remote controller holds the needle by itself when the
    // link goes silent.
    std::optional<std::string> link_problem;
};

class SteeringRig {
  public:
    virtual ~SteeringRig() = default;

    virtual std::string description() const = 0;
    // The rate of the telemetry drainTelemetry() hands out (a remote rig decimates it).
    virtual double telemetryRateHz() const = 0;
    virtual ControllerLimits limits() const = 0;

    // Hands a schedule to the control thread; during an insertion it takes effect at the
    // current depth (adaptive replanning, section IV). False with `reason` when refused.
    virtual bool loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) = 0;
    // Begins the insertion along the loaded schedule.
    virtual bool startInsertion(std::string& reason) = 0;
    // Duty-cycle FSM to STOP: no insertion, no spin, the arm holds its pose under control.
    // Never fails, never waits, whatever the state: Stop must never be refused.
    virtual void holdMotion() = 0;
    // Goes on from a hold at the depth reached.
    virtual bool resumeInsertion(std::string& reason) = 0;
    // The measured tip: the model-predicted tip restarts from it (section IV-B).
    virtual bool correctTip(const TipCorrection& correction, std::string& reason) = 0;
    // Clears the schedule and any fault and brings the rig back to its start.
    virtual bool reset(std::string& reason) = 0;

    virtual RigStatus status() const = 0;
    // Moves the telemetry published since the last call into `out` (appending).
    virtual std::size_t drainTelemetry(std::vector<TelemetrySample>& out) = 0;
    // Refusals and other words from the rig since the last call, for the operator's log.
    virtual std::vector<std::string> takeNotices() { return {}; }
    // The end-effector pose in the robot base frame (metres), when the rig knows it.
    virtual std::optional<Eigen::Matrix4d> endEffectorPose() const { return std::nullopt; }
};

}  // namespace needlesteer
