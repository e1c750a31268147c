#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"
#include "core/scenario/scenario_loader.h"
#include "hw/robot/local_rig.h"
#include "tests/support/console_helpers.h"

// The console with robot.backend "plugin": the robot driver plugin runs in the console's
// process through the one rig assembly (LocalRig), here the simulated arm built as a plugin in
// simulated time x10. The needle is in the simulated tissue, moved by that arm's measured
// joints; the simulated camera films it, and automatic tracking brings the paper's example
// (tissue 12% less curved than identified, entry 2 degrees off: about 6 mm open loop) to the
// target as it does on the built-in simulated rig.
namespace needlesteer::console {
namespace {

RigConfig pluginConfig() {
    RigConfig config;
    config.robot.backend = RobotBackend::Plugin;
    config.robot.plugin = NEEDLESTEER_SIMULATED_ARM_PLUGIN;
    config.robot.plugin_options = "latency_ms=2,encoder_noise_rad=2e-6,seed=4";
    config.robot.simulation_speed = 10.0;
    config.camera.tip_tracking = TipTracking::Automatic;
    return config;
}

TEST(PluginConsole, TheRigSummaryNamesThePluginAndTheClock) {
    const ConsoleParts parts = composeConsole(pluginConfig(), QString());
    EXPECT_TRUE(parts.warnings.empty());
    EXPECT_TRUE(parts.world);  // the simulated camera's world, fed by the simulated tissue
    EXPECT_EQ(
        parts.rig_summary.toStdString(),
        "Robot plugin " + std::string(NEEDLESTEER_SIMULATED_ARM_PLUGIN) + ", simulated time ×10");
}

// Start builds the rig through the console's rig factory: a plugin that fails to activate is
// refused with the loader's message, and a real arm's plugin never runs in simulated time.
TEST(PluginConsole, StartReportsThePluginsRefusals) {
    const Scenario scenario = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                               "/resources/scenarios/paper-single-arc.json");
    RigConfig failing = pluginConfig();
    failing.robot.plugin = NEEDLESTEER_TEST_FAILING_PLUGIN;
    failing.robot.plugin_options.clear();
    failing.robot.simulation_speed = 1.0;
    std::string error;
    EXPECT_EQ(composeConsole(failing, QString()).rig_factory(scenario, error), nullptr);
    EXPECT_EQ(error, "robot plugin 'failing test arm' (" +
                         std::string(NEEDLESTEER_TEST_FAILING_PLUGIN) +
                         ") did not activate: the brakes did not release (test plugin) (now "
                         "error)");

    RigConfig real_arm = pluginConfig();
    real_arm.robot.plugin = NEEDLESTEER_TEST_TEMPLATE_PLUGIN;
    real_arm.robot.plugin_options = "10.0.0.2";
    error.clear();
    EXPECT_EQ(composeConsole(real_arm, QString()).rig_factory(scenario, error), nullptr);
    EXPECT_EQ(error, "robot.simulation_speed 10: robot plugin 'my arm (template)' (" +
                         std::string(NEEDLESTEER_TEST_TEMPLATE_PLUGIN) +
                         ") is not the simulated arm and runs in real time only; set "
                         "robot.simulation_speed to 1");

    RigConfig options = pluginConfig();
    options.robot.plugin_options = "colour=red";
    error.clear();
    EXPECT_EQ(composeConsole(options, QString()).rig_factory(scenario, error), nullptr);
    EXPECT_NE(error.find("robot plugin 'simulated arm' ("), std::string::npos) << error;
    EXPECT_NE(error.find(") did not start: unknown option 'colour'"), std::string::npos) << error;
}

TEST(PluginConsole, TheSimulatedArmPluginInsertsAndTheCameraFilmsItsNeedle) {
    QStandardPaths::setTestModeEnabled(true);
    auto window = std::make_unique<MainWindow>(composeConsole(pluginConfig(), QString()));
    window->resize(1400, 900);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    const std::filesystem::path sessions =
        std::filesystem::temp_directory_path() /
        ("needlesteer-plugin-console-test-" + std::to_string(QCoreApplication::applicationPid()));
    std::filesystem::remove_all(sessions);
    window->procedure()->setSessionFolder(sessions);

    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    ASSERT_NO_FATAL_FAILURE(test::planAndStart(*window));
    auto* rig = dynamic_cast<LocalRig*>(window->procedure()->rig());
    ASSERT_NE(rig, nullptr);
    const std::string description = rig->description();
    EXPECT_NE(description.find("robot plugin 'simulated arm' ("), std::string::npos) << description;
    EXPECT_NE(description.find("the needle in simulated tissue"), std::string::npos) << description;
    EXPECT_STREQ(rig->hardware().name(), ("robot plugin 'simulated arm' (" +
                                          std::string(NEEDLESTEER_SIMULATED_ARM_PLUGIN) + ")")
                                             .c_str());
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Done ||
                                 window->procedure()->phase() == RunPhase::Faulted,
                             180000);
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Done)
        << window->noticeBanner()->text().toStdString();

    const auto latest = window->procedure()->digest().latest();
    ASSERT_TRUE(latest);
    const auto tip = test::imageTip(*window);
    ASSERT_TRUE(tip);
    const Eigen::Vector2d target = window->document()->scenario().target.position;
    const double error = (tip->position - target).norm();
    std::printf(
        "console through the simulated arm plugin: measured depth %.2f mm, the filmed tip "
        "(%.2f, %.2f) mm, %.2f mm from the target; %d tracked frames, %d replans\n",
        latest->insertion_depth_mm, tip->position.x(), tip->position.y(), error,
        window->procedure()->trackedFrames(), window->procedure()->replans());
    EXPECT_GT(latest->insertion_depth_mm, 100.0);
    EXPECT_EQ(latest->fault_flags, 0U);
    EXPECT_GT(window->procedure()->trackedFrames(), 100);  // the camera saw the needle
    EXPECT_GE(window->procedure()->replans(), 1);
    EXPECT_LT(error, 2.0);  // open loop: about 6 mm

    window->procedure()->stop();
    window->document()->markSaved(QString());
    window.reset();
    std::filesystem::remove_all(sessions);
}

}  // namespace
}  // namespace needlesteer::console
