#pragma once

#include <memory>
#include <vector>

#include "core/control/steering_cycle.h"
#include "core/scenario/scenario_loader.h"
#include "hw/robot/robot.h"
#include "hw/robot/steering_loop.h"
#include "hw/simulated/simulated_rig.h"

// The closed loop the tests run in simulated time: the simulated rig behind the Robot
// lifecycle wrapper, the steering cycle, the steering loop and its channels, stepped at 1 kHz.
namespace needlesteer::testing_support {

inline Scenario paperScenario() {
    return loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                            "/resources/scenarios/paper-single-arc.json");
}

inline DutyCycleSchedule makeSchedule(std::initializer_list<DutyCycleSegment> segments) {
    DutyCycleSchedule s;
    for (const DutyCycleSegment& seg : segments) {
        s.segments[static_cast<std::size_t>(s.count++)] = seg;
    }
    s.plan_id = 1;
    return s;
}

struct RigHarness {
    static constexpr double kDt = 0.001;

    // `steering` replaces the scenario's steering configuration (the rig's steeringConfig())
    // when given.
    explicit RigHarness(const Scenario& scenario, const SimulatedRigOptions& options = {},
                        const SerialManipulator* controller_arm = nullptr,
                        const SteeringConfig* steering = nullptr)
        : rig(scenario, options),
          robot(rig),
          cycle(controller_arm != nullptr ? *controller_arm : rig.arm(),
                steering != nullptr ? *steering : rig.steeringConfig()),
          channels(std::make_unique<SteeringChannels>()),
          loop(robot, cycle, *channels) {
        robot.configure();
        robot.activate();
    }

    void start(const DutyCycleSchedule& schedule) {
        channels->schedule.publish(schedule);
        channels->commands.tryPush(SteeringCommand::Start);
    }

    // One cycle; keeps the telemetry the loop published.
    const TelemetrySample& step() {
        loop.runCycle(t, kDt);
        t += kDt;
        channels->telemetry.drain([this](const TelemetrySample& s) {
            if (keep_samples) {
                samples.push_back(s);
            }
        });
        return loop.lastSample();
    }
    void runFor(double seconds) {
        const long n = std::lround(seconds / kDt);
        for (long i = 0; i < n; ++i) {
            step();
        }
    }
    // Until the FSM reports the schedule complete (or a fault, or the time limit).
    void runToCompletion(double max_seconds) {
        const long n = std::lround(max_seconds / kDt);
        for (long i = 0; i < n && !cycle.insertionComplete() && cycle.faults() == 0; ++i) {
            step();
        }
    }

    SimulatedRig rig;
    Robot robot;
    SteeringCycle cycle;
    std::unique_ptr<SteeringChannels> channels;
    SteeringLoop loop;
    double t = 0.0;
    bool keep_samples = true;
    std::vector<TelemetrySample> samples;
};

}  // namespace needlesteer::testing_support
