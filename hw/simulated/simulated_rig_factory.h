#pragma once

#include <memory>

#include "core/scenario/scenario.h"
#include "hw/config/rig_config.h"
#include "hw/robot/local_rig.h"
#include "hw/simulated/simulated_rig.h"
#include "hw/simulated/simulated_world.h"

// The simulated rig as every LocalRig of the project builds it: the simulated Viper with the
// rig configuration's needle holder, and the needle in the scenario's simulated tissue, with
// the configuration's duty cycling (omega_ref and delta_s override the scenario's, as on the
// real rig, whose controller is configured, not the scenario), insertion gains and limits.
// The console, the controller process and the simulator all build it here, so that what
// `needlesteer simulate` measures is the rig the console drives.
namespace needlesteer {

// The simulated-rig options the configuration implies (the needle holder's length along the
// flange's z axis, the tissue's duty-cycle window). Throws std::runtime_error when the
// configuration asks for what the simulated rig cannot model.
SimulatedRigOptions simulatedRigOptions(const RigConfig& config, SimulatedRigOptions base = {});

// The steering configuration: the scenario's (through the rig) with the configuration's duty
// cycling, gains and limits on top. Throws std::runtime_error when delta_s / T_rot exceeds
// limits.max_insertion_speed_mm_s.
SteeringConfig steeringConfigFor(const SimulatedRig& rig, const Scenario& scenario,
                                 const RigConfig& config);
// The same for any arm model: a robot plugin's rig (plugin_rig_factory.h).
SteeringConfig steeringConfigFor(const SerialManipulator& arm, const Scenario& scenario,
                                 const RigConfig& config);

// The scenario as the simulated tissue runs it: a simulation block always present (the needle
// behaving as identified, the ideal tissue, when the file has none).
Scenario simulatedWorldOf(Scenario scenario);

// Builds the simulated rig of `scenario` (its `simulation` block is the tissue's truth; a
// scenario without one is simulated as identified). When `feed` is given, the rig publishes
// what the camera sees into it after every cycle.
RigHardwareFactory simulatedRigFactory(Scenario scenario, RigConfig config,
                                       std::shared_ptr<SimulatedWorldFeed> feed = nullptr,
                                       SimulatedRigOptions base = {});

// The LocalRig options of the configuration: control rate, wake-up limit, and for the
// simulated clock its speed.
LocalRigOptions localRigOptions(const RigConfig& config, RigClock clock);

}  // namespace needlesteer
