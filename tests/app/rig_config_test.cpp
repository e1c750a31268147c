#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QTabWidget>

#include "app/args/arguments.h"
#include "app/console/console_options.h"
#include "app/console/settings_dialog.h"
#include "hw/config/rig_config.h"

namespace needlesteer::console {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The error's key path for `json`, or "" when it parses.
std::string errorPath(const std::string& json) {
    try {
        parseRigConfig(json, "test.json");
    } catch (const RigConfigError& e) {
        return e.keyPath();
    }
    return "(accepted)";
}

std::string errorText(const std::string& json) {
    try {
        parseRigConfig(json, "test.json");
    } catch (const RigConfigError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(RigConfig, TheShippedDefaultIsValidAndEqualsTheBuiltInDefaults) {
    const RigConfig shipped =
        parseRigConfig(readFile(NEEDLESTEER_SOURCE_DIR "/resources/config/rig.json"), "rig.json");
    EXPECT_EQ(writeRigConfig(shipped), writeRigConfig(RigConfig{}));
    EXPECT_EQ(shipped.camera.source, CameraSource::Simulated);
    EXPECT_EQ(shipped.robot.backend, RobotBackend::Simulated);
    EXPECT_EQ(shipped.control_loop.rate_hz, 1000.0);
    EXPECT_EQ(shipped.duty_cycle.omega_ref_deg_s, 360.0);
}

TEST(RigConfig, OnlyTheFormatIsRequiredAndEverythingElseDefaults) {
    const RigConfig c = parseRigConfig(R"({"format": "needlesteer.rig/1"})", "min.json");
    EXPECT_EQ(writeRigConfig(c), writeRigConfig(RigConfig{}));
}

TEST(RigConfig, WritingThenReadingGivesTheSameConfiguration) {
    RigConfig c;
    c.camera.source = CameraSource::Device;
    c.camera.device = "/dev/video2";
    c.camera.fps = 24.5;
    c.camera.latency_ms = 95.0;
    c.camera.tip_tracking = TipTracking::Automatic;
    c.robot.backend = RobotBackend::Remote;
    c.robot.controller_address = "10.0.0.7:18944";
    c.robot.controller_token_file = "/etc/needlesteer/token";
    c.slicer.listen = "127.0.0.1:18945";
    c.needle_holder.translation_mm = {1.5, -2.0, 101.25};
    c.needle_holder.rotation_deg = {0.5, 0.0, -90.0};
    c.insertion_pid.tilt = {15.0, 56.25, 0.0};
    c.insertion_pid.lateral.kd = 0.5;
    c.duty_cycle.omega_ref_deg_s = 540.0;
    c.duty_cycle.delta_s_mm = 0.5;
    c.control_loop.rate_hz = 500.0;
    c.limits.max_depth_mm = 180.0;
    const std::string text = writeRigConfig(c);
    const RigConfig back = parseRigConfig(text, "round-trip");
    EXPECT_EQ(writeRigConfig(back), text);
    EXPECT_EQ(back.camera.device, "/dev/video2");
    EXPECT_DOUBLE_EQ(back.camera.latency_ms, 95.0);
    EXPECT_EQ(back.robot.controller_token_file, "/etc/needlesteer/token");
    EXPECT_EQ(back.needle_holder.translation_mm[2], 101.25);
    EXPECT_EQ(back.insertion_pid.tilt.ki, 56.25);
    EXPECT_EQ(back.insertion_pid.lateral.kd, 0.5);
    EXPECT_EQ(text.find("\"format\""), text.find('"'));  // the format comes first
}

TEST(RigConfig, EveryErrorNamesItsKeyPath) {
    const std::string f = R"("format": "needlesteer.rig/1")";
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"fsp": 30}})"), "camera.fsp");
    EXPECT_EQ(errorPath("{" + f + R"(, "camra": {}})"), "camra");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"fps": "30"}})"), "camera.fps");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"fps": 0}})"), "camera.fps");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"latency_ms": -1}})"), "camera.latency_ms");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"latency_ms": 1e308}})"), "camera.latency_ms");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"width": 1280.5}})"), "camera.width");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"source": "webcam"}})"), "camera.source");
    EXPECT_EQ(errorPath("{" + f + R"(, "camera": {"source": "video_file"}})"), "camera.video_file");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"controller_address": "localhost"}})"),
              "robot.controller_address");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"controller_address": "h:70000"}})"),
              "robot.controller_address");
    EXPECT_EQ(errorPath("{" + f + R"(, "slicer": {"listen": "18945"}})"), "slicer.listen");
    EXPECT_EQ(errorPath("{" + f + R"(, "slicer": {"port": 18945}})"), "slicer.port");
    EXPECT_EQ(errorPath("{" + f + R"(, "needle_holder": {"translation_mm": [0, 0]}})"),
              "needle_holder.translation_mm");
    EXPECT_EQ(errorPath("{" + f + R"(, "insertion_pid": {"lateral": {"kp": -1}}})"),
              "insertion_pid.lateral.kp");
    EXPECT_EQ(errorPath("{" + f + R"(, "insertion_pid": {"nu": {}}})"), "insertion_pid.nu");
    EXPECT_EQ(errorPath("{" + f + R"(, "duty_cycle": {"delta_s_mm": 0}})"),
              "duty_cycle.delta_s_mm");
    EXPECT_EQ(errorPath("{" + f + R"(, "control_loop": {"rate_hz": 10}})"), "control_loop.rate_hz");
    EXPECT_EQ(errorPath("{" + f + R"(, "limits": []})"), "limits");
    EXPECT_EQ(errorPath("{" + f + R"(, "duty_cycle": {"omega_ref_deg_s": 720}})"),
              "duty_cycle.omega_ref_deg_s");  // above limits.max_spin_deg_s = 600
    EXPECT_EQ(errorPath(R"({"format": "needlesteer.rig/2"})"), "format");
    EXPECT_EQ(errorPath(R"({})"), "format");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {}, "robot": {}})"), "robot");
}

