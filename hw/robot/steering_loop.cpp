#include "hw/robot/steering_loop.h"

#include "core/control/faults.h"

namespace needlesteer {

SteeringLoop::SteeringLoop(Robot& robot, SteeringCycle& cycle, SteeringChannels& channels)
    : robot_(robot), cycle_(cycle), channels_(channels) {}

void SteeringLoop::cycle(const CycleTiming& timing) noexcept {
    runCycle(timing.t_s, timing.dt_s, timing.wake_latency_s, timing.late, timing.previous_work_s,
             timing.overrunning);
}

void SteeringLoop::runCycle(double t, double dt, double wake_latency_s, bool late,
                            double previous_work_s, bool overrunning) noexcept {
    const bool read_ok = robot_.read(t, dt);

    if (auto schedule = channels_.schedule.readIfNew(schedule_seen_)) {
        cycle_.setSchedule(*schedule);
    }
    if (auto tip = channels_.tip.readIfNew(tip_seen_)) {
        TipObservation observation;
        observation.tip.position = {tip->x_mm, tip->y_mm};
        observation.tip.angle_rad = tip->angle_rad;
        observation.depth_mm = tip->depth_mm;
        cycle_.observeTip(observation);
    }
    while (auto command = channels_.commands.tryPop()) {
        cycle_.command(*command);
    }

    SteeringInputs in;
    in.t_s = t;
    in.dt_s = dt;
    in.measured = robot_.positions();
    in.wake_latency_s = wake_latency_s;
    in.cycle_work_s = previous_work_s;
    const std::uint32_t robot_faults = robot_.faults();
    if (robot_faults & robotFaultBit(RobotFault::EmergencyStop)) {
        in.external_faults |= faultBit(Fault::EmergencyStop);
    }
    if (!read_ok || (robot_faults & ~robotFaultBit(RobotFault::EmergencyStop)) != 0) {
        in.external_faults |= faultBit(Fault::RobotFault);
    }
    if (late) {
        in.external_faults |= faultBit(Fault::LateWakeup);
    }
    if (overrunning) {
        in.external_faults |= faultBit(Fault::LoopOverrun);
    }
    const TelemetrySample& sample = cycle_.step(in);

    robot_.setCommand(cycle_.jointCommand());
    robot_.write(t, dt);
    channels_.telemetry.tryPush(sample);
}

}  // namespace needlesteer
