#include "app/console/console_parts.h"

#include <QFile>

#include "app/console/arc_rrt_backend.h"
#include "app/console/simulated_rig_session.h"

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
            parts.rig_summary =
                config.robot.simulation_speed > 1.0
                    ? QObject::tr("Simulated rig, simulated time ×%1").arg(config.robot.simulation_speed)
                    : QObject::tr("Simulated rig, real-time loop %1 Hz").arg(config.control_loop.rate_hz);
            break;
        case RobotBackend::Remote: {
            // The remote controller link (issue 8) is not wired into the console yet: say so
            // at Start instead of pretending to drive a robot.
            const std::string address = config.robot.controller_address;
            parts.rig_factory = [address](const Scenario&, std::string& error) -> std::unique_ptr<RigSession> {
                error = "the remote controller backend (" + address +
                        ") is not available in this console yet; set robot.backend to \"simulated\"";
                return nullptr;
            };
            parts.rig_summary = QObject::tr("Remote controller %1 (not available)")
                                    .arg(QString::fromStdString(address));
            break;
        }
    }
    return parts;
}

}  // namespace needlesteer::console