// The arm and the robot plugin: robot.arm, robot.urdf, robot.base_link, robot.tip_link,
// robot.backend "plugin", robot.plugin, robot.plugin_options.
TEST(RigConfig, TheArmAndThePluginAreCheckedAtLoad) {
    const std::string f = R"("format": "needlesteer.rig/1")";
    const std::string ur5e = std::string(NEEDLESTEER_SOURCE_DIR) + "/resources/robots/ur5e.urdf";
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"arm": "kuka"}})"), "robot.arm");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"arm": "urdf"}})"), "robot.urdf");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"arm": "urdf", "urdf": "/nonexistent.urdf"}})"),
              "robot.urdf");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"urdf": ")" + ur5e + R"("}})"), "robot.urdf");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"tip_link": "tool0"}})"), "robot.tip_link");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"arm": "ur5e", "tip_link": "gripper"}})"),
              "robot.arm");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"backend": "plugin"}})"), "robot.plugin");
    EXPECT_EQ(
        errorPath("{" + f + R"(, "robot": {"backend": "plugin", "plugin": "/nonexistent.so"}})"),
        "robot.plugin");
    EXPECT_EQ(errorPath("{" + f + R"(, "robot": {"backend": "plugin", "plugin": "/tmp"}})"),
              "robot.plugin");
    // A URDF arm's needle holder is its tip link: the section must be the identity.
    EXPECT_EQ(
        errorPath(
            "{" + f +
            R"(, "robot": {"arm": "ur5e"}, "needle_holder": {"translation_mm": [0, 0, 50]}})"),
        "needle_holder");
    const std::string missing =
        errorText("{" + f + R"(, "robot": {"arm": "ur5e", "tip_link": "gripper"}})");
    EXPECT_NE(missing.find("robot.arm: ur5e.urdf (built in): missing link: the tip link 'gripper'"),
              std::string::npos)
        << missing;
    const std::string plugin =
        errorText("{" + f + R"(, "robot": {"backend": "plugin", "plugin": "/nonexistent.so"}})");
    EXPECT_NE(plugin.find("robot.plugin: expected a robot plugin (a shared library file), got "
                          "\"/nonexistent.so\" (missing"),
              std::string::npos)
        << plugin;

    // Accepted: the UR5e with its needle holder at the identity by default, a URDF file with
    // its links, a plugin.
    const RigConfig ur = parseRigConfig("{" + f + R"(, "robot": {"arm": "ur5e"}})", "test.json");
    EXPECT_EQ(ur.needle_holder.translation_mm, (std::array<double, 3>{0.0, 0.0, 0.0}));
    EXPECT_NEAR(rigArm(ur).fkm(JointVector::Zero()).translation().y(), -0.2829, 1e-12);
    const RigConfig file = parseRigConfig(
        "{" + f + R"(, "robot": {"arm": "urdf", "urdf": ")" + ur5e +
            R"(", "base_link": "base_link", "tip_link": "tool0", "backend": "plugin", "plugin": ")" +
            std::string(NEEDLESTEER_SOURCE_DIR) +
            R"(/README.md", "plugin_options": "host=10.0.0.2"}})",
        "test.json");
    EXPECT_EQ(file.robot.backend, RobotBackend::Plugin);
    EXPECT_EQ(file.robot.plugin_options, "host=10.0.0.2");
    EXPECT_NEAR(rigArm(file).fkm(JointVector::Zero()).translation().y(), -0.2329, 1e-12);
    // The Viper: the needle holder after the tool-changer face.
    RigConfig viper;
    viper.needle_holder.translation_mm = {0.0, 0.0, 80.0};
    EXPECT_NEAR(rigArm(viper).fkm(JointVector::Zero()).translation().z(), 0.8116 + 0.08, 1e-12);
    // Written and read back, with the dialog in between.
    const std::string text = writeRigConfig(file);
    EXPECT_EQ(writeRigConfig(parseRigConfig(text, "round-trip")), text);
    SettingsDialog dialog(file, QString());
    RigConfig back;
    QString error;
    ASSERT_TRUE(dialog.validate(back, error)) << error.toStdString();
    EXPECT_EQ(writeRigConfig(back), text);
}

