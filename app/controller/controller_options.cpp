#include "app/controller/controller_options.h"

#include <cmath>

#include "app/args/arguments.h"
#include "core/arm/shipped_arms.h"
#include "core/scenario/scenario_loader.h"
#include "hw/link/token_file.h"
#include "hw/robot/robot_plugin_loader.h"

namespace needlesteer::controller {

namespace {

constexpr double kMinRateHz = 100.0;       // the duty-cycle FSM needs ms-scale steps
constexpr double kMaxRateHz = 4000.0;      // beyond what the Viper's servo interface takes
constexpr double kMaxBevelRollDeg = 45.0;  // needle.bevel_roll_deg's range

cli::Arguments declare() {
    cli::Arguments a;
    a.option("listen", true, "ADDR:PORT to serve the console on (default 127.0.0.1:18944)")
        .option("token-file", true, "file holding the token a console must send to connect")
        .option("rate", true, "control loop rate in Hz (default 1000)")
        .option("robot", true, "robot backend: simulated (default) or plugin:PATH")
        .option("plugin-options", true, "options string for the robot plugin")
        .option("arm", true,
                "the arm's kinematics: viper_s650 (default), viper_s650_urdf, ur5e or urdf:FILE")
        .option("bevel-roll-deg", true,
                "the bevel alignment's roll correction in [-45, 45] deg (default 0)")
        .option("scenario", true, "scenario JSON the simulated rig is built from")
        .option("log", true, "append state changes and link events to this file")
        .option("sessions", true, "record each insertion's session in this folder")
        .option("no-record", false, "do not record sessions")
        .option("no-realtime-priority", false,
                "run the control loop at normal priority (no SCHED_FIFO request)")
        .option("no-memory-lock", false, "do not lock the process memory (no mlockall)")
        .option("help", false, "show this help and exit");
    return a;
}

}  // namespace

std::string controllerUsage() {
    return "Usage: needlesteer-controller [--listen ADDR:PORT] [--token-file FILE] [--rate HZ]\n"
           "                              [--robot simulated | --robot plugin:PATH\n"
           "                               [--plugin-options TEXT]] [--arm NAME]\n"
           "                              [--bevel-roll-deg DEG]\n"
           "                              [--scenario FILE] [--log FILE]\n"
           "                              [--sessions DIR | --no-record]\n"
           "                              [--no-realtime-priority] [--no-memory-lock]\n"
           "\n"
           "Runs the steering control loop over a robot backend and serves one console at a\n"
           "time over OpenIGTLink (docs/controller-protocol.md). State changes go to stderr.\n"
           "Every insertion is recorded as a session (docs/session-format.md).\n"
           "\n"
           "Options:\n" +
           declare().help();
}

std::string readTokenFile(const std::string& path) {
    std::string error;
    const auto token = link::readTokenFile(path, error);
    if (!token) {
        throw cli::UsageError("--token-file " + error);
    }
    return *token;
}

ControllerOptions parseControllerOptions(const std::vector<std::string>& args) {
    cli::Arguments a = declare();
    a.parse(args);
    ControllerOptions o;
    if (!a.positional().empty()) {
        throw cli::UsageError("unexpected argument '" + a.positional().front() +
                              "'; expected only options (see --help)");
    }
    o.help = a.has("help");
    if (const auto listen = a.value("listen")) {
        std::string error;
        const auto endpoint = link::parseEndpoint(*listen, error);
        if (!endpoint) {
            throw cli::UsageError("--listen: " + error);
        }
        o.listen = *endpoint;
    }
    o.rate_hz = a.number("rate", o.rate_hz);
    if (o.rate_hz < kMinRateHz || o.rate_hz > kMaxRateHz) {
        throw cli::UsageError("--rate " + *a.value("rate") + ": expected " +
                              std::to_string(static_cast<int>(kMinRateHz)) + " to " +
                              std::to_string(static_cast<int>(kMaxRateHz)) + " Hz");
    }
    o.bevel_roll_deg = a.number("bevel-roll-deg", o.bevel_roll_deg);
    if (!(std::abs(o.bevel_roll_deg) <= kMaxBevelRollDeg)) {
        throw cli::UsageError("--bevel-roll-deg " + *a.value("bevel-roll-deg") +
                              ": expected -45 to 45 deg (beyond, the needle is mounted wrong, not "
                              "misaligned)");
    }
    const std::string robot = a.value("robot").value_or(o.robot);
    constexpr const char* kPluginPrefix = "plugin:";
    if (robot.rfind(kPluginPrefix, 0) == 0) {
        const std::string path = robot.substr(std::string(kPluginPrefix).size());
        if (path.empty()) {
            throw cli::UsageError("--robot plugin:PATH: expected the plugin's path after plugin:");
        }
        try {
            const RobotPluginInfo info = probeRobotPlugin(path);
            o.robot_plugin = info.path;
            o.robot_plugin_name = info.name;
        } catch (const RobotPluginError& e) {
            throw cli::UsageError("--robot " + robot + ": " + e.what());
        }
        o.robot = "plugin";
    } else if (robot != "simulated") {
        throw cli::UsageError("--robot " + robot +
                              ": unknown backend; expected simulated or plugin:PATH");
    }
    o.plugin_options = a.value("plugin-options").value_or("");
    if (a.has("plugin-options") && o.robot != "plugin") {
        throw cli::UsageError("--plugin-options: expected it with --robot plugin:PATH");
    }
    if (const auto arm = a.value("arm")) {
        constexpr const char* kUrdfPrefix = "urdf:";
        if (arm->rfind(kUrdfPrefix, 0) == 0) {
            o.arm.arm = "urdf";
            o.arm.urdf_path = arm->substr(std::string(kUrdfPrefix).size());
        } else if (*arm == "urdf") {
            throw cli::UsageError("--arm urdf: expected urdf:FILE, the URDF file after urdf:");
        } else {
            o.arm.arm = *arm;
        }
        try {
            armWithNeedleHolder(o.arm);
        } catch (const UrdfError& e) {
            throw cli::UsageError("--arm " + *arm + ": " + e.what());
        }
    }
    o.scenario_file = a.value("scenario");
    if (o.scenario_file) {
        try {
            o.scenario = loadScenarioFile(*o.scenario_file);
        } catch (const ScenarioError& e) {
            throw cli::UsageError(std::string("--scenario: ") + e.what());
        }
        if (!o.scenario->simulation && o.robot == "simulated") {
            throw cli::UsageError("--scenario " + *o.scenario_file +
                                  ": no simulation block; the simulated rig needs one");
        }
    }
    o.log_file = a.value("log");
    o.sessions_dir = a.value("sessions");
    o.record = !a.has("no-record");
    o.realtime_priority = !a.has("no-realtime-priority");
    o.lock_memory = !a.has("no-memory-lock");
    if (o.sessions_dir && !o.record) {
        throw cli::UsageError("--sessions and --no-record: expected one of them, not both");
    }
    if (o.sessions_dir && o.sessions_dir->empty()) {
        throw cli::UsageError("--sessions: expected a folder, got an empty path");
    }
    o.token_file = a.value("token-file");
    if (o.token_file) {
        o.token = readTokenFile(*o.token_file);
    }
    if (!link::isLoopback(o.listen.host) && o.token.empty()) {
        throw cli::UsageError("--listen " + o.listen.toString() +
                              ": listening beyond loopback needs --token-file");
    }
    return o;
}

}  // namespace needlesteer::controller
