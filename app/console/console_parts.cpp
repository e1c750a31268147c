#include "app/console/console_parts.h"

#include <QFile>

#include "core/procedure/arc_rrt_backend.h"
#include "core/scenario/session_mounting.h"
#include "hw/link/remote_steering_rig.h"
#include "hw/link/token_file.h"
#include "hw/robot/local_rig.h"
#include "hw/robot/robot_plugin_loader.h"
#include "hw/simulated/plugin_rig_factory.h"
#include "hw/simulated/simulated_rig_factory.h"

namespace needlesteer::console {

namespace {

// The simulated rig of each insertion (hw/robot/local_rig.h over hw/simulated): in real time
// at simulation speed 1, else in simulated time paced to that many times the wall clock. Each
// insertion publishes what the camera sees into a fresh feed of `hub`.
// The camera films an insertion's world too: the latency the world drew goes with its feed (the
// rig's own camera.simulated, when set, keeps its own; the camera thread decides).
std::optional<double> cameraLatencyOf(const Scenario& world) {
    if (world.simulation && world.simulation->camera) {
        return world.simulation->camera->latency_ms;
    }
    return std::nullopt;
}

ProcedureController::RigFactory simulatedRigs(std::shared_ptr<const RigConfig> config,
                                              std::shared_ptr<SimulatedWorldHub> hub) {
    // Insertion k of the session simulates the world of seed simulation.seed + k, as run k of
    // `needlesteer simulate` does: the tissue's laws drawn anew for each insertion, the
    // needle's mounting (its bevel misalignment) insertion 0's for the whole session
    // (core/scenario/session_mounting.h).
    auto insertions = std::make_shared<std::uint64_t>(0);
    return [config, hub, insertions](const Scenario& scenario,
                                     std::string& error) -> std::unique_ptr<SteeringRig> {
        if (!scenario.simulation) {
            error =
                "the scenario has no \"simulation\" block, so the simulated rig has no tissue "
                "to insert into";
            return nullptr;
        }
        try {
            const RigClock clock =
                config->robot.simulation_speed > 1.0 ? RigClock::Paced : RigClock::RealTime;
            LocalRigOptions options = localRigOptions(*config, clock);
            options.loop.warn = [](const std::string&) {};  // shown by the loop statistics
            const Scenario world = drawSessionInsertion(scenario, (*insertions)++);
            return std::make_unique<LocalRig>(
                simulatedRigFactory(world, *config, hub->renew(cameraLatencyOf(world))), options);
        } catch (const std::exception& e) {
            error = e.what();
            return nullptr;
        }
    };
}

// A robot driver plugin's rig for each insertion (hw/simulated/plugin_rig_factory.h), on the
// same clock as the simulated rig's. The plugin is loaded and brought up at each Start; its
// refusal is the loader's message. When it is the simulated arm, the insertion's simulated
// tissue is drawn as the simulated rig's is and publishes into a fresh feed of `hub`.
ProcedureController::RigFactory pluginRigs(std::shared_ptr<const RigConfig> config,
                                           std::shared_ptr<SimulatedWorldHub> hub) {
    auto insertions = std::make_shared<std::uint64_t>(0);
    return [config, hub, insertions](const Scenario& scenario,
                                     std::string& error) -> std::unique_ptr<SteeringRig> {
        try {
            const RigClock clock =
                config->robot.simulation_speed > 1.0 ? RigClock::Paced : RigClock::RealTime;
            if (clock == RigClock::Paced) {
                // Simulated time drives the simulated arm only: a real arm moves in real time.
                const RobotPluginInfo info = probeRobotPlugin(config->robot.plugin);
                if (info.name != kSimulatedArmPluginName) {
                    error = "robot.simulation_speed " +
                            QString::number(config->robot.simulation_speed).toStdString() +
                            ": robot plugin '" + info.name + "' (" + info.path +
                            ") is not the simulated arm and runs in real time only; set "
                            "robot.simulation_speed to 1";
                    return nullptr;
                }
            }
            LocalRigOptions options = localRigOptions(*config, clock);
            options.loop.warn = [](const std::string&) {};  // shown by the loop statistics
            const Scenario world = drawSessionInsertion(scenario, (*insertions)++);
            return std::make_unique<LocalRig>(
                pluginRigFactory(world, *config, hub->renew(cameraLatencyOf(world))), options);
        } catch (const std::exception& e) {
            error = e.what();
            return nullptr;
        }
    };
}

QString clockSummary(const RigConfig& config) {
    return config.robot.simulation_speed > 1.0
               ? QObject::tr("simulated time ×%1").arg(config.robot.simulation_speed)
               : QObject::tr("real-time loop %1 Hz").arg(config.control_loop.rate_hz);
}

}  // namespace

RigConfig defaultRigConfig() {
    QFile file(QStringLiteral(":/config/rig.json"));
    if (!file.open(QIODevice::ReadOnly)) {
        return RigConfig{};  // the resource is compiled in; its defaults equal RigConfig{}
    }
    return parseRigConfig(file.readAll().toStdString(), "rig.json (built in)");
}

ConsoleParts composeConsole(const RigConfig& config, const QString& config_path) {
    ConsoleParts parts;
    *parts.config = config;
    parts.config_path = config_path;
    ArcRrtBackendOptions planning;
    planning.depth_cap_mm = config.limits.max_depth_mm;
    planning.steering_reserve = ProcedurePolicy{}.steering_reserve;  // the console's policy
    parts.planner = std::make_unique<ArcRrtBackend>(planning);
    switch (config.robot.backend) {
        case RobotBackend::Simulated:
            parts.world = std::make_shared<SimulatedWorldHub>();
            parts.rig_factory = simulatedRigs(parts.config, parts.world);
            parts.rig_summary = QObject::tr("Simulated rig, %1").arg(clockSummary(config));
            break;
        case RobotBackend::Remote: {
            // needlesteer-controller on the computer wired to the robot: the link
            // connects now and stays connected; each Start drives the controller through it.
            link::RemoteRigConfig link_config;
            std::string error;
            const auto endpoint = link::parseEndpoint(config.robot.controller_address, error);
            if (endpoint) {
                link_config.endpoint = *endpoint;
            } else {
                parts.warnings.push_back(
                    QObject::tr("robot.controller_address: %1").arg(QString::fromStdString(error)));
            }
            if (!config.robot.controller_token_file.empty()) {
                if (const auto token =
                        link::readTokenFile(config.robot.controller_token_file, error)) {
                    link_config.token = *token;
                } else {
                    parts.warnings.push_back(QObject::tr("robot.controller_token_file: %1 (the "
                                                         "controller will refuse the console)")
                                                 .arg(QString::fromStdString(error)));
                }
            }
            parts.link = std::make_shared<ControllerLink>(link_config);
            const std::shared_ptr<link::RemoteRig> rig = parts.link->rig();
            const std::string address = config.robot.controller_address;
            parts.rig_factory = [rig, address](const Scenario&,
                                               std::string&) -> std::unique_ptr<SteeringRig> {
                return std::make_unique<link::RemoteSteeringRig>(rig, address);
            };
            parts.rig_summary =
                QObject::tr("Remote controller %1").arg(QString::fromStdString(address));
            break;
        }
        case RobotBackend::Plugin:
            // The driver plugin in this process, through the same rig assembly; with the
            // simulated arm plugin the simulated camera films the needle that arm drives.
            parts.world = std::make_shared<SimulatedWorldHub>();
            parts.rig_factory = pluginRigs(parts.config, parts.world);
            parts.rig_summary =
                QObject::tr("Robot plugin %1, %2")
                    .arg(QString::fromStdString(config.robot.plugin), clockSummary(config));
            break;
    }
    return parts;
}

}  // namespace needlesteer::console