TEST(RigConfig, MessagesSayWhatWasExpectedAndWhatCameInstead) {
    const std::string text =
        errorText(R"({"format": "needlesteer.rig/1", "control_loop": {"rate_hz": 10}})");
    EXPECT_NE(
        text.find("test.json: control_loop.rate_hz: expected a number in [50, 10000], got 10"),
        std::string::npos)
        << text;
    EXPECT_NE(errorText("{not json").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorText("[1, 2]").find("expected an object"), std::string::npos);
}

TEST(RigConfig, AMissingFileIsAnErrorNamingIt) {
    try {
        loadRigConfigFile("/nonexistent/rig.json");
        FAIL() << "accepted a missing file";
    } catch (const RigConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/rig.json"), std::string::npos);
    }
}

TEST(ConsoleOptions, ControllerTakesAnAddressAndRefusesAnythingElse) {
    EXPECT_FALSE(parseConsoleOptions({}).controller_address);
    EXPECT_EQ(*parseConsoleOptions({"--controller", "10.0.0.7:18944"}).controller_address,
              "10.0.0.7:18944");
    EXPECT_EQ(*parseConsoleOptions({"--controller", "10.0.0.7"}).controller_address,
              "10.0.0.7:18944");  // the protocol's default port
    for (const char* bad : {"10.0.0.7:99999", "a:b:c", ""}) {
        try {
            parseConsoleOptions({"--controller", bad});
            ADD_FAILURE() << "accepted --controller " << bad;
        } catch (const cli::UsageError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("--controller: ", 0), 0U) << e.what();
        }
    }
}

