#pragma once

#include <memory>

#include "core/scenario/scenario.h"
#include "hw/config/rig_config.h"
#include "hw/robot/local_rig.h"
#include "hw/simulated/simulated_rig.h"
#include "hw/simulated/simulated_world.h"

// A robot driver plugin (hw/robot/robot_plugin.h) as the robot of the one rig assembly: the
// console's in-process rig and the controller process's rig build it here, as they build the
// simulated rig in simulated_rig_factory.h.
//
// - The arm model is the rig configuration's (robot.arm, robot.urdf, needle_holder: rigArm):
//   the plugin is created with it and the controller steers with it.
// - The plugin is loaded for each run (robot.plugin, robot.plugin_options) and brought up by
//   the LocalRig; every refusal is the loader's message (RobotPluginError), a lifecycle step
//   that fails is "robot plugin 'NAME' (PATH) did not activate: <reason> (now error)".
// - The steering configuration is the scenario's (its entry, the needle's kappa_max, the duty
//   cycle) with the configuration's duty cycling, gains and limits on top, as for the
//   simulated rig.
// - The joints a simulated arm starts at are the simulated rig's home pose (the needle
//   vertical, its tip on the entry point); a real driver ignores them and reads its encoders.
// - When the plugin is the simulated arm (it names itself kSimulatedArmPluginName), the needle
//   is in simulated tissue (SimulatedTissue, driven by the measured joints) and the camera's
//   feed gets what it sees; with any other plugin, a real arm, there is no simulated needle:
//   the camera films the real one.
namespace needlesteer {

inline constexpr const char* kSimulatedArmPluginName = "simulated arm";

// `feed` (may be null): where the simulated tissue publishes what the camera sees.
RigHardwareFactory pluginRigFactory(Scenario scenario, RigConfig config,
                                    std::shared_ptr<SimulatedWorldFeed> feed = nullptr,
                                    SimulatedRigOptions base = {});

}  // namespace needlesteer
