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
#include "core/session/session_files.h"
#include "core/session/session_reader.h"
#include "hw/link/remote_rig.h"
#include "hw/robot/robot.h"
#include "hw/robot/steering_loop.h"
#include "hw/simulated/simulated_rig.h"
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
    // The state change and the truth are logged in the same cycle of the service, in either
    // order.
    ASSERT_TRUE(controller.waitForLine("RUNNING -> FINISHED", 5.0, ControllerProcess::Since::start))
        << controller.allOutput();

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
    // The model tip integrates the measured depth: on a loaded machine the remote loop's
    // measured steps put it up to a tenth of a millimetre or so from the in-process one.
    EXPECT_NEAR((rig.needleTip()->position - local.model_tip.position).norm(), 0.0, 0.2);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!rig.insertionComplete() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(rig.insertionComplete());  // STATUS Controller FINISHED reached the console

    // The controller recorded the insertion by itself: one complete session with
    // the console's schedule, the start and end, and every control cycle up to the end.
    const auto saved =
        controller.waitForLine(R"(session saved: (.*) \((\d+) samples, (\d+) dropped\))", 10.0);
    ASSERT_TRUE(saved) << controller.allOutput();
    EXPECT_EQ((*saved)[3].str(), "0");
    const auto files = listSessionFiles(controller.sessionsDir());
    ASSERT_EQ(files.size(), 1U);
    SessionReader session(files.front());
    EXPECT_EQ(session.info().state, SessionState::Complete);
    EXPECT_EQ(session.info().source, "controller");
    EXPECT_EQ(session.info().scenario_name, scenario.name);
    EXPECT_EQ(session.info().end_reason, "plan_complete");
    EXPECT_EQ(session.telemetryCount(), std::stoull((*saved)[2].str()));
    // The insertion at 1 kHz: at least one sample per millisecond of its simulated length.
    const SessionSummary summary = session.summary();
    EXPECT_GT(static_cast<double>(session.telemetryCount()), 0.9 * summary.duration_s * 1000.0);
    int starts = 0, plans = 0, stops = 0;
    for (const SessionEvent& e : session.events()) {
        starts += e.kind == EventKind::Start ? 1 : 0;
        plans += e.kind == EventKind::Plan ? 1 : 0;
        stops += e.kind == EventKind::Stop ? 1 : 0;
    }
    EXPECT_EQ(starts, 1);
    EXPECT_EQ(plans, 1);  // the schedule the console loaded before the start
    EXPECT_EQ(stops, 1);
    const auto last = session.telemetryAt(summary.end_s);
    ASSERT_TRUE(last);
    EXPECT_NEAR(last->insertion_depth_mm, local.depth_mm, 0.1);
}

}  // namespace
}  // namespace needlesteer::controller
