// `needlesteer-controller --robot plugin:PATH`: the controller's rig over a robot driver
// plugin. The simulated arm built as a plugin inserts into the simulated tissue, whose truth
// the controller logs at the end for scoring only; a plugin that is not the simulated arm (the
// template's ideal arm) runs with no simulated needle; every refusal stops the process at
// start-up with the loader's message and a non-zero exit code.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "hw/link/remote_rig.h"
#include "tests/app_controller/controller_process.h"

namespace needlesteer::controller {
namespace {

using testing::ControllerProcess;
using testing::startedPort;
using testing::straight;

// Runs `schedule` on the controller at `port` until it reports FINISHED; the last sample.
std::optional<TelemetrySample> insert(ControllerProcess& controller, int port,
                                      const DutyCycleSchedule& schedule) {
    link::RemoteRig rig(link::RemoteRigConfig{{"127.0.0.1", port}, ""});
    std::string error;
    EXPECT_TRUE(rig.connect(error)) << error;
    EXPECT_TRUE(rig.start(schedule, error, 5.0)) << error;
    EXPECT_TRUE(controller.waitForLine("RUNNING -> FINISHED", 60.0)) << controller.allOutput();
    std::vector<TelemetrySample> samples;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!rig.insertionComplete() && std::chrono::steady_clock::now() < deadline) {
        rig.drainTelemetry(samples);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    rig.drainTelemetry(samples);
    EXPECT_TRUE(rig.insertionComplete());
    if (samples.empty()) {
        ADD_FAILURE() << "no telemetry reached the console";
        return std::nullopt;
    }
    std::size_t faulted = 0;
    for (const TelemetrySample& s : samples) {
        faulted += s.fault_flags != 0U ? 1 : 0;
    }
    EXPECT_EQ(faulted, 0U) << "of " << samples.size() << " samples";
    return samples.back();
}

struct Insertion {
    TelemetrySample last;   // the controller's telemetry, as the console receives it
    double tip_x_mm = 0.0;  // the simulated needle's truth, from the controller's log
    double tip_y_mm = 0.0;
    double tip_angle_deg = 0.0;
    double depth_mm = 0.0;
    std::string backend;  // the controller's "robot backend: ..." line
};

// A straight insertion (DC = 1, spinning all the way) on a controller started with `args`.
std::optional<Insertion> insertStraight(std::vector<std::string> args, double to_mm) {
    args.insert(args.end(), {"--listen", "127.0.0.1:0"});
    ControllerProcess controller(args);
    const auto backend = controller.waitForLine("robot backend: (.*)", 20.0);
    if (!backend) {
        ADD_FAILURE() << controller.allOutput();
        return std::nullopt;
    }
    Insertion result;
    result.backend = (*backend)[1].str();
    const int port = startedPort(controller);
    if (port <= 0) {
        return std::nullopt;
    }
    const auto last = insert(controller, port, straight(to_mm));
    // The backend logs the truth from the control side, in either order against FINISHED.
    const auto truth = controller.waitForLine(
        R"(simulation truth at the end: tip \(([-0-9.]+), ([-0-9.]+)\) mm, ([-0-9.]+) deg, )"
        R"(depth ([-0-9.]+) mm)",
        10.0, ControllerProcess::Since::start);
    if (!last || !truth) {
        ADD_FAILURE() << controller.allOutput();
        return std::nullopt;
    }
    result.last = *last;
    result.tip_x_mm = std::stod((*truth)[1].str());
    result.tip_y_mm = std::stod((*truth)[2].str());
    result.tip_angle_deg = std::stod((*truth)[3].str());
    result.depth_mm = std::stod((*truth)[4].str());
    ::kill(controller.pid(), SIGTERM);
    EXPECT_EQ(controller.waitForExit(20.0), 0) << controller.allOutput();
    return result;
}

// The controller's default scenario: entry (40, 5) mm pointing down the image (+y), so the
// controller's model tip of a straight 20 mm insertion ends at (40, 25) mm. The simulated
// needle's arc length falls behind the holder's depth by the tissue's entry compression and
// axial slip (docs/simulation.md): it ends short of that, where the built-in simulated rig's
// needle ends on the same scenario.
TEST(ControllerPlugin, TheSimulatedArmPluginInsertsIntoTheSimulatedTissue) {
    const auto plugin = insertStraight({"--robot", "plugin:" NEEDLESTEER_SIMULATED_ARM_PLUGIN,
                                        "--plugin-options", "latency_ms=2,encoder_noise_rad=2e-6"},
                                       20.0);
    ASSERT_TRUE(plugin);
    EXPECT_NE(plugin->backend.find("robot plugin 'simulated arm' ("), std::string::npos)
        << plugin->backend;
    EXPECT_NE(plugin->backend.find("arm viper_s650, the needle in simulated tissue"),
              std::string::npos)
        << plugin->backend;
    const auto builtin = insertStraight({}, 20.0);
    ASSERT_TRUE(builtin);
    for (const auto* r : {&*plugin, &*builtin}) {
        std::printf(
            "%s: measured depth %.3f mm, model tip (%.3f, %.3f) mm; simulated needle: depth "
            "%.3f mm, tip (%.3f, %.3f) mm at %.2f deg\n",
            r == &*plugin ? "through the plugin" : "the built-in simulated rig",
            r->last.insertion_depth_mm, r->last.model_tip_x_mm, r->last.model_tip_y_mm, r->depth_mm,
            r->tip_x_mm, r->tip_y_mm, r->tip_angle_deg);
    }
    EXPECT_NEAR(plugin->last.insertion_depth_mm, 20.0, 0.05);
    EXPECT_NEAR(plugin->last.model_tip_x_mm, 40.0, 0.05);
    EXPECT_NEAR(plugin->last.model_tip_y_mm, 25.0, 0.05);
    // The needle the camera would film, moved by the plugin arm's measured joints.
    EXPECT_NEAR(plugin->depth_mm, 20.0, 0.05);
    EXPECT_NEAR(plugin->tip_x_mm, 40.0, 0.1);
    EXPECT_GT(plugin->tip_y_mm, 5.0 + 15.0);  // inserted, behind the holder by the slip
    EXPECT_LT(plugin->tip_y_mm, 25.0);
    EXPECT_NEAR(plugin->tip_angle_deg, 90.0, 0.5);
    EXPECT_NEAR(plugin->tip_x_mm, builtin->tip_x_mm, 0.05);
    EXPECT_NEAR(plugin->tip_y_mm, builtin->tip_y_mm, 0.05);
    EXPECT_NEAR(plugin->depth_mm, builtin->depth_mm, 0.05);
}

// The arm is the option's (--arm): a UR5e, whose wrist turns at 180 deg/s, on the default
// phantom spun at 150 deg/s (3 mm per turn, 1.25 mm/s), through the simulated arm's plugin.
TEST(ControllerPlugin, TheArmOptionPutsAUr5eBehindTheSimulatedArmPlugin) {
    const std::string scenario = std::string(::testing::TempDir()) + "/needlesteer_plugin_ur5e_" +
                                 std::to_string(::getpid()) + ".json";
    {
        std::ofstream out(scenario);
        out << R"({"format": "needlesteer.scenario/1", "name": "ur5e-straight",
          "workspace": {"rect": [0, 0, 100, 170]}, "obstacles": [],
          "entry": {"position": [40, 5], "angle_deg": 90},
          "target": {"position": [60, 125], "radius_mm": 1.0},
          "needle": {"kappa_max_per_mm": 0.004, "max_depth_mm": 160},
          "duty_cycle": {"omega_ref_deg_s": 150, "delta_s_mm": 3.0, "turns_per_cycle": 1},
          "simulation": {"seed": 1}})";
    }
    const auto ur5e = insertStraight({"--robot", "plugin:" NEEDLESTEER_SIMULATED_ARM_PLUGIN,
                                      "--arm", "ur5e", "--scenario", scenario},
                                     10.0);
    std::remove(scenario.c_str());
    ASSERT_TRUE(ur5e);
    EXPECT_NE(ur5e->backend.find("arm ur5e, the needle in simulated tissue"), std::string::npos)
        << ur5e->backend;
    std::printf(
        "UR5e through the plugin: measured depth %.3f mm; simulated needle: depth %.3f mm, tip "
        "(%.3f, %.3f) mm at %.2f deg\n",
        ur5e->last.insertion_depth_mm, ur5e->depth_mm, ur5e->tip_x_mm, ur5e->tip_y_mm,
        ur5e->tip_angle_deg);
    EXPECT_NEAR(ur5e->last.insertion_depth_mm, 10.0, 0.05);
    EXPECT_NEAR(ur5e->depth_mm, 10.0, 0.05);
    EXPECT_NEAR(ur5e->tip_x_mm, 40.0, 0.1);
    EXPECT_NEAR(ur5e->tip_angle_deg, 90.0, 0.5);
}

