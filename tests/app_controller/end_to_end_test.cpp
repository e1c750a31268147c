// An insertion planned by the Arc-RRT, run once in-process (the steering loop stepping the
// simulated rig in simulated time, as the console's default rig does) and once through a
// `needlesteer-controller` process on 127.0.0.1: the same schedule must end with the same
// final error. The controller's simulated rig reports its truth in its log for this scoring
// only; neither the controller nor the console ever reads it.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "core/planning/arc_rrt_planner.h"
#include "core/planning/reference_selector.h"
#include "core/scenario/scenario_loader.h"
#include "hw/link/remote_rig.h"
#include "hw/robot/robot.h"
#include "hw/robot/simulated_rig.h"
#include "hw/robot/steering_loop.h"
#include "tests/app_controller/controller_process.h"

namespace needlesteer::controller {
namespace {

using testing::ControllerProcess;

const std::string kScenario = std::string(NEEDLESTEER_TEST_RESOURCES) + "/controller-e2e.json";

struct InProcessResult {
    double final_error_mm = 0.0;
    double depth_mm = 0.0;
    Configuration model_tip;
};

// The console's in-process rig: the same SteeringLoop, stepped at 1 kHz in simulated time.
InProcessResult insertInProcess(const Scenario& scenario, const DutyCycleSchedule& schedule) {
    SimulatedRig rig(scenario);
    Robot robot(rig);
    EXPECT_TRUE(robot.configure() && robot.activate());
    SteeringCycle cycle(rig.arm(), rig.steeringConfig());
    auto channels = std::make_unique<SteeringChannels>();
    SteeringLoop loop(robot, cycle, *channels);
    channels->schedule.publish(schedule);
    channels->commands.tryPush(SteeringCommand::Start);
    const double dt = 0.001;
    for (int k = 0; k < 120000; ++k) {
        loop.runCycle(k * dt, dt);
        channels->telemetry.drain([](const TelemetrySample&) {});
        const TelemetrySample& s = loop.lastSample();
        EXPECT_EQ(s.fault_flags, 0U);
        if (k > 10 && s.insertion_depth_mm >= schedule.endDepthMm() &&
            s.fsm_state == DutyCycleState::Stop) {
            break;
        }
    }
    InProcessResult r;
    const NeedleTruth& truth = rig.truth();
    r.final_error_mm = (truth.tip.position - scenario.target.position).norm();
    r.depth_mm = loop.lastSample().insertion_depth_mm;
    r.model_tip.position = {loop.lastSample().model_tip_x_mm, loop.lastSample().model_tip_y_mm};
    r.model_tip.angle_rad = loop.lastSample().model_tip_angle_rad;
    return r;
}

TEST(ControllerEndToEnd, ARemoteInsertionReachesTheSameFinalErrorAsInProcess) {
    const Scenario scenario = loadScenarioFile(kScenario);
    const PlanResult planned = ArcRrtPlanner().solve(PlanningProblem::fromScenario(scenario));
    ASSERT_TRUE(planned.success) << planned.message;
    const DutyCycleSchedule schedule =
        ReferenceSelector(scenario.needle.kappa_max_per_mm).schedule(planned.plan);
    ASSERT_GT(schedule.count, 0);

    const InProcessResult local = insertInProcess(scenario, schedule);
    EXPECT_NEAR(local.depth_mm, schedule.endDepthMm(), 0.05);
    EXPECT_GT(local.final_error_mm, 0.1);  // open loop, tissue and entry off: not zero

    ControllerProcess controller({"--listen", "127.0.0.1:0", "--scenario", kScenario});
    const auto listening = controller.waitForLine(R"(listening on 127\.0\.0\.1:(\d+))", 20.0);
    ASSERT_TRUE(listening) << controller.allOutput();
    link::RemoteRig rig(link::RemoteRigConfig{{"127.0.0.1", std::stoi((*listening)[1].str())}, ""});
    std::string error;
    ASSERT_TRUE(rig.connect(error)) << error;
    ASSERT_TRUE(rig.start(schedule, error, 5.0)) << error;
    const auto finished = controller.waitForLine(
        R"(simulation truth at the end: .* error to the target ([0-9.]+) mm)", 60.0);
    ASSERT_TRUE(finished) << controller.allOutput();
    const double remote_error = std::stod((*finished)[1].str());
    ASSERT_TRUE(controller.waitForLine("RUNNING -> FINISHED", 5.0)) << controller.allOutput();

    std::cout << "final error: in-process " << local.final_error_mm << " mm, remote "
              << remote_error << " mm (" << schedule.count << " segments to "
              << schedule.endDepthMm() << " mm)\n";
    // The control loop runs on measured time steps in both; the remote one wakes with the
    // jitter of a loaded machine, so its steps differ by microseconds, not its path.
    EXPECT_NEAR(remote_error, local.final_error_mm, 0.1);

    std::vector<TelemetrySample> samples;
    rig.drainTelemetry(samples);
    ASSERT_FALSE(samples.empty());
    EXPECT_NEAR(samples.back().insertion_depth_mm, local.depth_mm, 0.1);
    ASSERT_TRUE(rig.needleTip());
    EXPECT_NEAR((rig.needleTip()->position - local.model_tip.position).norm(), 0.0, 0.1);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!rig.insertionComplete() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(rig.insertionComplete());  // STATUS Controller FINISHED reached the console
}

}  // namespace
}  // namespace needlesteer::controller