// The dialog must hand back every key it was given, or "OK" would silently reset what it
// has no field for (the token file, the Slicer server were once such keys).
TEST(SettingsDialog, OkWithoutEditsGivesBackEveryKey) {
    RigConfig c;
    c.camera.source = CameraSource::Device;
    c.camera.device = "/dev/video2";
    c.camera.calibration_file = "/tmp/cam.json";
    c.camera.tip_tracking = TipTracking::Automatic;
    c.robot.backend = RobotBackend::Remote;
    c.robot.controller_address = "10.0.0.7:18944";
    c.robot.controller_token_file = "/etc/needlesteer/token";
    c.robot.simulation_speed = 4.0;
    c.needle_holder.translation_mm = {0.0, 0.0, 80.0};
    c.insertion_pid.depth.kd = 0.25;
    c.duty_cycle.delta_s_mm = 0.5;
    c.control_loop.max_wake_latency_ms = 20.0;
    c.limits.following_error_deg = 0.5;
    c.slicer.listen = "127.0.0.1:18945";
    c.camera.stall_policy = CameraStallPolicy::Continue;
    SettingsDialog dialog(c, QString());
    RigConfig back;
    QString error;
    ASSERT_TRUE(dialog.validate(back, error)) << error.toStdString();
    EXPECT_EQ(writeRigConfig(back), writeRigConfig(c));
}

// The keys a lab sets when it brings up its own arm and webcam are in the dialog too: the
// driver plugin and its options, the arm, the camera's latency, the bevel's roll correction.
TEST(SettingsDialog, ThePluginTheArmTheLatencyAndTheBevelRollAreEdited) {
    RigConfig c;
    c.robot.arm.arm = "ur5e";
    c.needle_holder = needleHolderDefault(c.robot.arm);
    SettingsDialog dialog(c, QString());
    auto* backend = dialog.findChild<QComboBox*>();
    ASSERT_NE(backend, nullptr);
    dialog.findChild<QLineEdit*>(QStringLiteral("plugin"))->setText(QStringLiteral("/opt/arm.so"));
    dialog.findChild<QLineEdit*>(QStringLiteral("pluginOptions"))
        ->setText(QStringLiteral("address=10.0.0.9"));
    dialog.findChild<QDoubleSpinBox*>(QStringLiteral("cameraLatency"))->setValue(95.0);
    dialog.findChild<QDoubleSpinBox*>(QStringLiteral("bevelRoll"))->setValue(-4.25);
    auto* arm = dialog.findChild<QComboBox*>(QStringLiteral("arm"));
    ASSERT_NE(arm, nullptr);
    EXPECT_EQ(arm->currentText(), QStringLiteral("ur5e"));  // loaded from the configuration
    // With NEEDLESTEER_SCREENSHOT_DIR set, the Robot tab is saved there as a picture.
    if (const char* dir = std::getenv("NEEDLESTEER_SCREENSHOT_DIR")) {
        if (auto* tabs = dialog.findChild<QTabWidget*>()) {
            tabs->setCurrentIndex(1);
        }
        dialog.adjustSize();
        dialog.grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/settings-robot.png"));
    }
    RigConfig back;
    QString error;
    ASSERT_TRUE(dialog.validate(back, error)) << error.toStdString();
    EXPECT_EQ(back.robot.plugin, "/opt/arm.so");
    EXPECT_EQ(back.robot.plugin_options, "address=10.0.0.9");
    EXPECT_EQ(back.robot.arm.arm, "ur5e");
    EXPECT_DOUBLE_EQ(back.camera.latency_ms, 95.0);
    EXPECT_DOUBLE_EQ(back.needle.bevel_roll_deg, -4.25);
    // Arm "urdf" without its file: refused, naming the key, as the file reader does.
    arm->setCurrentText(QStringLiteral("urdf"));
    EXPECT_FALSE(dialog.validate(back, error));
    EXPECT_NE(error.indexOf(QStringLiteral("robot.urdf")), -1) << error.toStdString();
}

}  // namespace
}  // namespace needlesteer::console