// A plugin that is not the simulated arm stands for a real arm: the controller steers it and
// reports telemetry; there is no simulated needle and no truth in its log.
TEST(ControllerPlugin, AnotherPluginRunsWithNoSimulatedNeedle) {
    ControllerProcess controller({"--listen", "127.0.0.1:0", "--robot",
                                  "plugin:" NEEDLESTEER_TEST_TEMPLATE_PLUGIN, "--plugin-options",
                                  "10.0.0.2"});
    const auto backend = controller.waitForLine("robot backend: (.*)", 20.0);
    ASSERT_TRUE(backend) << controller.allOutput();
    EXPECT_NE((*backend)[1].str().find("robot plugin 'my arm (template)' ("), std::string::npos);
    EXPECT_NE((*backend)[1].str().find("no simulated needle"), std::string::npos);
    const int port = startedPort(controller);
    ASSERT_GT(port, 0);
    const auto last = insert(controller, port, straight(10.0));
    ASSERT_TRUE(last);
    std::printf("the template's ideal arm: measured depth %.3f mm, model tip (%.3f, %.3f) mm\n",
                last->insertion_depth_mm, last->model_tip_x_mm, last->model_tip_y_mm);
    EXPECT_NEAR(last->insertion_depth_mm, 10.0, 0.05);
    EXPECT_NEAR(last->model_tip_y_mm, 15.0, 0.05);
    ::kill(controller.pid(), SIGTERM);
    EXPECT_EQ(controller.waitForExit(20.0), 0) << controller.allOutput();
    EXPECT_EQ(controller.allOutput().find("simulation truth"), std::string::npos);
}

