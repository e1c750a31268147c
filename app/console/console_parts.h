#pragma once

#include <memory>

#include <QString>

#include "app/console/controller_link.h"
#include "app/console/procedure_controller.h"
#include "core/procedure/plan_request.h"
#include "hw/config/rig_config.h"
#include "hw/simulated/simulated_world.h"

namespace needlesteer::console {

// What the console window is built from: app/ composes these (composeConsole) and hands
// them to MainWindow, which only wires them together.
struct ConsoleParts {
    std::shared_ptr<RigConfig> config = std::make_shared<RigConfig>();
    QString config_path;  // empty: the built-in default (resources/config/rig.json)
    std::unique_ptr<PlanningBackend> planner;
    ProcedureController::RigFactory rig_factory;
    QString rig_summary;  // one line for the status bar
    // The simulated world the simulated camera shows (null on a real rig).
    std::shared_ptr<SimulatedWorldHub> world;
    // The link to a remote controller (robot.backend "remote"; null in-process).
    std::shared_ptr<ControllerLink> link;
    // What went wrong while composing that the operator must read (the log shows it).
    std::vector<QString> warnings;
};

// The console on the rig `config` describes (the simulated rig by default).
ConsoleParts composeConsole(const RigConfig& config, const QString& config_path);

// The built-in default configuration (":/config/rig.json").
RigConfig defaultRigConfig();

}  // namespace needlesteer::console
