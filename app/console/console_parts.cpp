#include "app/console/console_parts.h"

#include <QFile>

#include "core/procedure/arc_rrt_backend.h"
#include "core/scenario/simulation_draw.h"
#include "hw/link/remote_steering_rig.h"
#include "hw/link/token_file.h"
#include "hw/robot/local_rig.h"
#include "hw/simulated/simulated_rig_factory.h"

namespace needlesteer::console {

namespace {

// The simulated rig of each insertion (hw/robot/local_rig.h over hw/simulated): in real time
// at simulation speed 1, else in simulated time paced to that many times the wall clock. Each
// insertion publishes what the camera sees into a fresh feed of `hub`.
ProcedureController::RigFactory simulatedRigs(std::shared_ptr<const RigConfig> config,
                                              std::shared_ptr<SimulatedWorldHub> hub) {
    // Insertion k of the session simulates the world of seed simulation.seed + k, as run k of
    // `needlesteer simulate` does: the scenario's laws drawn anew for each insertion.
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
            const Scenario world =
                drawSimulation(scenario, scenario.simulation->seed + (*insertions)++);
            // The camera films this insertion's world too: its drawn latency goes with the
            // feed (the rig's own camera.simulated, when set, keeps its latency).
            std::optional<double> latency_ms;
            if (world.simulation->camera) {
                latency_ms = world.simulation->camera->latency_ms;
            }
            return std::make_unique<LocalRig>(
                simulatedRigFactory(world, *config, hub->renew(latency_ms)), options);
        } catch (const std::exception& e) {
            error = e.what();
            return nullptr;
        }
    };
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
    parts.planner = std::make_unique<ArcRrtBackend>(planning);
    switch (config.robot.backend) {
        case RobotBackend::Simulated:
            parts.world = std::make_shared<SimulatedWorldHub>();
            parts.rig_factory = simulatedRigs(parts.config, parts.world);
            parts.rig_summary = config.robot.simulation_speed > 1.0
                                    ? QObject::tr("Simulated rig, simulated time ×%1")
                                          .arg(config.robot.simulation_speed)
                                    : QObject::tr("Simulated rig, real-time loop %1 Hz")
                                          .arg(config.control_loop.rate_hz);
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
        case RobotBackend::Plugin: {
            // A driver plugin runs under needlesteer-controller on the robot's computer (its
            // real-time loop, its e-stop chain); the console drives it through backend
            // "remote". Said at every Start, never a silent fallback.
            const std::string plugin = config.robot.plugin;
            parts.warnings.push_back(
                QObject::tr("robot.backend \"plugin\": run needlesteer-controller --robot "
                            "plugin:%1 on the robot's computer and set robot.backend \"remote\"")
                    .arg(QString::fromStdString(plugin)));
            parts.rig_factory = [plugin](const Scenario&,
                                         std::string& error) -> std::unique_ptr<SteeringRig> {
                error =
                    "this console drives a robot plugin through needlesteer-controller: run "
                    "needlesteer-controller --robot plugin:" +
                    plugin + " and set robot.backend \"remote\" (docs/robots.md)";
                return nullptr;
            };
            parts.rig_summary = QObject::tr("Robot plugin %1 (through needlesteer-controller)")
                                    .arg(QString::fromStdString(plugin));
            break;
        }
    }
    return parts;
}

}  // namespace needlesteer::console
