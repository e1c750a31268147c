#include "app/console/console_parts.h"

#include <QFile>

#include "app/console/arc_rrt_backend.h"
#include "app/console/remote_rig_session.h"
#include "app/console/simulated_rig_session.h"
#include "hw/link/token_file.h"

namespace needlesteer::console {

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
    parts.planner = std::make_unique<ArcRrtBackend>(config.limits.max_depth_mm);
    switch (config.robot.backend) {
        case RobotBackend::Simulated:
            parts.world = std::make_shared<SimulatedWorldHub>();
            parts.rig_factory = simulatedRigFactory(parts.config, parts.world);
            parts.rig_summary = config.robot.simulation_speed > 1.0
                                    ? QObject::tr("Simulated rig, simulated time ×%1")
                                          .arg(config.robot.simulation_speed)
                                    : QObject::tr("Simulated rig, real-time loop %1 Hz")
                                          .arg(config.control_loop.rate_hz);
            break;
        case RobotBackend::Remote: {
            // needlesteer-controller on the computer wired to the robot (issue 8): the link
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
                                               std::string&) -> std::unique_ptr<RigSession> {
                return std::make_unique<RemoteRigSession>(rig, address);
            };
            parts.rig_summary =
                QObject::tr("Remote controller %1").arg(QString::fromStdString(address));
            break;
        }
    }
    return parts;
}

}  // namespace needlesteer::console