TEST(ControllerPlugin, EveryRefusalStopsTheStartWithTheLoadersMessage) {
    struct Case {
        std::vector<std::string> args;
        int exit_code;
        std::string expected;
    };
    const std::vector<Case> cases = {
        // Probed when the options are parsed: one line, exit 2.
        {{"--robot", "plugin:/nonexistent/libarm.so"},
         2,
         "--robot plugin:/nonexistent/libarm.so: /nonexistent/libarm.so: robot plugin cannot be "
         "read (missing, a broken link, or no permission)"},
        {{"--robot", "plugin:" NEEDLESTEER_TEST_NOT_A_PLUGIN},
         2,
         "not a needlesteer robot plugin (it exports no needlesteer_robot_plugin()"},
        {{"--robot", "plugin:" NEEDLESTEER_TEST_FUTURE_ABI_PLUGIN},
         2,
         "robot plugin built for plugin ABI version 2; this needlesteer has ABI version 1: "
         "rebuild the plugin against this version's hw/robot/robot_plugin.h"},
        {{"--robot", "plugin:" NEEDLESTEER_SIMULATED_ARM_PLUGIN, "--arm", "kuka"},
         2,
         "--arm kuka: arm \"kuka\": unknown; expected one of"},
        // Loaded and brought up when the rig is built: exit 1.
        {{"--robot", "plugin:" NEEDLESTEER_SIMULATED_ARM_PLUGIN, "--plugin-options", "colour=red"},
         1,
         "cannot start the robot backend: robot plugin 'simulated arm' (" +
             std::string(NEEDLESTEER_SIMULATED_ARM_PLUGIN) +
             ") did not start: unknown option 'colour'"},
        {{"--robot", "plugin:" NEEDLESTEER_TEST_FAILING_PLUGIN},
         1,
         "cannot start the robot backend: robot plugin 'failing test arm' (" +
             std::string(NEEDLESTEER_TEST_FAILING_PLUGIN) +
             ") did not activate: the brakes did not release (test plugin) (now error)"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = c.args;
        args.insert(args.end(), {"--listen", "127.0.0.1:0", "--no-realtime-priority",
                                 "--no-memory-lock", "--no-record"});
        ControllerProcess process(args);
        EXPECT_EQ(process.waitForExit(20.0), c.exit_code) << c.args[1];
        const std::string out = process.allOutput();
        EXPECT_NE(out.find(c.expected), std::string::npos) << out;
        EXPECT_EQ(out.find("listening on"), std::string::npos) << out;
        EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
    }
}

}  // namespace
}  // namespace needlesteer::controller
