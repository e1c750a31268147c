#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "core/control/steering_cycle.h"
#include "core/control/steering_rig.h"
#include "core/kinematics/serial_manipulator.h"
#include "hw/robot/robot.h"
#include "hw/robot/robot_hardware.h"
#include "hw/robot/steering_loop.h"
#include "hw/rt/realtime_loop.h"

// The one rig assembly of the project: a robot behind its lifecycle wrapper (robot.h), the
// steering cycle of core/control (duty-cycle FSM and insertion PID), the lock-free channels
// between them and their owner, and the steering loop that runs one cycle against the robot.
// The console's in-process rig, the controller process's rig and the simulator's rig are all
// this class; only the clock differs:
//   - RealTime: the cycle runs on the real-time loop thread (hw/rt) at the configured rate,
//     as on the physical arm;
//   - Paced: the same cycle in simulated time on a plain thread, `speed` times faster than
//     the wall clock (the console's demonstrations and its GUI tests);
//   - Stepped: no thread; the owner calls step(t, dt) (the simulator, deterministic and
//     faster than real time).
// Whatever the clock, the owner talks to the cycle only through the channels, so every
// SteeringRig call returns at once.
namespace needlesteer {

// Called on the control thread after every cycle (noexcept, no allocation, no locks): the
// simulated world publishes what its camera sees (hw/simulated/simulated_world.h).
class CycleObserver {
  public:
    virtual ~CycleObserver() = default;
    virtual void afterCycle(const TelemetrySample& sample) noexcept = 0;
};

// What a LocalRig runs: the robot, the kinematic model the controller uses for it (with the
// needle holder as the tool frame), and the steering configuration.
struct RigHardware {
    RigHardware(std::unique_ptr<RobotHardware> robot_in, SerialManipulator arm_in,
                SteeringConfig steering_in, std::string description_in)
        : robot(std::move(robot_in)),
          arm(std::move(arm_in)),
          steering(steering_in),
          description(std::move(description_in)) {}

    std::unique_ptr<RobotHardware> robot;
    SerialManipulator arm;
    SteeringConfig steering;
    std::string description;
    // Optional, owned with the robot (it usually reads the robot's simulated truth).
    std::unique_ptr<CycleObserver> observer;
};

// Builds the hardware of one run; throws std::runtime_error with the reason when it cannot.
// Called again by reset(), which starts from a fresh rig (for the simulated rig: the needle
// back out of the tissue, the arm at its home pose).
using RigHardwareFactory = std::function<RigHardware()>;

enum class RigClock { RealTime, Paced, Stepped };

struct LocalRigOptions {
    RigClock clock = RigClock::RealTime;
    LoopOptions loop;         // RealTime: rate, late wake-up limit, priority, memory locking
    double speed = 10.0;      // Paced: simulated seconds per wall-clock second
    ControllerLimits limits;  // max_depth_mm is lowered to the steering configuration's
};

class LocalRig : public SteeringRig {
  public:
    // Builds the hardware, configures and activates the robot and, unless Stepped, starts the
    // control thread. Throws std::runtime_error naming what failed.
    LocalRig(RigHardwareFactory factory, LocalRigOptions options);
    ~LocalRig() override;  // holds the motion, stops the control thread, deactivates
    LocalRig(const LocalRig&) = delete;
    LocalRig& operator=(const LocalRig&) = delete;

    std::string description() const override;
    double telemetryRateHz() const override { return options_.loop.rate_hz; }
    ControllerLimits limits() const override { return limits_; }
    bool loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) override;
    bool startInsertion(std::string& reason) override;
    void holdMotion() override;
    bool resumeInsertion(std::string& reason) override;
    bool correctTip(const TipCorrection& correction, std::string& reason) override;
    bool reset(std::string& reason) override;
    RigStatus status() const override;
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override;
    std::optional<Eigen::Matrix4d> endEffectorPose() const override;

    // Stepped only: one control cycle at time t (s) with the period dt (s).
    void step(double t, double dt);
    // Holds the motion, lets the loop run a few held cycles, stops it and deactivates the
    // robot (the controller's exit). Idempotent; the destructor calls it.
    void shutdown();

    // The robot being driven, and its kinematic model: for the simulator's world and tests
    // (the simulated rig's truth and fault hooks). Valid until reset().
    RobotHardware& hardware() { return *run_->hardware.robot; }
    const SerialManipulator& arm() const { return run_->hardware.arm; }
    const SteeringCycle& steeringCycle() const { return run_->steering; }
    LifecycleState robotState() const { return run_->robot.state(); }
    // Control cycles run so far, and telemetry samples the full channel dropped.
    std::uint64_t cyclesRun() const { return cycles_.load(std::memory_order_acquire); }
    std::size_t telemetryDropped() const { return run_->channels.telemetry.dropped(); }
    // The real-time loop's statistics (RealTime only; zeros otherwise).
    LoopStatistics loopStatistics() const;

  private:
    // One run of the rig: rebuilt by reset().
    struct Run : RealtimeTask {
        Run(RigHardware built, LocalRig& owner);
        void cycle(const CycleTiming& timing) noexcept override;
        RigHardware hardware;
        Robot robot;
        SteeringCycle steering;
        SteeringChannels channels;
        SteeringLoop loop;
        LocalRig& owner;
    };
    void open();
    void close();
    void afterCycle(Run& run) noexcept;
    void runPaced();
    bool command(SteeringCommand c, std::string& reason);

    RigHardwareFactory factory_;
    LocalRigOptions options_;
    ControllerLimits limits_;
    std::unique_ptr<Run> run_;
    std::unique_ptr<RealtimeLoop> realtime_;
    std::thread paced_;
    std::atomic<bool> stop_paced_{false};
    bool open_ = false;

    // Published by the control thread after each cycle.
    std::atomic<bool> complete_{false};
    std::atomic<std::uint32_t> faults_{0};
    std::atomic<std::uint64_t> cycles_{0};
    // The owner's view, from the telemetry it drained.
    JointVector last_measured_ = JointVector::Zero();
    bool have_measured_ = false;
    bool schedule_loaded_ = false;
};

}  // namespace needlesteer
