#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/controller/controller_options.h"
#include "app/controller/event_log.h"
#include "core/control/steering_rig.h"
#include "core/scenario/scenario.h"

// A robot backend of the controller process: the steering control loop on its real-time
// thread over one robot (the simulated Viper s650 by default, --robot), as the link drives
// it.
namespace needlesteer::controller {

class ControllerBackend : public SteeringRig {
  public:
    // Holds the motion, then stops the control thread and the robot (on exit).
    virtual void shutdown() = 0;
    // The scenario the rig was built from, recorded with each session; none for a real
    // robot, which knows no phantom.
    virtual std::optional<Scenario> scenario() const { return std::nullopt; }
};

// Builds the backend --robot names, its control loop running at --rate; nullptr with
// `error` when it cannot be built.
std::unique_ptr<ControllerBackend> makeBackend(const ControllerOptions& options, EventLog& log,
                                               std::string& error);

}  // namespace needlesteer::controller
