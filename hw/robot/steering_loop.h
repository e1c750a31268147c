#pragma once

#include <cstdint>

#include "core/control/duty_cycle_schedule.h"
#include "core/control/steering_cycle.h"
#include "core/control/steering_rig.h"
#include "core/control/telemetry.h"
#include "hw/robot/robot.h"
#include "hw/rt/realtime_loop.h"
#include "hw/rt/spsc_channel.h"

// One control cycle against a robot: read the robot -> steering cycle (FSM, PID) -> write the
// robot -> telemetry out. The same object runs under the real-time loop (as its task) and in
// simulated time (runCycle with the simulation's clock), so an insertion simulated faster than
// real time executes exactly the code the real-time thread does.
//
// Everything crossing into or out of the cycle goes through lock-free, allocation-free
// channels owned by the caller: the latest duty-cycle schedule and tip observation (a
// LatestValue each: only the newest matters), operator commands (an SPSC queue) and telemetry
// (an SPSC queue the console and the recorder drain).
namespace needlesteer {

struct SteeringChannels {
    LatestValue<DutyCycleSchedule> schedule;
    LatestValue<TipCorrection> tip;
    SpscChannel<SteeringCommand, 64> commands;
    SpscChannel<TelemetrySample, 4096> telemetry;  // 4 s at 1 kHz
};

class SteeringLoop : public RealtimeTask {
  public:
    SteeringLoop(Robot& robot, SteeringCycle& cycle, SteeringChannels& channels);

    // The real-time loop's entry point.
    void cycle(const CycleTiming& timing) noexcept override;
    // The same cycle in simulated time.
    void runCycle(double t, double dt, double wake_latency_s = 0.0, bool late = false,
                  double previous_work_s = 0.0, bool overrunning = false) noexcept;

    const TelemetrySample& lastSample() const { return cycle_.lastSample(); }

  private:
    Robot& robot_;
    SteeringCycle& cycle_;
    SteeringChannels& channels_;
    unsigned schedule_seen_ = 0;
    unsigned tip_seen_ = 0;
};

}  // namespace needlesteer
