#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/steering_rig.h"
#include "core/procedure/insertion_supervisor.h"
#include "core/procedure/plan_request.h"
#include "core/procedure/supervisor_io.h"

// The insertion supervisor with the two things it drives: the rig (core/control/
// steering_rig.h: in-process or remote, real-time or stepped in simulated time) and the
// planner (a PlannerPort: the console's planner thread, the simulator's planner in simulated
// time). Each step gathers what the rig and the planner have to say, steps the supervisor,
// carries out its rig and planner actions, and hands the host the rest -- what to show, log
// and record -- with the telemetry drained. The console's adapter and the simulator both run
// this, so the procedure is the same code whatever the host. Qt-free, clockless: the host
// gives the time.
namespace needlesteer {

class ProcedureRunner {
  public:
    // Builds the rig of an insertion when it starts; null with `error` when it cannot. The
    // host's factory knows the rig configuration and, for the simulated rig, the scenario's
    // simulated truth, which the procedure never sees.
    using RigFactory = std::function<std::unique_ptr<SteeringRig>(std::string& error)>;

    // `rig_factory` may be empty: the procedure can then plan but not insert.
    ProcedureRunner(ProcedurePolicy policy, PlannerPort& planner, RigFactory rig_factory);
    ~ProcedureRunner();  // holds the motion of a rig still in use

    struct Step {
        SupervisorActions actions;               // the host's actions, in order
        std::vector<TelemetrySample> telemetry;  // drained from the rig in this step
    };
    // One step at the host's time `t_s`, with what the operator did, the scenario as it is
    // after an edit, and the camera frames delivered since the last step.
    Step step(double t_s, std::vector<OperatorCommand> commands = {},
              std::optional<ScenarioEdit> edit = std::nullopt,
              std::vector<FrameObservation> frames = {});

    const InsertionSupervisor& supervisor() const { return supervisor_; }
    void setCameraStallPolicy(CameraStallPolicy policy) {
        supervisor_.setCameraStallPolicy(policy);
    }
    SteeringRig* rig() const { return rig_.get(); }

  private:
    void carryOut(double t_s, SupervisorActions& actions, SupervisorActions& host);

    InsertionSupervisor supervisor_;
    PlannerPort& planner_;
    RigFactory rig_factory_;
    std::unique_ptr<SteeringRig> rig_;
};

}  // namespace needlesteer
